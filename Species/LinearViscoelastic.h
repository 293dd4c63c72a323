#pragma once
// Normal force of the linear spring-dashpot (Cundall and Strack): f = k_n delta + eta_n d(delta)/dt.
// There is no tension cut-off on the dashpot, so t_c and e of a pair follow the closed forms; the
// force acts while delta > 0.
#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

struct LinearViscoelastic {
  // Repulsive (elastic + dissipative) part of the normal force; 0 when not overlapping.
  static double repulsiveForce(const PairParameters& p, const ContactGeometry& g) {
    return g.overlap > 0.0 ? p.normalStiffness * g.overlap + p.normalDamping * g.overlapRate : 0.0;
  }
  // The dashpot part of the force (non-conservative).
  static double dampingForce(const PairParameters& p, const ContactGeometry& g) {
    return g.overlap > 0.0 ? p.normalDamping * g.overlapRate : 0.0;
  }
  static double elasticEnergy(const PairParameters& p, double overlap) {
    return overlap > 0.0 ? 0.5 * p.normalStiffness * overlap * overlap : 0.0;
  }
};

}  // namespace dpm
