#pragma once
// The per-contact loops of the force engine, instantiated once per composed contact law, with the
// law's history of each pair and wall contact. Forces on a particle are
// always summed in the same order, whatever the number of threads: its shares of pairs with lower
// slots of its own block (ascending), its own pairs (partners ascending), the walls in the order
// they were added, then its shares of pairs from earlier blocks (ascending).
#include <algorithm>
#include <cmath>
#include <memory>

#include <type_traits>

#include "Kernel/EnergyBudget.h"
#include "Kernel/ForceTally.h"
#include "Kernel/LinearPairPass.h"
#include "Kernel/NeighbourList.h"
#include "Kernel/ThreadPool.h"
#include "Kernel/VectorPath.h"
#include "Kernel/WallContacts.h"
#include "Species/ContactLaw.h"
#include "Species/DashpotVelocity.h"
#include "Species/LinearViscoelastic.h"
#include "Species/ReversibleAdhesion.h"
#include "Species/RollingFriction.h"
#include "Species/SlidingFriction.h"
#include "Species/SpeciesTable.h"

namespace dpm {

namespace detail {
inline void noteOverlap(double overlap, double smallerRadius, std::uint32_t i, std::uint32_t j, bool wall,
                        ForceTally& tally) {
  // a cheap test with a margin first; then the ratio itself decides, and of equal ones the lower
  // slot (as merge() does), so the result does not depend on which thread saw which block first
  if (overlap < tally.maxOverlapRatio * smallerRadius * (2.0 - 1e-9)) return;
  const double ratio = overlap / (2.0 * smallerRadius);
  if (ratio > tally.maxOverlapRatio || (ratio == tally.maxOverlapRatio && i < tally.maxOverlapI)) {
    tally.maxOverlapRatio = ratio;
    tally.maxOverlapI = i;
    tally.maxOverlapJ = j;
    tally.maxOverlapAtWall = wall;
  }
}
template <class Law, DashpotVelocity Dashpots>
inline ContactGeometry wallGeometry(const ParticleStore& p, const WallContactCandidate& c) {
  const std::uint32_t i = c.particle;
  ContactGeometry g;
  g.normal = c.normal;
  g.overlap = c.overlap;
  g.effectiveRadius = p.radius[i];
  const Vec3 vrel = p.velocity[i] - c.wallVelocity;
  g.armI = p.radius[i] - 0.5 * c.overlap;
  g.armJ = 0.0;
  if constexpr (Law::needsMass) g.effectiveMass = p.mass[i];
  if constexpr (Law::sliding) g.contactVelocity = vrel - g.armI * p.angularVelocity[i].cross(g.normal);
  if constexpr (Law::rolling) g.relativeSpin = p.angularVelocity[i] - c.wallSpin;
  if constexpr (Dashpots == DashpotVelocity::predicted) {
    const Vec3 predicted = p.predictedVelocity[i] - c.wallVelocity;
    g.overlapRate = -predicted.dot(g.normal);
    if constexpr (Law::sliding)
      g.dashpotContactVelocity = predicted - g.armI * p.predictedAngularVelocity[i].cross(g.normal);
    if constexpr (Law::rolling) g.dashpotSpin = p.predictedAngularVelocity[i] - c.wallSpin;
  } else {
    g.overlapRate = -vrel.dot(g.normal);
    if constexpr (Law::sliding) g.dashpotContactVelocity = g.contactVelocity;
    if constexpr (Law::rolling) g.dashpotSpin = g.relativeSpin;
  }
  return g;
}
}  // namespace detail

// Sizes a buffer to n, keeping a 10 % reserve instead of doubling when it grows.
template <class T>
void sizeBuffer(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 10);
  v.resize(n);
}

// What a crossing pair gives its partner (as the partner receives it), added by addCrossingShares.
struct PartnerShare {
  Vec3 force, nonConservative, damping, torque, rollingTorque;
};
struct PairPassScratch {
  std::vector<PartnerShare> shares;  // one per crossing pair
  std::vector<ForceTally> tallies;   // one per worker
};

