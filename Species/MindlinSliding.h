#pragma once
// Tangential slot, "mindlin": Mindlin's no-slip stiffness S_t = 8 G* sqrt(R* delta) with Coulomb
// yield |f_t| <= mu_s max(f_n, 0), and the dashpot 2 sqrt(5/6) (-beta) sqrt(S_t m*) (LIGGGHTS
// tangential_history, EDEM's Hertz-Mindlin). The history is the tangential displacement s, so the
// elastic force -S_t s follows the normal load: it shrinks with the contact as the overlap falls
// and is zero when the contact ends (no force left over from a larger contact).
// Two differences from LIGGGHTS, both needed for results that converge with the time step
// (docs/verification.md, Chung & Ooi tests 6 and 8):
//  - at the yield the spring alone is set to the limit, s = -f/S_t (LIGGGHTS too), and the limit
//    caps the whole force, dashpot included (LIGGGHTS adds the dashpot below the limit uncapped);
//    Luding's rule of the linear law, s = -(f + eta v)/S_t, diverges as eta/S_t ~ delta^-1/4 at the
//    contact's edge and leaves the spring pointing against a fast slip;
//  - no friction while the normal dashpot pulls (f_n < 0 near the end of a damped contact);
//    LIGGGHTS takes mu |f_n|.
#include <algorithm>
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
    const Vec3 tangentialVelocity = SlidingFriction::tangential(g.normal, g.contactVelocity);
    const double storedBefore = energy(p, h);
    // no friction while the dashpot pulls (f_n < 0 at the end of a damped contact): a limit mu |f_n|
    // that vanishes and comes back within the contact makes the result depend on the time step
    const double pressing = std::max(repulsiveForce, 0.0);
    const Vec3 f = TangentialSpring::advance(stiffness, damping, p.slidingFriction, pressing, g.normal,
                                             tangentialVelocity,
                                             SlidingFriction::tangential(g.normal, g.dashpotContactVelocity), dt,
                                             h.spring, storedBefore, r.dissipated, /*dashpotInSpring=*/false);
    h.stiffness = stiffness;
    SlidingFriction::addForce(g, f, r);
  }
  static double energy(const PairParameters&, const History& h) { return 0.5 * h.stiffness * h.spring.squaredNorm(); }
};

}  // namespace dpm
