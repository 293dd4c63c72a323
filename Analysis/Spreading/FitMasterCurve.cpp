// FitMasterCurve RUN... [--out fit.json] [--group-by KEY]: fits the paper's master curve
// cv = ((MF/d1)^p1 + (MF/d2)^p2)^-1 (MF in %) to the runs' summary.json files (a file, or a run
// folder holding one). Exit codes: 0 fitted, 1 the fit failed, 2 bad input (a message naming it:
// an unreadable or malformed summary, a run given twice, d1 or p1 not a positive finite number).
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "Analysis/Spreading/MasterCurveFit.h"
#include "Analysis/ToolMain.h"
#include "IO/AtomicFile.h"
#include "IO/JsonWriter.h"

namespace {

const char* const program = "FitMasterCurve";
constexpr std::uintmax_t maxSummaryBytes = 64u << 20;
constexpr int maxSummaryDepth = 100;

using BadInput = dpm::ToolBadInput;

struct Points {
  std::vector<double> mf, cv;
};

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::string summaryPath(const std::string& run) {
  std::error_code ec;
  return std::filesystem::is_directory(run, ec) ? (std::filesystem::path(run) / "summary.json").string() : run;
}

// The same summary.json named twice (a folder and its file, ./a and a, a link) would count its point twice.
void refuseRepeatedRuns(const std::vector<std::string>& runs) {
  std::map<std::string, std::string> seen;  // canonical summary path -> the RUN argument naming it
  for (const std::string& run : runs) {
    std::error_code ec;
    std::string key = std::filesystem::weakly_canonical(summaryPath(run), ec).string();
    if (ec) key = std::filesystem::absolute(summaryPath(run), ec).lexically_normal().string();
    const auto [at, fresh] = seen.emplace(key, run);
    if (!fresh)
      throw BadInput("run '" + run + "' is given twice" + (at->second == run ? "" : " (also as '" + at->second + "')") +
                     ": each run's point counts once");
  }
}

// The text of a summary.json; a file that cannot be one (unreadable, a folder, huge, nested deeper
// than any summary, which would overflow the JSON parser's stack) is bad input.
std::string readSummaryText(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw BadInput("cannot read '" + path + "': it is a folder");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > maxSummaryBytes)
    throw BadInput("'" + path + "' is " + std::to_string(size >> 20) + " MB: too large for a run's summary.json");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput("cannot read '" + path + "': " + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw BadInput("cannot read '" + path + "': " + std::strerror(errno));
  int depth = 0;
  bool inString = false, escaped = false;
  for (const char c : text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '{' || c == '[') {
      if (++depth > maxSummaryDepth)
        throw BadInput("'" + path + "' is nested deeper than " + std::to_string(maxSummaryDepth) +
                       " levels: not a run's summary.json");
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return text;
}

// Adds the run's (MF %, cv) to its group; runs without a cv or with MF = 0 are reported and skipped.
void readRun(const std::string& run, const std::string& groupBy, std::map<std::string, Points>& groups,
             std::size_t& skipped, bool quiet) {
  const std::string path = summaryPath(run);
  boost::property_tree::ptree tree;
  std::istringstream text(readSummaryText(path));
  try {
    boost::property_tree::read_json(text, tree);
  } catch (const boost::property_tree::json_parser_error& e) {
    throw BadInput("cannot read '" + path + "': " + e.message() + (e.line() ? " (line " + std::to_string(e.line()) + ")" : ""));
  }
  if (!tree.get_child_optional("mass_fraction"))
    throw BadInput("'" + path + "' has no mass_fraction: is it a spreading run's summary.json?");
  const auto mf = tree.get_optional<double>("mass_fraction");
  if (!mf || !std::isfinite(*mf) || *mf < 0.0 || *mf > 1.0)
    throw BadInput("'" + path + "': mass_fraction " +
                   (tree.get_child("mass_fraction").empty() ? "'" + tree.get<std::string>("mass_fraction") + "'"
                                                            : std::string("(an object or a list)")) +
                   " is not a fraction (a number in [0, 1])");
  std::string group = "all";
  if (!groupBy.empty()) {
    const auto value = tree.get_optional<std::string>(groupBy);
    if (!value || value->empty()) throw BadInput("'" + path + "' has no key '" + groupBy + "' to group by");
    group = *value;
  }
  const auto cv = tree.get_optional<double>("cv");  // null (an empty layer) reads as none
  if (!cv || !(*mf > 0.0) || !(*cv > 0.0) || !std::isfinite(*cv)) {
    ++skipped;
    if (!quiet) std::fprintf(stderr, "%s: skipping '%s' (MF = %g %%, no finite cv > 0)\n", program, path.c_str(), 100.0 * *mf);
    return;
  }
  groups[group].mf.push_back(100.0 * *mf);
  groups[group].cv.push_back(*cv);
}

dpm::JsonObject toJson(const dpm::MasterCurveFit& f) {
  dpm::JsonObject j;
  j.set("d1", f.curve.d1).set("p1", f.curve.p1);
  j.set("p2", f.curve.p2).set("p2_sigma", f.p2Sigma);
  j.set("d2", f.curve.d2).set("d2_sigma", f.d2Sigma);
  j.set("correlation_p2_d2", f.correlation);
  j.set("n", f.n).set("residual_rms", f.residualRms).set("residual_sigma", f.residualSigma);
  j.set("converged", f.converged).set("lm_status", f.status);
  return j;
}

int run(int argc, char** argv) {
  namespace po = boost::program_options;
  std::vector<std::string> runs;
  std::string out, groupBy;
  dpm::MasterCurve fixed;
  bool quiet = false;
  po::options_description visible(std::string("Usage: ") + program +
                                  " RUN... [options]\nFits cv = ((MF/d1)^p1 + (MF/d2)^p2)^-1 (MF in %) to the runs' "
                                  "summary.json (RUN: the file or its run folder)");
  visible.add_options()("help,h", "print this help and exit")(
      "out", po::value<std::string>(&out), "write the fit (p2, d2, their sigmas, n, residual rms) to this JSON file")(
      "group-by", po::value<std::string>(&groupBy),
      "fit each value of this summary key separately (e.g. tool, parameters.tool-speed)")(
      "d1", po::value<double>(&fixed.d1)->default_value(20.0), "fixed d1 [%]")(
      "p1", po::value<double>(&fixed.p1)->default_value(0.5), "fixed p1")("quiet", po::bool_switch(&quiet),
                                                                           "print only errors");
  po::options_description all;
  all.add(visible).add_options()("run", po::value<std::vector<std::string>>(&runs));
  po::positional_options_description positional;
  positional.add("run", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw BadInput(e.what());
  }
  if (vm.count("help")) {
    std::cout << visible << "\n";
    return 0;
  }
  if (runs.empty()) throw BadInput("no runs given (see --help)");
  if (!(fixed.d1 > 0.0) || !std::isfinite(fixed.d1))
    throw BadInput("option --d1: " + number(fixed.d1) + " is out of range; allowed: 0 < d1 < inf");
  if (!(fixed.p1 > 0.0) || !std::isfinite(fixed.p1))
    throw BadInput("option --p1: " + number(fixed.p1) + " is out of range; allowed: 0 < p1 < inf");
  refuseRepeatedRuns(runs);

  std::map<std::string, dpm::MasterCurveFit> fits;
  std::map<std::string, Points> groups;
  std::size_t skipped = 0;
  for (const std::string& r : runs) readRun(r, groupBy, groups, skipped, quiet);
  if (groups.empty()) throw BadInput("no run has a finite cv > 0 and MF > 0: nothing to fit");
  for (const auto& [name, points] : groups) {
    if (points.mf.size() < 3)
      throw BadInput("too few points" + (groupBy.empty() ? std::string() : " in group '" + name + "'") + ": " +
                     std::to_string(points.mf.size()) + " (at least 3 are needed to fit p2 and d2 with uncertainties)");
    fits[name] = dpm::fitMasterCurve(points.mf, points.cv, fixed);
  }

  bool allConverged = true;
  for (const auto& [name, f] : fits) {
    allConverged = allConverged && f.converged;
    if (!quiet || !f.converged)
      std::printf("%s: %s%sn = %zu, p2 = %.4g +- %.2g, d2 = %.4g +- %.2g %%, residual rms %.3g%s\n", program,
                  groupBy.empty() ? "" : name.c_str(), groupBy.empty() ? "" : ": ", f.n, f.curve.p2, f.p2Sigma,
                  f.curve.d2, f.d2Sigma, f.residualRms, f.converged ? "" : " (NOT CONVERGED)");
  }
  if (!out.empty()) {
    dpm::JsonObject j;
    j.set("model", "cv = ((MF/d1)^p1 + (MF/d2)^p2)^-1, MF in percent");
    j.set("runs", runs.size()).set("skipped", skipped);
    if (groupBy.empty()) {
      j.merge(toJson(fits.begin()->second));
    } else {
      dpm::JsonObject byGroup;
      for (const auto& [name, f] : fits) byGroup.set(name, toJson(f));
      j.set("group_by", groupBy).set("groups", byGroup);
    }
    try {
      dpm::writeFileAtomically(out, j.str() + "\n");
    } catch (const std::exception& e) {
      throw BadInput(std::string("option --out: ") + e.what());
    }
  }
  if (!allConverged) {
    std::fprintf(stderr, "%s: error: the fit did not converge\n", program);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return dpm::runTool(program, [&] { return run(argc, argv); }); }
