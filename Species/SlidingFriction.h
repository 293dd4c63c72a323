#pragma once
// Tangential slot, "linear": spring-dashpot on the tangential displacement of the contact points,
// with Coulomb yield |f_s| <= mu_s |f_n - f_adh|. The force acts at the contact point, so it also
// produces a torque on both partners.
#include "Species/PairParameters.h"
#include "Species/TangentialSpring.h"

namespace dpm {

struct SlidingFriction {
  static constexpr const char* name = "linear";
  static constexpr const char* requiresNormal = "linear";  // k_s and eta_s follow k_n and eta_n
  static constexpr bool present = true, needsMass = false;
  struct History {
    Vec3 spring = Vec3::Zero();
    void swapPartners() { spring = -spring; }  // the normal reverses with i and j
    bool isZero() const { return spring.isZero(0.0); }
  };

  static void apply(const PairParameters& p, const ContactGeometry& g, double repulsiveForce, double dt, History& h,
                    ContactResponse& r) {
    const Vec3 tangentialVelocity = tangential(g.normal, g.contactVelocity);
    const Vec3 f = TangentialSpring::advance(p.slidingStiffness, p.slidingDamping, p.slidingFriction, repulsiveForce,
                                             g.normal, tangentialVelocity, tangential(g.normal, g.dashpotContactVelocity),
                                             dt, h.spring, energy(p, h), r.dissipated);
    addForce(g, f, r);
  }
  static double energy(const PairParameters& p, const History& h) {
    return 0.5 * p.slidingStiffness * h.spring.squaredNorm();
  }
  // The part of v in the tangent plane of n.
  static Vec3 tangential(const Vec3& n, const Vec3& v) { return v - n * n.dot(v); }
  // A tangential force f at the contact point: on i, and its torques on both partners.
  static void addForce(const ContactGeometry& g, const Vec3& f, ContactResponse& r) {
    r.force += f;
    r.nonConservativeForce += f;
    const Vec3 nxf = g.normal.cross(f);
    r.torqueI -= g.armI * nxf;
    r.torqueJ -= g.armJ * nxf;
  }
};

}  // namespace dpm
