#pragma once
// Tangential slot, "mindlin": Mindlin's no-slip stiffness S_t = 8 G* sqrt(R* delta) with Coulomb
// yield |f_t| <= mu_s |f_n|, and the dashpot 2 sqrt(5/6) (-beta) sqrt(S_t m*) (LIGGGHTS
// tangential_history, EDEM's Hertz-Mindlin). The history is the tangential displacement s, so the
// elastic force -S_t s follows the normal load: it shrinks with the contact as the overlap falls
// and is zero when the contact ends (no force left over from a larger contact).
#include <cmath>

#include "Species/PairParameters.h"
#include "Species/SlidingFriction.h"
#include "Species/TangentialSpring.h"

namespace dpm {

struct MindlinSliding {
  static constexpr const char* name = "mindlin";
  static constexpr const char* requiresNormal = "hertz";  // S_t comes from the Hertz contact radius
  static constexpr bool present = true, needsMass = true;
  struct History {
    Vec3 spring = Vec3::Zero();
    double stiffness = 0.0;  // S_t at the end of the last step (for the stored energy)
    void swapPartners() { spring = -spring; }
    bool isZero() const { return spring.isZero(0.0); }
  };

  static void apply(const PairParameters& p, const ContactGeometry& g, double repulsiveForce, double dt, History& h,
                    ContactResponse& r) {
    const double stiffness = 8.0 * p.effectiveShearModulus * std::sqrt(g.effectiveRadius * g.overlap);
    const double damping = p.hertzDampingFactor * std::sqrt(stiffness * g.effectiveMass);
    const Vec3 tangentialVelocity = g.contactVelocity - g.normal * g.normal.dot(g.contactVelocity);
    const double storedBefore = energy(p, h);
    const Vec3 f = TangentialSpring::advance(stiffness, damping, p.slidingFriction, repulsiveForce, g.normal,
                                             tangentialVelocity, dt, h.spring, storedBefore, r.dissipated);
    h.stiffness = stiffness;
    SlidingFriction::addForce(g, f, r);
  }
  static double energy(const PairParameters&, const History& h) { return 0.5 * h.stiffness * h.spring.squaredNorm(); }
};

}  // namespace dpm
