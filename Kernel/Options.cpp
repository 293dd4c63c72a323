#include "Kernel/Options.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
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
bool unbounded(const Range& r) {
  return r.lo == -std::numeric_limits<double>::infinity() && r.hi == std::numeric_limits<double>::infinity();
}
// The help of a ranged option ends with the range that the checks enforce.
std::string withRange(const std::string& help, const Range& range, const std::string& name) {
  return unbounded(range) ? help : help + "; allowed: " + range.describe(name);
}
}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;  // no option takes NaN or an infinity, bounded or not
  const bool aboveLo = loOpen ? v > lo : v >= lo;
  const bool belowHi = hiOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Range::describe(const std::string& name) const {
  if (unbounded(*this)) return name + " any finite number";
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
                             withRange(withUnit(help, unit), range, name).c_str());
  checks_.push_back([name, &target, range] {
    if (!range.contains(target))
      throw OptionError("option --" + name + ": " + number(target) + " is out of range; allowed: " +
                        range.describe(name));
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::add(const std::string& name, long long& target, const std::string& help, Range range) {
  description_.add_options()(name.c_str(), po::value<long long>(&target)->default_value(target),
                             withRange(help, range, name).c_str());
  checks_.push_back([name, &target, range] {
    if (!range.contains(double(target)))
      throw OptionError("option --" + name + ": " + std::to_string(target) + " is out of range; allowed: " +
                        range.describe(name));
  });
  writers_.push_back([name, &target](JsonObject& j) { j.set(name, target); });
}

void Options::add(const std::string& name, int& target, const std::string& help, Range range) {
  description_.add_options()(name.c_str(), po::value<int>(&target)->default_value(target),
                             withRange(help, range, name).c_str());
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

namespace {
// The text of a driver config file, ready for Boost's parser: a UTF-8 byte-order mark dropped, and
// comments removed as the study files' reader does (a line starting with '#' or ';', or either
// after white space).
std::string configText(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw OptionError("option --config: cannot read '" + file + "': not a file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream raw;
  raw << in.rdbuf();
  if (!in) throw OptionError("option --config: cannot read '" + file + "'");
  std::string text = raw.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  if (text.find('\0') != std::string::npos)
    throw OptionError("option --config: '" + file + "' is not a text file");
  std::istringstream lines(text);
  std::string line, out;
  while (std::getline(lines, line)) {
    for (std::size_t k = 0; k < line.size(); ++k)
      if ((line[k] == '#' || line[k] == ';') && (k == 0 || std::isspace(static_cast<unsigned char>(line[k - 1])))) {
        line.erase(k);
        break;
      }
    out += line + "\n";
  }
  return out;
}
}  // namespace

bool Options::parse(int argc, const char* const* argv) {
  try {
    const po::parsed_options parsed = po::command_line_parser(argc, argv).options(description_).run();
    for (const auto& o : parsed.options)
      if (o.position_key >= 0 || o.string_key.empty())
        throw OptionError("unexpected argument '" + (o.original_tokens.empty() ? std::string() : o.original_tokens[0]) +
                          "': every option takes the form --name value (a switch takes no value; see --help)");
    po::store(parsed, map_);
    if (map_.count("config")) {
      const std::string file = map_["config"].as<std::string>();
      std::istringstream in(configText(file));
      try {
        const po::parsed_options fromFile = po::parse_config_file(in, description_);
        for (const auto& o : fromFile.options)
          if (o.string_key == "config")
            throw OptionError("option --config: '" + file + "' names another config file (config = ...); "
                              "give one file only");
        po::store(fromFile, map_);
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
