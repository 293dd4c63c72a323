#pragma once
// Binary restart files: a header (format, version, driver) and a checksummed payload of typed
// values. A file from another driver or version, or a damaged one, is refused with a message.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "Base/Vec3.h"

namespace dpm {

class RestartWriter {
 public:
  void put(double v) { raw(&v, sizeof v); }
  void put(std::uint64_t v) { raw(&v, sizeof v); }
  void put(const std::string& s);
  void put(const Vec3& v);
  template <class T>
  void put(const std::vector<T>& values) {
    put(std::uint64_t(values.size()));
    for (const T& v : values) putOne(v);
  }
  // An array of plain records of numbers (e.g. a contact law's histories), as its length and bytes.
  template <class T>
  void putRecords(const std::vector<T>& values) {
    static_assert(std::is_trivially_destructible_v<T>);
    put(std::uint64_t(values.size()));
    put(std::uint64_t(sizeof(T)));
    if (!values.empty()) raw(values.data(), values.size() * sizeof(T));
  }
  // Writes header + payload + checksum to `path` atomically (write, then rename).
  void save(const std::string& path, const std::string& driver) const;

 private:
  void putOne(const Vec3& v) { put(v); }
  void putOne(double v) { put(v); }
  void putOne(std::uint64_t v) { put(v); }
  void putOne(std::uint32_t v) { raw(&v, sizeof v); }
  void putOne(std::uint8_t v) { raw(&v, sizeof v); }
  void raw(const void* data, std::size_t bytes);
  std::string payload_;
};

class RestartReader {
 public:
  // Reads and checks the file; throws std::runtime_error naming the file and what is wrong.
  RestartReader(const std::string& path, const std::string& driver);
  double getDouble() { double v; raw(&v, sizeof v); return v; }
  // What putRecords wrote; false (and `values` untouched) when the record size differs.
  template <class T>
  bool getRecords(std::vector<T>& values) {
    static_assert(std::is_trivially_destructible_v<T>);
    const std::uint64_t n = getUint(), size = getUint();
    if (size != sizeof(T)) return false;
    if (n > (payload_.size() - offset_) / sizeof(T)) raw(nullptr, payload_.size() - offset_ + 1);  // ends too early
    values.resize(n);
    if (n > 0) raw(values.data(), n * sizeof(T));
    return true;
  }
  std::uint64_t getUint() { std::uint64_t v; raw(&v, sizeof v); return v; }
  std::string getString();
  Vec3 getVec3();
  template <class T>
  void get(std::vector<T>& values) {
    values.resize(getUint());
    for (T& v : values) getOne(v);
  }
  bool atEnd() const { return offset_ == payload_.size(); }
  const std::string& path() const { return path_; }

 private:
  void getOne(Vec3& v) { v = getVec3(); }
  void getOne(double& v) { v = getDouble(); }
  void getOne(std::uint64_t& v) { v = getUint(); }
  void getOne(std::uint32_t& v) { raw(&v, sizeof v); }
  void getOne(std::uint8_t& v) { raw(&v, sizeof v); }
  void raw(void* data, std::size_t bytes);
  std::string path_, payload_;
  std::size_t offset_ = 0;
};

}  // namespace dpm
