#pragma once
// Ordered JSON object builder for run metadata and parameter files. Keys keep their insertion
// order; doubles are written with 17 significant digits so that they parse back bit for bit.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace dpm {

class JsonObject {
 public:
  // Setting an existing key replaces its value and keeps its position.
  JsonObject& set(const std::string& key, double value);  // non-finite values are written as null
  // The integer overloads cover int, long long, std::size_t and std::uint64_t on every platform
  // (std::size_t and std::uint64_t are the same type on LP64, so they cannot be listed apart).
  JsonObject& set(const std::string& key, int value);
  JsonObject& set(const std::string& key, long value);
  JsonObject& set(const std::string& key, long long value);
  JsonObject& set(const std::string& key, unsigned value);
  JsonObject& set(const std::string& key, unsigned long value);
  JsonObject& set(const std::string& key, unsigned long long value);
  JsonObject& set(const std::string& key, bool value);
  JsonObject& set(const std::string& key, const std::string& value);
  JsonObject& set(const std::string& key, const char* value);
  JsonObject& set(const std::string& key, const std::vector<double>& values);
  JsonObject& set(const std::string& key, const JsonObject& object);  // stores a copy

  bool has(const std::string& key) const;
  // Sets every member of `other` here (replacing equal keys).
  JsonObject& merge(const JsonObject& other);
  // Each member as (key, text): strings as they are, everything else as its JSON text.
  std::vector<std::pair<std::string, std::string>> entries() const;
  // Each member with its type, for formats that keep types but not JSON's nesting (HDF5
  // attributes): numbers as double or integer, booleans as bool, strings as they are; arrays and
  // objects as their JSON text.
  using Scalar = std::variant<double, long long, unsigned long long, bool, std::string>;
  std::vector<std::pair<std::string, Scalar>> scalars() const;
  std::size_t size() const { return members_.size(); }
  bool empty() const { return members_.empty(); }

  // Pretty JSON with `indent` spaces per level; indent <= 0 gives compact one-line output.
  std::string str(int indent = 2) const;

 private:
  struct Value {
    enum class Kind { Double, Signed, Unsigned, Bool, String, DoubleArray, Object } kind = Kind::Double;
    double number = 0.0;
    long long signedInteger = 0;
    unsigned long long unsignedInteger = 0;
    bool flag = false;
    std::string text;
    std::vector<double> numbers;
    std::shared_ptr<const JsonObject> object;  // immutable once stored, so sharing between copies is safe
  };

  JsonObject& setValue(const std::string& key, Value value);
  void write(std::string& out, int indent, int depth) const;
  static void writeValue(std::string& out, const Value& value, int indent, int depth);

  std::vector<std::pair<std::string, Value>> members_;
};

// JSON text helpers, also usable on their own.
std::string jsonNumber(double value);          // "%.17g", or "null" when not finite
std::string jsonString(const std::string& s);  // quoted and escaped

}  // namespace dpm
