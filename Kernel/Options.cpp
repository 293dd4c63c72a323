#include "Kernel/Options.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace dpm {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string withUnit(const std::string& help, const std::string& unit) {
  return unit.empty() ? help : help + " [" + unit + "]";
}
}  // namespace

bool Range::contains(double v) const {
  if (!(v == v)) return false;
  const bool aboveLo = loOpen ? v > lo : v >= lo;
  const bool belowHi = hiOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Range::describe(const std::string& name) const {
  std::string s;
  if (lo > -std::numeric_limits<double>::infinity()) s += number(lo) + (loOpen ? " < " : " <= ");
  s += name;
  if (hi < std::numeric_limits<double>::infinity()) s += (hiOpen ? " < " : " <= ") + number(hi);
  return s;
}

Options::Options(const std::string& caption) : description_(caption) {
  description_.add_options()("help,h", po::bool_switch(&help_), "print this help and exit")(
      "config", po::value<std::string>(&config_), "INI file with any of these options (name = value); "
                                                   "the command line wins");
}

void Options::add(const std::string& name, double& target, const std::string& unit, const std::string& help,
                  Range range) {
  description_.add_options()(name.c_str(), po::value<double>(&target)->default_value(target, number(target)),
                             withUnit(help, unit).c_str());
  checks_.push_back([name, &target, range] {
    if (!range.contains(target))
      throw OptionError("option --" + name + ": " + number(target) + " is out of range; allowed: " +
                        range.describe(name));
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::add(const std::string& name, long long& target, const std::string& help, Range range) {
  description_.add_options()(name.c_str(), po::value<long long>(&target)->default_value(target), help.c_str());
  checks_.push_back([name, &target, range] {
    if (!range.contains(double(target)))
      throw OptionError("option --" + name + ": " + std::to_string(target) + " is out of range; allowed: " +
                        range.describe(name));
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::add(const std::string& name, int& target, const std::string& help, Range range) {
  description_.add_options()(name.c_str(), po::value<int>(&target)->default_value(target), help.c_str());
  checks_.push_back([name, &target, range] {
    if (!range.contains(double(target)))
      throw OptionError("option --" + name + ": " + std::to_string(target) + " is out of range; allowed: " +
                        range.describe(name));
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::add(const std::string& name, std::string& target, const std::string& help,
                  const std::vector<std::string>& allowed) {
  std::string text = help;
  if (!allowed.empty()) {
    text += " (one of:";
    for (const auto& a : allowed) text += " " + a;
    text += ")";
  }
  description_.add_options()(name.c_str(), po::value<std::string>(&target)->default_value(target), text.c_str());
  checks_.push_back([name, &target, allowed] {
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), target) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw OptionError("option --" + name + ": '" + target + "' is not allowed; allowed: " + list);
    }
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::addSwitch(const std::string& name, bool& target, const std::string& help) {
  description_.add_options()(name.c_str(), po::bool_switch(&target), help.c_str());
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

bool Options::parse(int argc, const char* const* argv) {
  try {
    po::store(po::parse_command_line(argc, argv, description_), map_);
    if (map_.count("config")) {
      const std::string file = map_["config"].as<std::string>();
      std::ifstream in(file);
      if (!in) throw OptionError("option --config: cannot read '" + file + "'");
      try {
        po::store(po::parse_config_file(in, description_), map_);
      } catch (const po::error& e) {
        throw OptionError("option --config: '" + file + "' is malformed: " + e.what());
      }
    }
    po::notify(map_);
  } catch (const OptionError&) {
    throw;
  } catch (const po::error& e) {
    throw OptionError(std::string(e.what()) + " (see --help)");
  }
  if (help_) {
    std::cout << help();
    return false;
  }
  check();
  return true;
}

void Options::check() const {
  for (const auto& c : checks_) c();
}

bool Options::given(const std::string& name) const {
  const auto it = map_.find(name);
  return it != map_.end() && !it->second.defaulted();
}

JsonObject Options::values() const {
  JsonObject j;
  for (const auto& w : writers_) w(j);
  return j;
}

std::string Options::help() const {
  std::ostringstream s;
  s << description_;
  return s.str();
}

}  // namespace dpm
