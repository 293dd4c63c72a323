// FitMasterCurve RUN... [--out fit.json] [--group-by KEY]: fits the paper's master curve
// cv = ((MF/d1)^p1 + (MF/d2)^p2)^-1 (MF in %) to the runs' summary.json files (a file, or a run
// folder holding one). Exit codes: 0 fitted, 1 the fit failed, 2 bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "Analysis/Spreading/MasterCurveFit.h"
#include "IO/AtomicFile.h"
#include "IO/JsonWriter.h"

namespace {

const char* const program = "FitMasterCurve";

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Points {
  std::vector<double> mf, cv;
};

std::string summaryPath(const std::string& run) {
  return std::filesystem::is_directory(run) ? (std::filesystem::path(run) / "summary.json").string() : run;
}

// Adds the run's (MF %, cv) to its group; runs without a cv or with MF = 0 are reported and skipped.
void readRun(const std::string& run, const std::string& groupBy, std::map<std::string, Points>& groups,
             std::size_t& skipped, bool quiet) {
  const std::string path = summaryPath(run);
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::read_json(path, tree);
  } catch (const boost::property_tree::json_parser_error& e) {
    throw BadInput("cannot read '" + path + "': " + e.message() + (e.line() ? " (line " + std::to_string(e.line()) + ")" : ""));
  }
  const auto mf = tree.get_optional<double>("mass_fraction");
  if (!mf) throw BadInput("'" + path + "' has no mass_fraction: is it a spreading run's summary.json?");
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
  if (!(fixed.d1 > 0.0)) throw BadInput("option --d1 must be positive");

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

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}
