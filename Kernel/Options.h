#pragma once
// Command-line and INI options (Boost.Program_options) with units, defaults and range checks.
// Every option is bound to a variable; out-of-range values and unknown options stop the run with
// a message that names the option and the allowed range.
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "IO/JsonWriter.h"

namespace dpm {

// Bad input: the message names the option and what is allowed.
class OptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;  // lo < value instead of lo <= value
  bool hiOpen = false;
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }
  static Range between(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
  std::string describe(const std::string& name) const;
};

class Options {
 public:
  explicit Options(const std::string& caption);

  void add(const std::string& name, double& target, const std::string& unit, const std::string& help, Range range);
  void add(const std::string& name, int& target, const std::string& help, Range range);
  void add(const std::string& name, long long& target, const std::string& help, Range range);
  void add(const std::string& name, std::string& target, const std::string& help,
           const std::vector<std::string>& allowed = {});
  void addSwitch(const std::string& name, bool& target, const std::string& help);

  // Parses the command line and the INI file named by --config (command line wins).
  // Returns false when --help was asked for (the help is printed). Throws OptionError.
  bool parse(int argc, const char* const* argv);
  // True when the user set the option (on the command line or in the config file).
  bool given(const std::string& name) const;
  JsonObject values() const;
  std::string help() const;

 private:
  void check() const;
  boost::program_options::options_description description_;
  boost::program_options::variables_map map_;
  std::vector<std::function<void()>> checks_;
  std::vector<std::function<void(JsonObject&)>> writers_;
  std::string config_;
  bool help_ = false;
};

}  // namespace dpm
