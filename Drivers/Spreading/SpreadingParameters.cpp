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
  o.add("density", density, "kg/m^3", "particle density (Table 1)", Range::above(0.0));
  o.add("kn", kn, "kg/s^2", "normal stiffness k_n (Table 1)", Range::above(0.0));
  o.add("eta-n", etaN, "kg/s", "normal damping eta_n (Table 1)", Range::atLeast(0.0));
  o.add("adhesion-stiffness-ratio", adhesionStiffnessRatio, "-", "k_adh / k_n (Table 1: 0.5)", Range::above(0.0));
  o.add("youngs-modulus", youngsModulus, "Pa", "Young's modulus E (--normal hertz; Ti-6Al-4V: 1.1e11, with a "
        "time step about 100 times shorter than the paper's)", Range::atLeast(0.0));
  o.add("poisson-ratio", poissonRatio, "-", "Poisson's ratio nu (--normal hertz)", {-1.0, 0.5, true, true});
  o.add("restitution", restitution, "-", "restitution of the Hertz dashpot (--normal hertz); 0: that of the "
        "linear law's D50 pair (from --kn, --eta-n)", Range::between(0.0, 1.0));
  o.add("mu-s", muS, "-", "sliding friction coefficient (Table 2: 0.05 .. 0.5)", Range::between(0.0, 10.0));
  o.add("mu-r", muR, "-", "rolling friction coefficient (Table 2: 0.005 .. 0.4)", Range::between(0.0, 10.0));
  o.add("tool-mu-s", toolMuS, "-", "sliding friction coefficient of the powder against the tool (blade, "
        "roller); default: --mu-s", Range::between(0.0, 10.0));
  o.add("tool-mu-r", toolMuR, "-", "rolling friction coefficient of the powder against the tool; default: --mu-r",
        Range::between(0.0, 10.0));
  o.add("substrate-mu-s", substrateMuS, "-", "sliding friction coefficient of the powder against the substrate "
        "(base plate); default: --mu-s", Range::between(0.0, 10.0));
  o.add("substrate-mu-r", substrateMuR, "-", "rolling friction coefficient of the powder against the substrate; "
        "default: --mu-r", Range::between(0.0, 10.0));
  o.add("bond-number", bondNumber, "-", "Bo_50 = 9 gamma / (4 rho D50^2 g) (Table 2: 0, 4, 15); "
        "sets the surface energy", Range::between(0.0, 1e4));
  o.add("surface-energy", surfaceEnergy, "J/m^2", "surface energy gamma (instead of --bond-number)",
        Range::between(0.0, 10.0));
  o.add("d10", d10, "m", "PSD (number based): 10 % quantile of the diameter", Range::above(0.0));
  o.add("d50", d50, "m", "PSD: median diameter", Range::above(0.0));
  o.add("d90", d90, "m", "PSD: 90 % quantile of the diameter", Range::above(0.0));
  o.add("d-min", dMin, "m", "PSD: smallest diameter (clipped)", Range::above(0.0));
  o.add("d-max", dMax, "m", "PSD: largest diameter (clipped)", Range::above(0.0));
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
  if (o.given("bond-number") && o.given("surface-energy"))
    throw OptionError("options --bond-number and --surface-energy: give one of them, not both");
  if (o.given("bond-number") || bondNumber > 0.0) surfaceEnergy = surfaceEnergyFromBondNumber(bondNumber);
  if (!(dMin < d10 && d10 < d50 && d50 < d90 && d90 < dMax))
    throw OptionError("options --d-min, --d10, --d50, --d90, --d-max: need d-min < d10 < d50 < d90 < d-max");
  if (!(heapXMin < heapXMax)) throw OptionError("options --heap-x-min, --heap-x-max: need heap-x-min < heap-x-max");
  if (!(heapXMax < length)) throw OptionError("option --heap-x-max: must be below --length");
  if (!(layerXMin < layerXMax && layerXMax <= length))
    throw OptionError("options --layer-x-min, --layer-x-max: need layer-x-min < layer-x-max <= length");
  if (!(heapXMax - heapXMin >= dMax))
    throw OptionError("options --heap-x-min, --heap-x-max: the heap box must be at least one largest diameter "
                      "(--d-max, " + text(dMax) + " m) long");
  // what the options ask of memory, before anything is allocated: the particle count (about 600
  // bytes each) and the insertion box's overlap grid (cells of the largest diameter)
  double meanVolume = 0.0;
  try {
    meanVolume = ParticleSizeDistribution(d10, d50, d90, dMin, dMax).meanVolume();
  } catch (const std::invalid_argument& e) {
    throw OptionError(std::string("options --d-min, --d10, --d50, --d90, --d-max: ") + e.what());
  }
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

SpeciesParameters SpreadingParameters::species() const {
  SpeciesParameters s;
  s.density = density;
  s.setNormal(kn, etaN);
  s.adhesionStiffness = adhesionStiffnessRatio * kn;
  s.slidingFriction = muS;
  s.rollingFriction = muR;
  s.surfaceEnergy = surfaceEnergy;
  if (normalModel == "hertz") {
    s.youngsModulus = youngsModulus;
    s.poissonRatio = poissonRatio;
    s.restitution = restitution > 0.0 ? restitution : normalCollision(s, 0.5 * d50, 0.5 * d50).restitution;
    if (surfaceEnergy > 0.0 && youngsModulus > 0.0) {
      // the simplified JKR's pull-off (pi k_c)^3 R*^2 / (12 E*^2) equal to 3/2 pi gamma R* of the D50 pair
      const double reff = 0.25 * d50, estar = youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
      const double pullOff = 1.5 * M_PI * surfaceEnergy * reff;
      s.cohesionEnergyDensity = std::cbrt(12.0 * estar * estar * pullOff / (reff * reff)) / M_PI;
      s.surfaceEnergy = 0.0;
    }
  }
  return s;
}

SpeciesParameters SpreadingParameters::toolSpecies() const {
  SpeciesParameters s = species();
  s.slidingFriction = toolMuS;
  s.rollingFriction = toolMuR;
  return s;
}

SpeciesParameters SpreadingParameters::substrateSpecies() const {
  SpeciesParameters s = species();
  s.slidingFriction = substrateMuS;
  s.rollingFriction = substrateMuR;
  return s;
}

}  // namespace dpm
