#include "Drivers/Spreading/PowderParameters.h"

#include <cmath>
#include <stdexcept>

namespace dpm {

void PowderParameters::addMaterialOptions(Options& o) {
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
}

void PowderParameters::addCohesionAndSizeOptions(Options& o) {
  o.add("bond-number", bondNumber, "-", "Bo_50 = 9 gamma / (4 rho D50^2 g) (Table 2: 0, 4, 15); "
        "sets the surface energy", Range::between(0.0, 1e4));
  o.add("surface-energy", surfaceEnergy, "J/m^2", "surface energy gamma (instead of --bond-number)",
        Range::between(0.0, 10.0));
  o.add("d10", d10, "m", "PSD (number based): 10 % quantile of the diameter", Range::above(0.0));
  o.add("d50", d50, "m", "PSD: median diameter", Range::above(0.0));
  o.add("d90", d90, "m", "PSD: 90 % quantile of the diameter", Range::above(0.0));
  o.add("d-min", dMin, "m", "PSD: smallest diameter (clipped)", Range::above(0.0));
  o.add("d-max", dMax, "m", "PSD: largest diameter (clipped)", Range::above(0.0));
}

void PowderParameters::finalise(const Options& o) {
  if (o.given("bond-number") && o.given("surface-energy"))
    throw OptionError("options --bond-number and --surface-energy: give one of them, not both");
  if (o.given("bond-number") || bondNumber > 0.0) surfaceEnergy = surfaceEnergyFromBondNumber(bondNumber);
  if (!(dMin < d10 && d10 < d50 && d50 < d90 && d90 < dMax))
    throw OptionError("options --d-min, --d10, --d50, --d90, --d-max: need d-min < d10 < d50 < d90 < d-max");
  try {
    (void)sizeDistribution();
  } catch (const std::invalid_argument& e) {
    throw OptionError(std::string("options --d-min, --d10, --d50, --d90, --d-max: ") + e.what());
  }
}

SpeciesParameters PowderParameters::species() const {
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

SpeciesParameters PowderParameters::speciesWithFriction(double slidingFriction, double rollingFriction) const {
  SpeciesParameters s = species();
  s.slidingFriction = slidingFriction;
  s.rollingFriction = rollingFriction;
  return s;
}

}  // namespace dpm
