#pragma once
// A contact law composed at compile time from one model per slot: normal, tangential, rolling and
// cohesion, e.g. ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction, ReversibleAdhesion>.
// Each instantiation has only the code, history and search range its models need; its History
// is the combination of theirs.
#include <cstring>
#include <string>
#include <type_traits>

#include "Species/AbsentSlots.h"
#include "Species/AdhesionRangeSprings.h"
#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

namespace detail {
constexpr bool sameName(const char* a, const char* b) {
  while (*a && *a == *b) ++a, ++b;
  return *a == *b;
}
template <class Model, class Normal>
constexpr bool worksWith() {
  return Model::requiresNormal == nullptr || sameName(Model::requiresNormal, Normal::name);
}
}  // namespace detail

template <class Normal, class Tangential = NoSliding, class Rolling = NoRolling, class Cohesion = NoCohesion>
struct ContactLaw {
  using NormalModel = Normal;
  using TangentialModel = Tangential;
  using RollingModel = Rolling;
  using CohesionModel = Cohesion;
  // whether the models may be combined (each names the normal law its constants follow, if any)
  static constexpr bool valid = detail::worksWith<Tangential, Normal>() && detail::worksWith<Rolling, Normal>() &&
                                detail::worksWith<Cohesion, Normal>();

  static constexpr bool sliding = Tangential::present;
  static constexpr bool rolling = Rolling::present;
  static constexpr bool adhesion = Cohesion::present;
  static constexpr bool torques = sliding || rolling;
  static constexpr bool hasRange = Cohesion::hasRange;  // interacts beyond contact
  static constexpr bool needsMass = Normal::needsMass || Tangential::needsMass || Rolling::needsMass;

  struct History {
    [[no_unique_address]] typename Normal::History normal;
    [[no_unique_address]] typename Tangential::History tangential;
    [[no_unique_address]] typename Rolling::History rolling;
    [[no_unique_address]] typename Cohesion::History cohesion;
    // the same contact seen from the other partner (i and j swapped, the normal reversed)
    void swapPartners() {
      normal.swapPartners();
      tangential.swapPartners();
      rolling.swapPartners();
      cohesion.swapPartners();
    }
    bool isZero() const { return normal.isZero() && tangential.isZero() && rolling.isZero() && cohesion.isZero(); }
  };
  static constexpr bool hasHistory =
      !(std::is_empty_v<typename Normal::History> && std::is_empty_v<typename Tangential::History> &&
        std::is_empty_v<typename Rolling::History> && std::is_empty_v<typename Cohesion::History>);

  static std::string describe() {
    return std::string("normal ") + Normal::name + ", tangential " + Tangential::name + ", rolling " + Rolling::name +
           ", cohesion " + Cohesion::name;
  }

  // Why a species cannot be used with this law ("" if it can): the normal and cohesion models
  // check their material inputs.
  static std::string refusal(const SpeciesParameters& s) {
    std::string why = Normal::refusal(s);
    if constexpr (adhesion)
      if (why.empty()) why = Cohesion::refusal(s);
    return why;
  }

  // How far apart (as a negative overlap) a pair still interacts.
  static double range(const PairParameters& p, double effectiveRadius) {
    if constexpr (hasRange) return Cohesion::range(p, effectiveRadius);
    else return 0.0;
  }

  // Response of one interacting pair, with the history of this pair; RangeSprings says what its
  // springs do in the cohesion range without overlap (a law without range has no such pairs).
  template <AdhesionRangeSprings RangeSprings = AdhesionRangeSprings::drop>
  static void respond(const PairParameters& p, const ContactGeometry& g, double dt, History& h, ContactResponse& r) {
    double damping = 0.0;
    const double repulsive = Normal::repulsiveForce(p, g, h.normal, damping);
    double normalForce = repulsive;
    if constexpr (adhesion) normalForce += Cohesion::force(p, g.overlap, g.effectiveRadius);
    r.force = normalForce * g.normal;
    r.dampingForce = damping * g.normal;
    r.nonConservativeForce = r.dampingForce;
    if (g.overlap <= 0.0) {  // cohesion range only: no friction
      if constexpr (RangeSprings == AdhesionRangeSprings::freeze && hasRange) return;  // the springs wait as they are
      r.dissipated += release(p, h, r.dissipatedRolling);
      return;
    }
    if constexpr (sliding) Tangential::apply(p, g, repulsive, dt, h.tangential, r);
    if constexpr (rolling) Rolling::apply(p, g, repulsive, dt, h.rolling, r);
  }

  // Drops the history of a pair that no longer interacts; returns the spring energy lost and adds
  // the rolling slot's share of it to `rollingPart`.
  static double release(const PairParameters& p, History& h, double& rollingPart) {
    double e = 0.0;
    if constexpr (sliding) e += Tangential::energy(p, h.tangential);
    if constexpr (rolling) {
      const double r = Rolling::energy(p, h.rolling);
      e += r;
      rollingPart += r;
    }
    h = History();
    (void)p, (void)rollingPart;
    return e;
  }

  // Energy stored in one pair: normal spring, cohesion potential and tangential springs.
  static double storedEnergy(const PairParameters& p, double overlap, double effectiveRadius, const History& h) {
    double e = Normal::elasticEnergy(p, overlap, effectiveRadius, h.normal);
    if constexpr (adhesion) e += Cohesion::energy(p, overlap, effectiveRadius);
    if constexpr (sliding) e += Tangential::energy(p, h.tangential);
    if constexpr (rolling) e += Rolling::energy(p, h.rolling);
    return e;
  }
};

}  // namespace dpm
