// MeasureLayer --run RUN [--cg-width W] [--cg-cutoff C] [--cg-grid N] [--cg-bins B]: measures the
// layer uniformity of a finished spreading run again, from its run.h5 (RUN: the file or the run's
// folder), with other coarse-graining settings than the run had; the particles are the run's last
// snapshot, the layer region and periodic width the run's own. Prints JSON: the keys of
// summary.json's uniformity part (cv, phi_bar_mean, ..., cv_xy, cg_width, cg_cutoff, cg_grid) and
// the run's mass_fraction. With the run's own settings the values equal its summary.json's.
// Exit codes: 0 measured, 1 a failure while measuring, 2 bad input (a message naming it).
#include <hdf5.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "Analysis/Spreading/LayerUniformity.h"
#include "Analysis/ToolMain.h"
#include "Boundaries/PeriodicBox.h"
#include "IO/SnapshotReader.h"
#include "Kernel/Options.h"

namespace {

const char* const program = "MeasureLayer";

using BadInput = dpm::ToolBadInput;

std::string runFile(const std::string& run) {
  std::error_code ec;
  return std::filesystem::is_directory(run, ec) ? (std::filesystem::path(run) / "run.h5").string() : run;
}

// What the measurement needs from a finished spreading run's file; anything else is bad input.
struct RunDescription {
  double width, gap, density, layerXMin, layerXMax, massFraction;
};

RunDescription describe(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw BadInput("option --run: cannot open '" + path + "' as an HDF5 file");
  auto number = [&](const char* object, const char* name) {
    double value = 0.0;
    const hid_t a = H5Aexists_by_name(file, object, name, H5P_DEFAULT) > 0
                        ? H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT)
                        : -1;
    const bool read = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, &value) >= 0;
    if (a >= 0) H5Aclose(a);
    if (!read) {
      H5Fclose(file);
      throw BadInput("option --run: '" + path + "' lacks the attribute " + object + " " + name +
                     ": it is not a finished spreading run");
    }
    return value;
  };
  const RunDescription d{number("/parameters", "width"), number("/parameters", "gap"),
                         number("/parameters", "density"), number("/layer", "layer_x_min"),
                         number("/layer", "layer_x_max"), number("/layer", "mass_fraction")};
  H5Fclose(file);
  return d;
}

int run(int argc, char** argv) {
  std::string runPath;
  dpm::CgSettings cg;
  dpm::Options o(std::string(program) +
                 ": the layer uniformity of a finished spreading run, measured again from its run.h5 "
                 "with the coarse-graining settings given here");
  o.add("run", runPath, "the run's run.h5, or the folder that holds it");
  cg.addOptions(o);
  try {
    if (!o.parse(argc, argv)) return 0;
  } catch (const dpm::OptionError& e) {
    throw BadInput(e.what());
  }
  if (runPath.empty()) throw BadInput("option --run is required: a finished spreading run's run.h5 or its folder");
  const std::string path = runFile(runPath);
  if (!std::filesystem::is_regular_file(path)) throw BadInput("option --run: '" + path + "' does not exist");
  const RunDescription d = describe(path);

  dpm::ParticleStore particles;
  const double time = dpm::readSnapshot(path, -1, d.density, 0, particles);
  dpm::PeriodicBox box;
  box.setPeriodic(1, 0.0, d.width);
  const dpm::LayerVolume layer{d.layerXMin, d.layerXMax, d.width, d.gap};
  const dpm::LayerUniformity u = dpm::LayerUniformity::measure(particles, box, layer, cg);

  dpm::JsonObject j;
  j.set("run", path);
  j.set("time", time);
  j.set("particles", particles.size());
  j.set("mass_fraction", d.massFraction);
  u.write(j);
  j.set("cg_bins", cg.bins);
  std::cout << j.str() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return dpm::runTool(program, [&] { return run(argc, argv); }); }
