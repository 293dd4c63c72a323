#include "IO/RestartFile.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "IO/AtomicFile.h"

namespace dpm {

namespace {
const std::string magic = "PowderDPM restart\n";
constexpr std::uint64_t formatVersion = 6;  // 2: dissipation split by cause; 3: block-indexed pair list; 4: insertion; 5: external forces; 6: contact histories by law

std::uint64_t checksum(const std::string& bytes) {  // FNV-1a, 64 bit
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void appendRaw(std::string& out, const void* data, std::size_t bytes) {
  out.append(static_cast<const char*>(data), bytes);
}
}  // namespace

void RestartWriter::raw(const void* data, std::size_t bytes) { appendRaw(payload_, data, bytes); }

void RestartWriter::put(const std::string& s) {
  put(std::uint64_t(s.size()));
  raw(s.data(), s.size());
}

void RestartWriter::put(const Vec3& v) {
  for (int a = 0; a < 3; ++a) put(v[a]);
}

void RestartWriter::save(const std::string& path, const std::string& driver) const {
  std::string file = magic;
  const std::uint64_t version = formatVersion, length = driver.size(), size = payload_.size();
  const std::uint64_t sum = checksum(payload_);
  appendRaw(file, &version, sizeof version);
  appendRaw(file, &length, sizeof length);
  file += driver;
  appendRaw(file, &size, sizeof size);
  file += payload_;
  appendRaw(file, &sum, sizeof sum);
  writeFileAtomically(path, file);
}

RestartReader::RestartReader(const std::string& path, const std::string& driver) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read restart file '" + path + "'");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string file = all.str();
  auto bad = [&](const std::string& why) { return std::runtime_error("restart file '" + path + "': " + why); };
  if (file.compare(0, magic.size(), magic) != 0) throw bad("not a PowderDPM restart file");
  std::size_t at = magic.size();
  auto take = [&](void* data, std::size_t bytes) {
    if (at + bytes > file.size()) throw bad("truncated");
    std::memcpy(data, file.data() + at, bytes);
    at += bytes;
  };
  std::uint64_t version = 0, length = 0, size = 0, sum = 0;
  take(&version, sizeof version);
  if (version != formatVersion)
    throw bad("format version " + std::to_string(version) + ", this build reads version " +
              std::to_string(formatVersion));
  take(&length, sizeof length);
  if (at + length > file.size()) throw bad("truncated");
  const std::string writer = file.substr(at, length);
  at += length;
  if (writer != driver) throw bad("written by driver " + writer + ", not " + driver);
  take(&size, sizeof size);
  if (at + size + sizeof sum != file.size()) throw bad("truncated or damaged");
  payload_ = file.substr(at, size);
  at += size;
  take(&sum, sizeof sum);
  if (sum != checksum(payload_)) throw bad("damaged (checksum mismatch)");
}

void RestartReader::raw(void* data, std::size_t bytes) {
  if (offset_ + bytes > payload_.size()) throw std::runtime_error("restart file '" + path_ + "': ends too early");
  std::memcpy(data, payload_.data() + offset_, bytes);
  offset_ += bytes;
}

std::string RestartReader::getString() {
  const std::uint64_t n = getUint();
  if (offset_ + n > payload_.size()) throw std::runtime_error("restart file '" + path_ + "': ends too early");
  std::string s = payload_.substr(offset_, n);
  offset_ += n;
  return s;
}

Vec3 RestartReader::getVec3() {
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = getDouble();
  return v;
}

}  // namespace dpm
