#pragma once
// The spring-dashpot with Coulomb yield shared by the tangential and rolling models: the spring is
// carried in the tangent plane, stretched by the relative velocity, and truncated so that
// |f| <= mu |f_n - f_adh| (Luding 2008).
#include <cmath>

#include "Species/ContactGeometry.h"

namespace dpm {

struct TangentialSpring {
  // Advances `spring` by one step of relative (tangential) velocity `velocity`, returns the force
  // with the dashpot on `dashpotVelocity` and subtracts the change of the spring's stored energy
  // (from `storedBefore`, what it held at the end of the last step) from `dissipated` (the force's
  // work is booked by the Kernel).
  // At the yield the spring is truncated. With `dashpotInSpring` (Luding's rule, MercuryDPM; the
  // linear laws) spring and dashpot together give the limit, s = -(f + eta v)/k. Without it the
  // spring alone does, s = -f/k (the Mindlin law): its dashpot is large, eta |v| can exceed the limit,
  // and Luding's rule would then leave the spring pointing against the slip, so that a slip that
  // merely slows drops the force below mu |f_n| while the contact still slides.
  static Vec3 advance(double stiffness, double damping, double friction, double repulsiveForce, const Vec3& normal,
                      const Vec3& velocity, const Vec3& dashpotVelocity, double dt, Vec3& spring,
                      double storedBefore, double& dissipated, bool dashpotInSpring = true) {
    spring -= normal * normal.dot(spring);
    spring += velocity * dt;
    Vec3 f = -stiffness * spring - damping * dashpotVelocity;
    const double limit = friction * std::abs(repulsiveForce);
    const double f2 = f.squaredNorm();
    if (f2 > limit * limit) {
      f *= limit / std::sqrt(f2);
      if (dashpotInSpring) spring = -(f + damping * dashpotVelocity) / stiffness;
      else spring = -f / stiffness;
    }
    const double storedAfter = 0.5 * stiffness * spring.squaredNorm();
    dissipated -= storedAfter - storedBefore;
    return f;
  }
};

}  // namespace dpm