namespace detail {
// Response of listed pair k = (i, partner[k]) with history h; false when the pair does not
// interact (its history, if any, is released and its energy added to `dissipated`).
template <class Law, AdhesionRangeSprings RangeSprings, DashpotVelocity Dashpots>
inline bool pairResponse(const ParticleStore& p, const NeighbourList& nl, const PairParameters& pp, std::size_t i,
                         std::uint32_t k, const PeriodicBox& box, double dt, typename Law::History& h,
                         ContactResponse& resp, double& dissipated, double& dissipatedRolling, ForceTally& tally) {
  const std::uint32_t j = nl.partner[k];
  const double ri = p.radius[i], rj = p.radius[j];
  const double sumR = ri + rj;
  // R_eff is needed before the reach test only for the cohesion range
  const double reff = Law::hasRange ? ri * rj / sumR : 0.0;
  const Vec3 r = p.position[i] - p.position[j] - box.shift(nl.image[k]);
  const double d2 = r.squaredNorm();
  const double reach = sumR + Law::range(pp, reff);
  if (d2 >= reach * reach) {
    if constexpr (Law::hasHistory) dissipated += Law::release(pp, h, dissipatedRolling);
    return false;
  }
  const double d = std::sqrt(d2);
  ContactGeometry g;
  g.normal = r / d;
  g.overlap = sumR - d;
  g.effectiveRadius = Law::hasRange ? reff : ri * rj / sumR;
  if constexpr (Law::needsMass) g.effectiveMass = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
  const Vec3 vrel = p.velocity[i] - p.velocity[j];
  g.armI = ri - 0.5 * g.overlap;
  g.armJ = rj - 0.5 * g.overlap;
  if constexpr (Law::sliding)
    g.contactVelocity = vrel - (g.armI * p.angularVelocity[i] + g.armJ * p.angularVelocity[j]).cross(g.normal);
  if constexpr (Law::rolling) g.relativeSpin = p.angularVelocity[i] - p.angularVelocity[j];
  if constexpr (Dashpots == DashpotVelocity::predicted) {
    const Vec3 predicted = p.predictedVelocity[i] - p.predictedVelocity[j];
    g.overlapRate = -predicted.dot(g.normal);
    if constexpr (Law::sliding)
      g.dashpotContactVelocity =
          predicted -
          (g.armI * p.predictedAngularVelocity[i] + g.armJ * p.predictedAngularVelocity[j]).cross(g.normal);
    if constexpr (Law::rolling) g.dashpotSpin = p.predictedAngularVelocity[i] - p.predictedAngularVelocity[j];
  } else {
    g.overlapRate = -vrel.dot(g.normal);
    if constexpr (Law::sliding) g.dashpotContactVelocity = g.contactVelocity;
    if constexpr (Law::rolling) g.dashpotSpin = g.relativeSpin;
  }
  Law::template respond<RangeSprings>(pp, g, dt, h, resp);
  dissipated += resp.dissipated;
  dissipatedRolling += resp.dissipatedRolling;
  noteOverlap(g.overlap, std::min(ri, rj), std::uint32_t(i), j, false, tally);
  return true;
}
}  // namespace detail

// Adds to particle j its shares of the crossing pairs (ascending), once the pair pass is done; the
// torque shares only when the law has torques (ForceEngine::producesTorques), else they are unset.
inline void addCrossingShares(ParticleStore& p, const NeighbourList& nl, const PairPassScratch& scratch,
                              std::size_t j, bool torques) {
  const std::uint32_t r0 = nl.crossingToStart[j], r1 = nl.crossingToStart[j + 1];
  if (r0 == r1) return;
  Vec3 f = p.force[j], fnc = p.nonConservativeForce[j], fd = p.dampingForce[j], t = p.torque[j],
       tr = p.rollingTorque[j];
  for (std::uint32_t r = r0; r < r1; ++r) {
    const PartnerShare& s = scratch.shares[nl.crossingTo[r]];
    f += s.force;
    fnc += s.nonConservative;
    fd += s.damping;
    if (torques) {
      t += s.torque;
      tr += s.rollingTorque;
    }
  }
  p.force[j] = f;
  p.nonConservativeForce[j] = fnc;
  p.dampingForce[j] = fd;
  if (torques) {
    p.torque[j] = t;
    p.rollingTorque[j] = tr;
  }
}

