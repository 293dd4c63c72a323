#include "Drivers/Spreading/SpreadingParameters.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "Boundaries/ParticleSizeDistribution.h"

namespace dpm {

namespace {
std::string text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}
}  // namespace

void SpreadingParameters::addOptions(Options& o) {
  o.add("preset", preset, "scene: small (default, minutes) or paper (the full scene of the paper; options given "
        "explicitly still win)", {"small", "paper"});
  addMaterialOptions(o);
  o.add("tool-mu-s", toolMuS, "-", "sliding friction coefficient of the powder against the tool (blade, "
        "roller); default: --mu-s", Range::between(0.0, 10.0));
  o.add("tool-mu-r", toolMuR, "-", "rolling friction coefficient of the powder against the tool; default: --mu-r",
        Range::between(0.0, 10.0));
  o.add("substrate-mu-s", substrateMuS, "-", "sliding friction coefficient of the powder against the substrate "
        "(base plate); default: --mu-s", Range::between(0.0, 10.0));
  o.add("substrate-mu-r", substrateMuR, "-", "rolling friction coefficient of the powder against the substrate; "
        "default: --mu-r", Range::between(0.0, 10.0));
  addCohesionAndSizeOptions(o);
  o.add("tool-speed", toolSpeed, "m/s", "spreading speed v_T (paper: 0.01, 0.05, 0.1; preset small: 0.1)",
        {0.0, 10.0, true, false});
  o.add("gap", gap, "m", "gap between the tool and the substrate, also the layer height", Range::above(0.0));
  o.add("roller-radius", rollerRadius, "m", "roller radius (turns at -v_T / radius)", Range::above(0.0));
  o.add("blade-thickness", bladeThickness, "m", "blade thickness in x", Range::above(0.0));
  o.add("width", width, "m", "periodic width of the bed in y (paper: 1e-3)", Range::above(0.0));
  o.add("length", length, "m", "particles past x = length are deleted (paper: 10e-3)", Range::above(0.0));
  o.add("powder-volume", powderVolume, "m^3", "solid volume of powder inserted (paper: 0.7e-9)", Range::above(0.0));
  o.add("heap-x-min", heapXMin, "m", "insertion box starts at x (the tool starts just behind it; paper 0.5e-3)",
        Range::atLeast(0.0));
  o.add("heap-x-max", heapXMax, "m", "insertion box ends at x (paper: 2.5e-3)", Range::above(0.0));
  o.add("insertion-packing", insertionPacking, "-", "solid fraction of the insertion box (sets its height)",
        {0.0, 0.5, true, false});
  o.add("layer-x-min", layerXMin, "m", "layer volume of MF starts at x (paper scene: 2.5e-3)", Range::atLeast(0.0));
  o.add("layer-x-max", layerXMax, "m", "layer volume of MF ends at x (paper scene: 9.5e-3)", Range::above(0.0));
  o.add("size-classes", sizeClasses, "number of diameter classes of the retained-PSD result", Range::between(1, 1000));
  o.add("settle-speed", settleSpeed, "m/s", "the heap is settled when the rms particle speed is below this",
        Range::above(0.0));
  o.add("settle-time-max", settleTimeMax, "s", "the tool starts at the latest after this time", Range::above(0.0));
  o.add("static-speed", staticSpeed, "m/s", "the layer is static when the rms particle speed is below this",
        Range::above(0.0));
  o.add("relax-time-max", relaxTimeMax, "s", "longest relaxation after the tool has stopped", Range::atLeast(0.0));
}

void SpreadingParameters::finalise(const Options& o) {
  if (preset == "paper") {
    const std::map<std::string, std::pair<double*, double>> paper = {
        {"tool-speed", {&toolSpeed, 0.01}},     {"width", {&width, 1e-3}},
        {"length", {&length, 10e-3}},           {"powder-volume", {&powderVolume, 0.7e-9}},
        {"heap-x-min", {&heapXMin, 0.5e-3}},    {"heap-x-max", {&heapXMax, 2.5e-3}},
        {"layer-x-min", {&layerXMin, 2.5e-3}},  {"layer-x-max", {&layerXMax, 9.5e-3}},
        {"settle-time-max", {&settleTimeMax, 0.1}}};
    for (const auto& [name, target] : paper)
      if (!o.given(name)) *target.first = target.second;
  }
  // the wall friction follows the powder's unless given (so the run records what it used)
  if (!o.given("tool-mu-s")) toolMuS = muS;
  if (!o.given("tool-mu-r")) toolMuR = muR;
  if (!o.given("substrate-mu-s")) substrateMuS = muS;
  if (!o.given("substrate-mu-r")) substrateMuR = muR;
  PowderParameters::finalise(o);
  if (!(heapXMin < heapXMax)) throw OptionError("options --heap-x-min, --heap-x-max: need heap-x-min < heap-x-max");
  if (!(heapXMax < length)) throw OptionError("option --heap-x-max: must be below --length");
  if (!(layerXMin < layerXMax && layerXMax <= length))
    throw OptionError("options --layer-x-min, --layer-x-max: need layer-x-min < layer-x-max <= length");
  if (!(heapXMax - heapXMin >= dMax))
    throw OptionError("options --heap-x-min, --heap-x-max: the heap box must be at least one largest diameter "
                      "(--d-max, " + text(dMax) + " m) long");
  // what the options ask of memory, before anything is allocated: the particle count (about 600
  // bytes each) and the insertion box's overlap grid (cells of the largest diameter)
  const double meanVolume = sizeDistribution().meanVolume();
  const double particles = powderVolume / meanVolume;
  if (!(particles <= maxParticles))
    throw OptionError("option --powder-volume: " + text(powderVolume) + " m^3 makes about " +
                      text(particles) + " particles; allowed: at most " + text(maxParticles));
  const double boxHeight = powderVolume / ((heapXMax - heapXMin) * width * insertionPacking);
  const double cells = std::ceil((heapXMax - heapXMin) / dMax) * std::ceil(width / dMax) * std::ceil(boxHeight / dMax);
  if (!(cells <= maxParticles))
    throw OptionError("option --insertion-packing: " + text(insertionPacking) +
                      " makes the insertion box " + text(boxHeight) + " m tall (" + text(cells) +
                      " cells of the largest diameter); allowed: at most " + text(maxParticles) +
                      " cells (raise --insertion-packing or lengthen the heap box)");
  if (!(width >= 2.0 * (dMax + 0.1 * dMin)))
    throw OptionError("option --width: the periodic width must be at least twice the largest diameter plus the "
                      "neighbour skin, i.e. > " + std::to_string(2.0 * (dMax + 0.1 * dMin)) + " m");
}

}  // namespace dpm
