#include "IO/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace dpm {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error("writeFileAtomically: " + what + " '" + path + "': " + std::strerror(error));
}

// Makes the rename itself durable; best effort, since not every file system supports it.
void syncParentDirectory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmpPath = path + ".tmp";
  std::FILE* file = std::fopen(tmpPath.c_str(), "wb");
  if (file == nullptr) fail("cannot create", tmpPath, errno);

  int error = 0;
  std::string what;
  if (!content.empty() && std::fwrite(content.data(), 1, content.size(), file) != content.size()) {
    error = errno;
    what = "cannot write";
  } else if (std::fflush(file) != 0) {
    error = errno;
    what = "cannot flush";
  } else if (::fsync(::fileno(file)) != 0) {
    error = errno;
    what = "cannot fsync";
  }
  if (std::fclose(file) != 0 && what.empty()) {
    error = errno;
    what = "cannot close";
  }
  if (!what.empty()) {
    std::remove(tmpPath.c_str());
    fail(what, tmpPath, error);
  }
  if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
    error = errno;
    std::remove(tmpPath.c_str());
    fail("cannot rename " + tmpPath + " to", path, error);
  }
  syncParentDirectory(path);
}

}  // namespace dpm

namespace dpm {
void copyFileAtomically(const std::string& from, const std::string& to) {
  const std::string tmp = to + ".tmp";
  std::error_code ec;
  std::filesystem::copy_file(from, tmp, std::filesystem::copy_options::overwrite_existing, ec);
  if (!ec) {
    // make the copy durable before it replaces the old file
    if (std::FILE* f = std::fopen(tmp.c_str(), "rb+")) {
      ::fsync(fileno(f));
      std::fclose(f);
    }
    std::filesystem::rename(tmp, to, ec);
  }
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot copy '" + from + "' to '" + to + "': " + ec.message());
  }
}
}  // namespace dpm