// Whether a law is one of the linear family that Kernel/LinearPairPass.h runs in vector lanes.
template <class Law>
constexpr bool linearFamily =
    std::is_same_v<typename Law::NormalModel, LinearViscoelastic> &&
    (std::is_same_v<typename Law::TangentialModel, NoSliding> ||
     std::is_same_v<typename Law::TangentialModel, SlidingFriction>) &&
    (std::is_same_v<typename Law::RollingModel, NoRolling> ||
     std::is_same_v<typename Law::RollingModel, RollingFriction>) &&
    (std::is_same_v<typename Law::CohesionModel, NoCohesion> ||
     std::is_same_v<typename Law::CohesionModel, ReversibleAdhesion> ||
     std::is_same_v<typename Law::CohesionModel, ReversibleAdhesionPerSpecies>);

// Where the springs of a law's history lie, for the vector pass.
template <class Law>
PairSprings pairSprings(std::vector<typename Law::History>& history) {
  using History = typename Law::History;
  PairSprings s;
  if constexpr (Law::hasHistory) {
    static_assert(sizeof(History) % sizeof(double) == 0, "a history is read as doubles");
    static const History layout{};
    auto offset = [](const void* field) {
      return std::size_t(static_cast<const char*>(field) - reinterpret_cast<const char*>(&layout)) / sizeof(double);
    };
    s.history = history.empty() ? nullptr : reinterpret_cast<double*>(history.data());
    s.stride = sizeof(History) / sizeof(double);
    s.slidingOffset = offset(&layout.tangential);
    s.rollingOffset = offset(&layout.rolling);
  }
  (void)history;
  return s;
}

// The pair pass, block by block in parallel. The forces on a particle are summed in one fixed
// order, whatever the number of threads: its share of each pair with a lower slot of its own
// block (ascending), its own pairs (partners ascending), then (after the walls) its shares of the
// crossing pairs, added by addCrossingShares. `rangeSprings`: what the springs of pairs in the
// cohesion range without overlap do (only laws with a range and springs compile the two ways).
// With predicted dashpots the particles' predicted velocities must be set (the first half-kick
// sets them).
namespace detail {
template <class Law, AdhesionRangeSprings RangeSprings, DashpotVelocity Dashpots>
void scalarPairForces(ParticleStore& p, const NeighbourList& nl, std::vector<typename Law::History>& history,
                      const SpeciesTable& table, const PeriodicBox& box, double dt, Dissipation& dissipation,
                      ForceTally& tally, PairPassScratch& scratch, ThreadPool& pool) {
  const std::size_t n = p.size(), ns = table.size(), blockSize = nl.blockSize();
  const PairParameters* pairs = table.pairData();
  sizeBuffer(scratch.shares, nl.crossingPairs());
  scratch.tallies.assign(std::size_t(pool.size()), tally);
  pool.parallelFor(nl.blocks(), 1, [&](std::size_t firstBlock, std::size_t lastBlock, int worker) {
    ForceTally& mine = scratch.tallies[std::size_t(worker)];
    for (std::size_t i = firstBlock * blockSize; i < std::min(n, lastBlock * blockSize); ++i) {
      const PairParameters* row = pairs + p.species[i] * ns;
      Vec3 fi = Vec3::Zero(), fnci = Vec3::Zero(), fdi = Vec3::Zero(), ti = Vec3::Zero(), tri = Vec3::Zero();
      double di = 0.0, dri = 0.0;
      const std::uint32_t crossingStart = nl.crossingStart[i];
      // one loop (one inlined response): partners in this block first, then the crossing pairs
      for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        ContactResponse resp;
        typename Law::History none;
        typename Law::History& h = Law::hasHistory ? history[k] : none;
        const bool acts =
            pairResponse<Law, RangeSprings, Dashpots>(p, nl, row[p.species[j]], i, k, box, dt, h, resp, di, dri, mine);
        if (k < crossingStart) {  // the partner's sums belong to this thread
          if (!acts) continue;
          p.force[j] -= resp.force;
          p.nonConservativeForce[j] -= resp.nonConservativeForce;
          p.dampingForce[j] -= resp.dampingForce;
          if constexpr (Law::torques) p.torque[j] += resp.torqueJ;
          if constexpr (Law::rolling) p.rollingTorque[j] -= resp.rollingTorque;
        } else {  // its share is kept for later
          PartnerShare& share = scratch.shares[nl.crossingBase[i] + (k - crossingStart)];
          if (!acts) {
            share.force.setZero();
            share.nonConservative.setZero();
            share.damping.setZero();
            if constexpr (Law::torques) {
              share.torque.setZero();
              share.rollingTorque.setZero();
            }
            continue;
          }
          share.force = -resp.force;
          share.nonConservative = -resp.nonConservativeForce;
          share.damping = -resp.dampingForce;
          if constexpr (Law::torques) {
            share.torque = resp.torqueJ;
            if constexpr (Law::rolling) share.rollingTorque = -resp.rollingTorque;
            else share.rollingTorque.setZero();
          }
        }
        fi += resp.force;
        fnci += resp.nonConservativeForce;
        fdi += resp.dampingForce;
        if constexpr (Law::torques) ti += resp.torqueI;
        if constexpr (Law::rolling) tri += resp.rollingTorque;
      }
      p.force[i] += fi;
      p.nonConservativeForce[i] += fnci;
      p.dampingForce[i] += fdi;
      if constexpr (Law::torques) p.torque[i] += ti;
      if constexpr (Law::rolling) p.rollingTorque[i] += tri;
      dissipation.total[i] += di;
      dissipation.rolling[i] += dri;
    }
  });
  for (const ForceTally& t : scratch.tallies) tally.merge(t);
}
}  // namespace detail

