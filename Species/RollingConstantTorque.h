#pragma once
// Rolling slot, "cdt": the constant directional torque of EDEM and LIGGGHTS ("type A",
// rolling_friction cdt; Ai et al. 2011): M_r = -mu_r max(f_n, 0) R* w_r / |w_r| on i, -M_r on j, with
// w_r the rolling part of w_i - w_j (its twist about n removed). No history and no stored
// energy: all its work is dissipated. Like the originals it has no rest state: at a standstill the
// torque reverses every step, which leaves a jitter of the spin of about M_r dt / I.
#include <cmath>

#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

struct RollingConstantTorque {
  static constexpr const char* name = "cdt";
  static constexpr const char* requiresNormal = nullptr;  // any normal law
  static constexpr bool present = true, needsMass = false;
  using History = NoHistory<2>;

  static void apply(const PairParameters& p, const ContactGeometry& g, double repulsiveForce, double /*dt*/,
                    History&, ContactResponse& r) {
    const Vec3 rolling = g.dashpotSpin - g.normal * g.normal.dot(g.dashpotSpin);  // a velocity-dependent torque
    const double speed = rolling.norm();
    if (!(speed > 0.0)) return;
    if (!(repulsiveForce > 0.0)) return;  // no torque while the normal dashpot pulls (as for Mindlin)
    const Vec3 torque = (-p.rollingFriction * repulsiveForce * g.effectiveRadius / speed) * rolling;
    r.torqueI += torque;
    r.torqueJ -= torque;
    r.rollingTorque += torque;
  }
  static double energy(const PairParameters&, const History&) { return 0.0; }
};

}  // namespace dpm
