#pragma once
// Cohesion slot, "linear": the paper's reversible adhesion (eq. 2), a constant pull f_max while
// overlapping, falling linearly with stiffness k_adh to zero at overlap -f_max/k_adh.
// f_max (--adhesion-force-max) is either
//   pair:    3/2 pi gamma R_eff of each pair, the paper's text (ReversibleAdhesion), or
//   species: one constant per pair of species, PairParameters::adhesionForceMax (that of the
//            D50-D50 pair, walls included), as MercuryDPM's reversible adhesion has
//            (ReversibleAdhesionPerSpecies).
#include <string>

#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

template <bool PerSpecies>
struct LinearAdhesion {
  static constexpr const char* name = "linear";
  static constexpr const char* requiresNormal = "linear";  // k_adh follows k_n
  static constexpr bool present = true, hasRange = true;
  using History = NoHistory<3>;

  static std::string refusal(const SpeciesParameters& s) {
    return s.cohesionEnergyDensity > 0.0 ? "option --cohesion-energy-density: the simplified JKR needs --normal hertz; "
                                           "the linear adhesion takes --surface-energy" : "";
  }
  static double maximumForce(const PairParameters& p, double effectiveRadius) {
    if constexpr (PerSpecies) return (void)effectiveRadius, p.adhesionForceMax;
    else return p.adhesionForcePerRadius * effectiveRadius;
  }
  // How far apart (negative overlap) the pair still attracts.
  static double range(const PairParameters& p, double effectiveRadius) {
    return maximumForce(p, effectiveRadius) / p.adhesionStiffness;
  }
  // Adhesive normal force (<= 0, i.e. attractive).
  static double force(const PairParameters& p, double overlap, double effectiveRadius) {
    const double fmax = maximumForce(p, effectiveRadius);
    if (overlap >= 0.0) return -fmax;
    const double f = -(fmax + p.adhesionStiffness * overlap);
    return f < 0.0 ? f : 0.0;
  }
  // Potential energy, zero at and beyond the range; its derivative is force().
  static double energy(const PairParameters& p, double overlap, double effectiveRadius) {
    const double fmax = maximumForce(p, effectiveRadius);
    const double floor = -0.5 * fmax * fmax / p.adhesionStiffness;
    if (overlap >= 0.0) return floor - fmax * overlap;
    if (overlap <= -fmax / p.adhesionStiffness) return 0.0;
    return floor - fmax * overlap - 0.5 * p.adhesionStiffness * overlap * overlap;
  }
};

using ReversibleAdhesion = LinearAdhesion<false>;
using ReversibleAdhesionPerSpecies = LinearAdhesion<true>;

}  // namespace dpm