// Calls run with the range-spring convention as a compile-time constant
// (std::integral_constant<AdhesionRangeSprings, ...>); only laws with a range and springs compile
// the two ways, the others always run `drop`.
template <class Law, class Run>
void withRangeSprings(AdhesionRangeSprings rangeSprings, Run&& run) {
  using Freeze = std::integral_constant<AdhesionRangeSprings, AdhesionRangeSprings::freeze>;
  using Drop = std::integral_constant<AdhesionRangeSprings, AdhesionRangeSprings::drop>;
  if constexpr (Law::hasRange && Law::hasHistory)
    if (rangeSprings == AdhesionRangeSprings::freeze) return run(Freeze{});
  (void)rangeSprings;
  run(Drop{});
}

template <class Law, DashpotVelocity Dashpots = DashpotVelocity::halfStep>
void addPairForces(ParticleStore& p, const NeighbourList& nl, std::vector<typename Law::History>& history,
                   const SpeciesTable& table, const PeriodicBox& box, double dt, AdhesionRangeSprings rangeSprings,
                   Dissipation& dissipation, ForceTally& tally, PairPassScratch& scratch, ThreadPool& pool) {
#if DPM_HAS_AVX2
  if constexpr (linearFamily<Law>)
    if (vectorPath() == VectorPath::avx2)
      return addLinearPairForcesAvx2<Law::sliding, Law::rolling, Law::adhesion,
                                     std::is_same_v<typename Law::CohesionModel, ReversibleAdhesionPerSpecies>>(
          p, nl, pairSprings<Law>(history), table, box, dt, rangeSprings == AdhesionRangeSprings::freeze,
          Dashpots == DashpotVelocity::predicted, dissipation, tally, scratch, pool);
#endif
  withRangeSprings<Law>(rangeSprings, [&](auto springs) {
    detail::scalarPairForces<Law, decltype(springs)::value, Dashpots>(p, nl, history, table, box, dt, dissipation,
                                                                      tally, scratch, pool);
  });
}

