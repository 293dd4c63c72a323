#pragma once
// Rolling slot, "spring": a virtual spring-dashpot force f_r driven by the rolling velocity
// 2 R_eff (w_i - w_j) x n, with yield |f_r| <= mu_r |f_n - f_adh|, giving the torque
// M_r = 2 R_eff n x f_r on i and -M_r on j.
// The arm is the effective diameter 2 R_eff, as in MercuryDPM, which produced the paper's results,
// and as the paper's statement mu_r = c/(2R) for a polygon requires; the paper's Methods write R_eff.
#include "Species/PairParameters.h"
#include "Species/TangentialSpring.h"

namespace dpm {

struct RollingFriction {
  static constexpr const char* name = "spring";
  static constexpr const char* requiresNormal = "linear";  // k_r and eta_r follow k_n and eta_n
  static constexpr bool present = true, needsMass = false;
  struct History {
    Vec3 spring = Vec3::Zero();
    void swapPartners() {}  // (w_i - w_j) x n is the same seen from j
    bool isZero() const { return spring.isZero(0.0); }
  };
  static double arm(double effectiveRadius) { return 2.0 * effectiveRadius; }

  static void apply(const PairParameters& p, const ContactGeometry& g, double repulsiveForce, double dt, History& h,
                    ContactResponse& r) {
    const double a = arm(g.effectiveRadius);
    const Vec3 rollingVelocity = a * g.relativeSpin.cross(g.normal);
    double released = 0.0;
    const Vec3 f = TangentialSpring::advance(p.rollingStiffness, p.rollingDamping, p.rollingFriction, repulsiveForce,
                                             g.normal, rollingVelocity, a * g.dashpotSpin.cross(g.normal), dt,
                                             h.spring, energy(p, h), released);
    r.dissipated += released;
    r.dissipatedRolling += released;
    const Vec3 torque = a * g.normal.cross(f);
    r.torqueI += torque;
    r.torqueJ -= torque;
    r.rollingTorque += torque;
  }
  static double energy(const PairParameters& p, const History& h) {
    return 0.5 * p.rollingStiffness * h.spring.squaredNorm();
  }
};

}  // namespace dpm
