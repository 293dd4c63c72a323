#pragma once
// A contact law composed at compile time from effect classes, e.g.
// ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction, ReversibleAdhesion>.
// Each instantiation has only the code, history and search range its effects need.
#include <type_traits>

#include "Species/LinearViscoelastic.h"
#include "Species/ReversibleAdhesion.h"
#include "Species/RollingFriction.h"
#include "Species/SlidingFriction.h"

namespace dpm {

template <class... Effects>
struct ContactLaw {
  template <class E>
  static constexpr bool has = (std::is_same_v<E, Effects> || ...);
  static_assert(has<LinearViscoelastic>, "a contact law needs the normal force LinearViscoelastic");

  static constexpr bool sliding = has<SlidingFriction>;
  static constexpr bool rolling = has<RollingFriction>;
  static constexpr bool adhesion = has<ReversibleAdhesion>;
  static constexpr bool torques = sliding || rolling;

  // How far apart (as a negative overlap) a pair still interacts.
  static double range(const PairParameters& p, double effectiveRadius) {
    if constexpr (adhesion) return ReversibleAdhesion::range(p, effectiveRadius);
    else return 0.0;
  }

  // Response of one interacting pair; the springs are those of this pair (unused ones may be null).
  static void respond(const PairParameters& p, const ContactGeometry& g, double dt, Vec3* slidingSpring,
                      Vec3* rollingSpring, ContactResponse& r) {
    const double repulsive = LinearViscoelastic::repulsiveForce(p, g);
    double normalForce = repulsive;
    if constexpr (adhesion) normalForce += ReversibleAdhesion::force(p, g.overlap, g.effectiveRadius);
    r.force = normalForce * g.normal;
    r.dampingForce = LinearViscoelastic::dampingForce(p, g) * g.normal;
    r.nonConservativeForce = r.dampingForce;
    if (g.overlap <= 0.0) {  // adhesion range only: no friction, the springs relax
      r.dissipated += release(p, slidingSpring, rollingSpring, r.dissipatedRolling);
      return;
    }
    if constexpr (sliding) SlidingFriction::apply(p, g, repulsive, dt, *slidingSpring, r);
    if constexpr (rolling) RollingFriction::apply(p, g, repulsive, dt, *rollingSpring, r);
  }

  // Drops the history of a pair that no longer interacts; returns the spring energy lost and adds
  // the rolling spring's share of it to `rollingPart`.
  static double release(const PairParameters& p, Vec3* slidingSpring, Vec3* rollingSpring, double& rollingPart) {
    double e = 0.0;
    if constexpr (sliding) {
      e += SlidingFriction::energy(p, *slidingSpring);
      slidingSpring->setZero();
    }
    if constexpr (rolling) {
      const double r = RollingFriction::energy(p, *rollingSpring);
      e += r;
      rollingPart += r;
      rollingSpring->setZero();
    }
    (void)p, (void)slidingSpring, (void)rollingSpring, (void)rollingPart;
    return e;
  }

  // Energy stored in one pair: normal spring, adhesion potential and tangential springs.
  static double storedEnergy(const PairParameters& p, double overlap, double effectiveRadius,
                             const Vec3* slidingSpring, const Vec3* rollingSpring) {
    double e = LinearViscoelastic::elasticEnergy(p, overlap);
    if constexpr (adhesion) e += ReversibleAdhesion::energy(p, overlap, effectiveRadius);
    if constexpr (sliding) e += SlidingFriction::energy(p, *slidingSpring);
    if constexpr (rolling) e += RollingFriction::energy(p, *rollingSpring);
    (void)effectiveRadius, (void)slidingSpring, (void)rollingSpring;
    return e;
  }
};

// Calls f(ContactLaw<...>{}) with the composition of the effects switched on. Normal force always.
template <class F>
decltype(auto) withContactLaw(bool sliding, bool rolling, bool adhesion, F&& f) {
  using LV = LinearViscoelastic;
  using SF = SlidingFriction;
  using RF = RollingFriction;
  using RA = ReversibleAdhesion;
  const int code = (sliding ? 1 : 0) | (rolling ? 2 : 0) | (adhesion ? 4 : 0);
  switch (code) {
    case 0: return f(ContactLaw<LV>{});
    case 1: return f(ContactLaw<LV, SF>{});
    case 2: return f(ContactLaw<LV, RF>{});
    case 3: return f(ContactLaw<LV, SF, RF>{});
    case 4: return f(ContactLaw<LV, RA>{});
    case 5: return f(ContactLaw<LV, SF, RA>{});
    case 6: return f(ContactLaw<LV, RF, RA>{});
    default: return f(ContactLaw<LV, SF, RF, RA>{});
  }
}

}  // namespace dpm