// Largest interaction range against a wall of species `wallSpecies` of a particle of any species
// up to radius `largestRadius` (the exact range is checked per contact).
template <class Law>
double wallRange(const SpeciesTable& table, std::uint32_t wallSpecies, double largestRadius) {
  double range = 0.0;
  if constexpr (Law::hasRange)
    for (std::size_t a = 0; a < table.size(); ++a)
      range = std::max(range, Law::range(table.pair(a, wallSpecies), largestRadius));
  (void)table, (void)wallSpecies, (void)largestRadius;
  return range;
}

// Forces of one wall, in parallel chunks of slots: each chunk finds its contacts, takes the history
// of its old contacts (sorted by slot, as are the candidates) and releases those that ended; the
// chunks' lists, work and overlaps are then joined in slot order.
namespace detail {
template <class Law, AdhesionRangeSprings RangeSprings, DashpotVelocity Dashpots>
void wallForces(ParticleStore& p, const Wall& wall, std::uint32_t wallIndex, WallContacts<typename Law::History>& wc,
                const SpeciesTable& table, double dt, double largestRadius, Dissipation& dissipation,
                ForceTally& tally, ThreadPool& pool) {
  const double searchRange = wallRange<Law>(table, wall.species, largestRadius);
  const std::size_t n = p.size(), chunkSize = WallContacts<typename Law::History>::chunkSize, chunks = (n + chunkSize - 1) / chunkSize;
  if (wc.chunks.size() < chunks) wc.chunks.resize(chunks);
  auto oldAt = [&](std::size_t slot) {
    return std::size_t(std::lower_bound(wc.particle.begin(), wc.particle.end(), slot) - wc.particle.begin());
  };
  pool.parallelFor(chunks, 1, [&](std::size_t firstChunk, std::size_t lastChunk, int) {
    for (std::size_t ch = firstChunk; ch < lastChunk; ++ch) {
      auto& out = wc.chunks[ch];
      const std::size_t first = ch * chunkSize, last = std::min(n, first + chunkSize);
      out.candidates.clear();
      wall.findContacts(p, searchRange, first, last, out.candidates);
      out.particle.clear();
      out.history.clear();
      out.tally = ForceTally();
      std::size_t old = oldAt(first);
      const std::size_t oldEnd = oldAt(last);
      auto releaseOld = [&](std::size_t k) {
        const std::uint32_t i = wc.particle[k];
        if constexpr (Law::hasHistory)
          dissipation.total[i] += Law::release(table.pair(p.species[i], wall.species), wc.history[k],
                                               dissipation.rolling[i]);
      };
      for (const WallContactCandidate& c : out.candidates) {
        const std::uint32_t i = c.particle;
        const PairParameters& pp = table.pair(p.species[i], wall.species);
        if (c.overlap <= -Law::range(pp, p.radius[i])) continue;  // range 0 without adhesion
        for (; old < oldEnd && wc.particle[old] < i; ++old) releaseOld(old);
        typename Law::History h;
        if (old < oldEnd && wc.particle[old] == i) {
          if constexpr (Law::hasHistory) h = wc.history[old];
          ++old;
        }
        const ContactGeometry g = wallGeometry<Law, Dashpots>(p, c);
        ContactResponse resp;
        Law::template respond<RangeSprings>(pp, g, dt, h, resp);
        p.force[i] += resp.force;
        p.nonConservativeForce[i] += resp.nonConservativeForce;
        p.dampingForce[i] += resp.dampingForce;
        if constexpr (Law::torques) p.torque[i] += resp.torqueI;
        if constexpr (Law::rolling) p.rollingTorque[i] += resp.rollingTorque;
        // the kicks book the work on the particle; the wall's side of the contact moves too (against a
        // wall the torque on the wall is the rolling torque alone)
        dissipation.total[i] += resp.dissipated +
                                (resp.nonConservativeForce.dot(c.wallVelocity) - resp.torqueJ.dot(c.wallSpin)) * dt;
        dissipation.normal[i] += resp.dampingForce.dot(c.wallVelocity) * dt;
        dissipation.rolling[i] += resp.dissipatedRolling - resp.torqueJ.dot(c.wallSpin) * dt;
        out.tally.wallWork += (resp.force.dot(c.wallVelocity) - resp.torqueJ.dot(c.wallSpin)) * dt;
        noteOverlap(g.overlap, p.radius[i], i, wallIndex, true, out.tally);
        out.particle.push_back(i);
        if constexpr (Law::hasHistory) out.history.push_back(h);
      }
      for (; old < oldEnd; ++old) releaseOld(old);
    }
  });
  // the chunks' lists joined in slot order: offsets first, then the copies in parallel
  std::size_t total = 0;
  for (std::size_t ch = 0; ch < chunks; ++ch) {
    auto& out = wc.chunks[ch];
    out.offset = total;
    total += out.particle.size();
    tally.wallWork += out.tally.wallWork;
    tally.merge(out.tally);
  }
  wc.particle.resize(total);
  wc.history.resize(Law::hasHistory ? total : 0);
  pool.parallelFor(chunks, 1, [&](std::size_t firstChunk, std::size_t lastChunk, int) {
    for (std::size_t ch = firstChunk; ch < lastChunk; ++ch) {
      const auto& out = wc.chunks[ch];
      std::copy(out.particle.begin(), out.particle.end(), wc.particle.begin() + out.offset);
      if constexpr (Law::hasHistory) std::copy(out.history.begin(), out.history.end(), wc.history.begin() + out.offset);
    }
  });
}
}  // namespace detail

