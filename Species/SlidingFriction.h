#pragma once
// Sliding friction: spring-dashpot on the tangential displacement of the contact points, with
// Coulomb yield |f_s| <= mu_s |f_n - f_adh|. The force acts at the contact point, so it also
// produces a torque on both partners.
#include "Species/PairParameters.h"
#include "Species/TangentialSpring.h"

namespace dpm {

struct SlidingFriction {
  static void apply(const PairParameters& p, const ContactGeometry& g, double repulsiveForce, double dt,
                    Vec3& spring, ContactResponse& r) {
    const Vec3 tangentialVelocity = g.contactVelocity - g.normal * g.normal.dot(g.contactVelocity);
    const Vec3 f = TangentialSpring::advance(p.slidingStiffness, p.slidingDamping, p.slidingFriction, repulsiveForce,
                                             g.normal, tangentialVelocity, dt, spring, r.dissipated);
    r.force += f;
    r.nonConservativeForce += f;
    const Vec3 nxf = g.normal.cross(f);
    r.torqueI -= g.armI * nxf;
    r.torqueJ -= g.armJ * nxf;
  }
  static double energy(const PairParameters& p, const Vec3& spring) {
    return 0.5 * p.slidingStiffness * spring.squaredNorm();
  }
};

}  // namespace dpm
