#include "IO/JsonWriter.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>

namespace dpm {

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  // the shortest of 15, 16 or 17 significant digits that reads back to the same double
  char buffer[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  // A locale with a decimal comma must not leak into the file.
  for (char* c = buffer; *c != '\0'; ++c)
    if (*c == ',') *c = '.';
  return buffer;
}

std::string jsonString(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escaped;
        } else {
          out += c;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  out += '"';
  return out;
}

JsonObject& JsonObject::setValue(const std::string& key, Value value) {
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

JsonObject& JsonObject::set(const std::string& key, double value) {
  Value v;
  v.kind = Value::Kind::Double;
  v.number = value;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, long long value) {
  Value v;
  v.kind = Value::Kind::Signed;
  v.signedInteger = value;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, unsigned long long value) {
  Value v;
  v.kind = Value::Kind::Unsigned;
  v.unsignedInteger = value;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, int value) { return set(key, static_cast<long long>(value)); }
JsonObject& JsonObject::set(const std::string& key, long value) { return set(key, static_cast<long long>(value)); }
JsonObject& JsonObject::set(const std::string& key, unsigned value) {
  return set(key, static_cast<unsigned long long>(value));
}
JsonObject& JsonObject::set(const std::string& key, unsigned long value) {
  return set(key, static_cast<unsigned long long>(value));
}

JsonObject& JsonObject::set(const std::string& key, bool value) {
  Value v;
  v.kind = Value::Kind::Bool;
  v.flag = value;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, const std::string& value) {
  Value v;
  v.kind = Value::Kind::String;
  v.text = value;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, const char* value) {
  return set(key, std::string(value != nullptr ? value : ""));
}

JsonObject& JsonObject::set(const std::string& key, const std::vector<double>& values) {
  Value v;
  v.kind = Value::Kind::DoubleArray;
  v.numbers = values;
  return setValue(key, std::move(v));
}

JsonObject& JsonObject::set(const std::string& key, const JsonObject& object) {
  Value v;
  v.kind = Value::Kind::Object;
  v.object = std::make_shared<const JsonObject>(object);
  return setValue(key, std::move(v));
}

bool JsonObject::has(const std::string& key) const {
  for (const auto& member : members_)
    if (member.first == key) return true;
  return false;
}

std::string JsonObject::str(int indent) const {
  std::string out;
  write(out, indent, 0);
  if (indent > 0) out += '\n';
  return out;
}

void JsonObject::write(std::string& out, int indent, int depth) const {
  if (members_.empty()) {
    out += "{}";
    return;
  }
  const bool pretty = indent > 0;
  const std::string innerPad = pretty ? std::string(static_cast<std::size_t>(indent * (depth + 1)), ' ') : "";
  const std::string outerPad = pretty ? std::string(static_cast<std::size_t>(indent * depth), ' ') : "";
  out += '{';
  for (std::size_t k = 0; k < members_.size(); ++k) {
    if (k > 0) out += ',';
    if (pretty) out += '\n';
    out += innerPad;
    out += jsonString(members_[k].first);
    out += pretty ? ": " : ":";
    writeValue(out, members_[k].second, indent, depth + 1);
  }
  if (pretty) out += '\n';
  out += outerPad;
  out += '}';
}

void JsonObject::writeValue(std::string& out, const Value& value, int indent, int depth) {
  switch (value.kind) {
    case Value::Kind::Double: out += jsonNumber(value.number); break;
    case Value::Kind::Signed: out += std::to_string(value.signedInteger); break;
    case Value::Kind::Unsigned: out += std::to_string(value.unsignedInteger); break;
    case Value::Kind::Bool: out += value.flag ? "true" : "false"; break;
    case Value::Kind::String: out += jsonString(value.text); break;
    case Value::Kind::DoubleArray:
      // Number arrays stay on one line: they are usually short vectors (gravity, box size).
      out += '[';
      for (std::size_t k = 0; k < value.numbers.size(); ++k) {
        if (k > 0) out += indent > 0 ? ", " : ",";
        out += jsonNumber(value.numbers[k]);
      }
      out += ']';
      break;
    case Value::Kind::Object: value.object->write(out, indent, depth); break;
  }
}

JsonObject& JsonObject::merge(const JsonObject& other) {
  for (const auto& [key, value] : other.members_) setValue(key, value);
  return *this;
}

std::vector<std::pair<std::string, std::string>> JsonObject::entries() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : members_) {
    if (value.kind == Value::Kind::String) {
      out.emplace_back(key, value.text);
    } else {
      std::string text;
      writeValue(text, value, 0, 0);
      out.emplace_back(key, text);
    }
  }
  return out;
}

std::vector<std::pair<std::string, JsonObject::Scalar>> JsonObject::scalars() const {
  std::vector<std::pair<std::string, Scalar>> out;
  for (const auto& [key, value] : members_) {
    switch (value.kind) {
      case Value::Kind::Double: out.emplace_back(key, value.number); break;
      case Value::Kind::Signed: out.emplace_back(key, value.signedInteger); break;
      case Value::Kind::Unsigned: out.emplace_back(key, value.unsignedInteger); break;
      case Value::Kind::Bool: out.emplace_back(key, value.flag); break;
      case Value::Kind::String: out.emplace_back(key, value.text); break;
      default: {
        std::string text;
        writeValue(text, value, 0, 0);
        out.emplace_back(key, text);
      }
    }
  }
  return out;
}

}  // namespace dpm