template <class Law, DashpotVelocity Dashpots = DashpotVelocity::halfStep>
void addWallForces(ParticleStore& p, const Wall& wall, std::uint32_t wallIndex,
                   WallContacts<typename Law::History>& wc, const SpeciesTable& table, double dt,
                   double largestRadius, AdhesionRangeSprings rangeSprings, Dissipation& dissipation,
                   ForceTally& tally, ThreadPool& pool) {
  withRangeSprings<Law>(rangeSprings, [&](auto springs) {
    detail::wallForces<Law, decltype(springs)::value, Dashpots>(p, wall, wallIndex, wc, table, dt, largestRadius,
                                                                dissipation, tally, pool);
  });
}

// Energy stored in all contacts now: normal springs, cohesion potentials, tangential springs.
template <class Law>
double storedContactEnergy(const ParticleStore& p, const NeighbourList& nl,
                           const std::vector<typename Law::History>& history, const SpeciesTable& table,
                           const PeriodicBox& box, const std::vector<std::unique_ptr<Wall>>& walls,
                           const std::vector<WallContacts<typename Law::History>>& wallContacts,
                           double largestRadius) {
  double e = 0.0;
  const typename Law::History none;
  for (std::size_t i = 0; i < std::min(p.size(), nl.listedSlots()); ++i)
    for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const PairParameters& pp = table.pair(p.species[i], p.species[j]);
      const double sumR = p.radius[i] + p.radius[j];
      const double overlap = sumR - (p.position[i] - p.position[j] - box.shift(nl.image[k])).norm();
      e += Law::storedEnergy(pp, overlap, p.radius[i] * p.radius[j] / sumR, Law::hasHistory ? history[k] : none);
    }
  std::vector<WallContactCandidate> found;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    found.clear();
    walls[w]->findContacts(p, wallRange<Law>(table, walls[w]->species, largestRadius), found);
    static const WallContacts<typename Law::History> noContacts;  // a wall added since the last force pass
    const WallContacts<typename Law::History>& wc = w < wallContacts.size() ? wallContacts[w] : noContacts;
    std::size_t k = 0;
    for (const auto& c : found) {
      while (k < wc.particle.size() && wc.particle[k] < c.particle) ++k;
      const bool hasHistory = k < wc.particle.size() && wc.particle[k] == c.particle;
      e += Law::storedEnergy(table.pair(p.species[c.particle], walls[w]->species), c.overlap, p.radius[c.particle],
                             Law::hasHistory && hasHistory ? wc.history[k] : none);
    }
  }
  return e;
}

}  // namespace dpm
