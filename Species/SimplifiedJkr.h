#pragma once
// Cohesion slot, "sjkr": the simplified JKR of LIGGGHTS (cohesion sjkr), a pull proportional to the
// contact area, f_c = -k_c A, with k_c the cohesion energy density (J/m^3). A is Hertz's contact
// area pi a^2 = pi R* delta (LIGGGHTS uses the lens of the two spheres, which differs by O(delta/R)),
// so with the Hertz normal force the pull-off has a closed form:
//   f(delta) = 4/3 E* sqrt(R*) delta^1.5 - pi k_c R* delta  is least at delta* = (pi k_c)^2 R* / (4 E*^2),
//   where it pulls with  F_pull-off = (pi k_c)^3 R*^2 / (12 E*^2).
// It acts only in contact (no range beyond it).
#include <cmath>
#include <string>

#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

struct SimplifiedJkr {
  static constexpr const char* name = "sjkr";
  static constexpr const char* requiresNormal = "hertz";  // with a linear spring the pull would win
  static constexpr bool present = true, hasRange = false;
  using History = NoHistory<3>;

  static std::string refusal(const SpeciesParameters& s) {
    return s.surfaceEnergy > 0.0 ? "option --surface-energy: the linear adhesion needs --normal linear; with "
                                   "--normal hertz the simplified JKR takes --cohesion-energy-density" : "";
  }
  static double range(const PairParameters&, double) { return 0.0; }
  static double force(const PairParameters& p, double overlap, double effectiveRadius) {
    return overlap > 0.0 ? -M_PI * p.cohesionEnergyDensity * effectiveRadius * overlap : 0.0;
  }
  static double energy(const PairParameters& p, double overlap, double effectiveRadius) {
    return overlap > 0.0 ? -0.5 * M_PI * p.cohesionEnergyDensity * effectiveRadius * overlap * overlap : 0.0;
  }
  static double pullOffOverlap(const PairParameters& p, double effectiveRadius) {
    const double c = M_PI * p.cohesionEnergyDensity;
    return c * c * effectiveRadius / (4.0 * p.effectiveModulus * p.effectiveModulus);
  }
  static double pullOffForce(const PairParameters& p, double effectiveRadius) {
    const double c = M_PI * p.cohesionEnergyDensity;
    return c * c * c * effectiveRadius * effectiveRadius / (12.0 * p.effectiveModulus * p.effectiveModulus);
  }
};

}  // namespace dpm
