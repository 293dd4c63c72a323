#pragma once
// Normal slot, "linear": the linear spring-dashpot (Cundall and Strack), f = k_n delta + eta_n d(delta)/dt.
// There is no tension cut-off on the dashpot, so t_c and e of a pair follow the closed forms; the
// force acts while delta > 0.
#include <string>

#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

struct LinearViscoelastic {
  static constexpr const char* name = "linear";
  static constexpr bool needsMass = false;
  using History = NoHistory<0>;
  // Repulsive (elastic + dissipative) part of the normal force, its dashpot part in `damping`; 0 when
  // not overlapping.
  static double repulsiveForce(const PairParameters& p, const ContactGeometry& g, History&, double& damping) {
    if (!(g.overlap > 0.0)) return 0.0;
    damping = p.normalDamping * g.overlapRate;
    return p.normalStiffness * g.overlap + damping;
  }
  static double elasticEnergy(const PairParameters& p, double overlap, double /*effectiveRadius*/, const History&) {
    return overlap > 0.0 ? 0.5 * p.normalStiffness * overlap * overlap : 0.0;
  }
  static std::string refusal(const SpeciesParameters&) { return ""; }
  // t_c, e and the stable step of a pair (radiusJ = 0: a wall), from the closed forms.
  static OscillatorProperties collision(const SpeciesParameters& mixed, const PairParameters&, double radiusI,
                                        double radiusJ, double /*speed*/, DashpotVelocity dashpots) {
    OscillatorProperties o = normalCollision(mixed, radiusI, radiusJ);
    o.stableTimeStep = stableTimeStep(mixed, radiusI, radiusJ, dashpots);
    return o;
  }
};

}  // namespace dpm
