#pragma once
// The per-contact loops, instantiated once per composed contact law. Forces on a particle are
// always summed in the same order: contributions of lower slots first (ascending), then its own
// pairs (partners ascending), then walls in the order they were added.
#include <algorithm>
#include <cmath>

#include "Kernel/EnergyBudget.h"
#include "Kernel/NeighbourList.h"
#include "Kernel/ThreadPool.h"
#include "Kernel/WallContacts.h"
#include "Species/ContactLaw.h"

namespace dpm {

struct ForceTally {
  double maxOverlapRatio = 0.0;  // largest overlap over the smaller diameter of its pair
  std::uint32_t maxOverlapI = 0, maxOverlapJ = 0;  // its slots (J: the wall's index when a wall)
  bool maxOverlapAtWall = false;
  double wallWork = 0.0;         // work done by the walls on the particles during the step

  // Keeps the larger maximum; of equal ones the lower slot, as the serial pass would.
  void merge(const ForceTally& other) {
    if (other.maxOverlapRatio > maxOverlapRatio ||
        (other.maxOverlapRatio == maxOverlapRatio && other.maxOverlapI < maxOverlapI)) {
      maxOverlapRatio = other.maxOverlapRatio;
      maxOverlapI = other.maxOverlapI;
      maxOverlapJ = other.maxOverlapJ;
      maxOverlapAtWall = other.maxOverlapAtWall;
    }
  }
};

namespace detail {
inline void noteOverlap(double overlap, double smallerRadius, std::uint32_t i, std::uint32_t j, bool wall,
                        ForceTally& tally) {
  if (overlap > tally.maxOverlapRatio * 2.0 * smallerRadius) {
    tally.maxOverlapRatio = overlap / (2.0 * smallerRadius);
    tally.maxOverlapI = i;
    tally.maxOverlapJ = j;
    tally.maxOverlapAtWall = wall;
  }
}
template <class Law>
inline ContactGeometry wallGeometry(const ParticleStore& p, const WallContactCandidate& c) {
  const std::uint32_t i = c.particle;
  ContactGeometry g;
  g.normal = c.normal;
  g.overlap = c.overlap;
  g.effectiveRadius = p.radius[i];
  const Vec3 vrel = p.velocity[i] - c.wallVelocity;
  g.overlapRate = -vrel.dot(g.normal);
  g.armI = p.radius[i] - 0.5 * c.overlap;
  g.armJ = 0.0;
  if constexpr (Law::sliding) g.contactVelocity = vrel - g.armI * p.angularVelocity[i].cross(g.normal);
  if constexpr (Law::rolling) g.relativeSpin = p.angularVelocity[i] - c.wallSpin;
  return g;
}
}  // namespace detail

// Sizes a buffer to n, keeping a 10 % reserve instead of doubling when it grows.
template <class T>
void sizeBuffer(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 10);
  v.resize(n);
}

// Per-pair results of the threaded pass, gathered afterwards in the serial summation order.
struct PairForceBuffers {
  // per listed pair, as j receives them (forces negated)
  std::vector<Vec3> pairForce, pairNonConservative, pairDamping, pairTorqueJ, pairRollingTorqueJ;
  // per particle: the sum over its own pairs
  std::vector<Vec3> ownForce, ownNonConservative, ownDamping, ownTorque, ownRollingTorque;
};


namespace detail {
// Response of listed pair k = (i, partner[k]); false when the pair does not interact (its springs,
// if any, are released and their energy added to `dissipated`).
template <class Law>
inline bool pairResponse(const ParticleStore& p, NeighbourList& nl, const PairParameters& pp, std::size_t i,
                         std::uint32_t k, const PeriodicBox& box, double dt, ContactResponse& resp,
                         double& dissipated, double& dissipatedRolling, ForceTally& tally) {
  const std::uint32_t j = nl.partner[k];
  const double ri = p.radius[i], rj = p.radius[j];
  const double sumR = ri + rj;
  // R_eff is needed before the reach test only for the adhesion range
  const double reff = Law::adhesion ? ri * rj / sumR : 0.0;
  const Vec3 r = p.position[i] - p.position[j] - box.shift(nl.image[k]);
  const double d2 = r.squaredNorm();
  const double reach = sumR + Law::range(pp, reff);
  Vec3* sk = Law::sliding ? nl.slidingSpring.data() + k : nullptr;
  Vec3* rk = Law::rolling ? nl.rollingSpring.data() + k : nullptr;
  if (d2 >= reach * reach) {
    if constexpr (Law::torques) dissipated += Law::release(pp, sk, rk, dissipatedRolling);
    return false;
  }
  const double d = std::sqrt(d2);
  ContactGeometry g;
  g.normal = r / d;
  g.overlap = sumR - d;
  g.effectiveRadius = Law::adhesion ? reff : ri * rj / sumR;
  const Vec3 vrel = p.velocity[i] - p.velocity[j];
  g.overlapRate = -vrel.dot(g.normal);
  g.armI = ri - 0.5 * g.overlap;
  g.armJ = rj - 0.5 * g.overlap;
  if constexpr (Law::sliding)
    g.contactVelocity = vrel - (g.armI * p.angularVelocity[i] + g.armJ * p.angularVelocity[j]).cross(g.normal);
  if constexpr (Law::rolling) g.relativeSpin = p.angularVelocity[i] - p.angularVelocity[j];
  Law::respond(pp, g, dt, sk, rk, resp);
  dissipated += resp.dissipated;
  dissipatedRolling += resp.dissipatedRolling;
  noteOverlap(g.overlap, std::min(ri, rj), std::uint32_t(i), j, false, tally);
  return true;
}
}  // namespace detail

// Serial pair pass: j's share is added as each pair is met, i's own sum once its pairs are done.
template <class Law>
void addPairForces(ParticleStore& p, NeighbourList& nl, const SpeciesTable& table, const PeriodicBox& box, double dt,
                   Dissipation& dissipation, ForceTally& tally) {
  const std::size_t ns = table.size();
  const PairParameters* pairs = table.pairData();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const PairParameters* row = pairs + p.species[i] * ns;
    Vec3 fi = Vec3::Zero(), fnci = Vec3::Zero(), fdi = Vec3::Zero(), ti = Vec3::Zero(), tri = Vec3::Zero();
    double di = 0.0, dri = 0.0;
    for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      ContactResponse resp;
      if (!detail::pairResponse<Law>(p, nl, row[p.species[j]], i, k, box, dt, resp, di, dri, tally)) continue;
      fi += resp.force;
      p.force[j] -= resp.force;
      fnci += resp.nonConservativeForce;
      p.nonConservativeForce[j] -= resp.nonConservativeForce;
      fdi += resp.dampingForce;
      p.dampingForce[j] -= resp.dampingForce;
      if constexpr (Law::torques) {
        ti += resp.torqueI;
        p.torque[j] += resp.torqueJ;
      }
      if constexpr (Law::rolling) {
        tri += resp.rollingTorque;
        p.rollingTorque[j] -= resp.rollingTorque;
      }
    }
    p.force[i] += fi;
    p.nonConservativeForce[i] += fnci;
    p.dampingForce[i] += fdi;
    if constexpr (Law::torques) p.torque[i] += ti;
    if constexpr (Law::rolling) p.rollingTorque[i] += tri;
    dissipation.total[i] += di;
    dissipation.rolling[i] += dri;
  }
}

// Threaded pair pass with the serial pass's result to the bit: pairs are evaluated in parallel
// into per-pair buffers, then every particle sums its shares in the serial order (as partner j,
// ascending i; then its own sum).
template <class Law>
void addPairForcesThreaded(ParticleStore& p, NeighbourList& nl, const SpeciesTable& table, const PeriodicBox& box,
                           double dt, Dissipation& dissipation, ForceTally& tally, PairForceBuffers& b,
                           ThreadPool& pool) {
  const std::size_t n = p.size(), ns = table.size();
  const PairParameters* pairs = table.pairData();
  for (auto* v : {&b.pairForce, &b.pairNonConservative, &b.pairDamping}) sizeBuffer(*v, nl.pairs());
  for (auto* v : {&b.ownForce, &b.ownNonConservative, &b.ownDamping}) sizeBuffer(*v, n);
  if constexpr (Law::torques) {
    sizeBuffer(b.pairTorqueJ, nl.pairs());
    sizeBuffer(b.ownTorque, n);
  }
  if constexpr (Law::rolling) {
    sizeBuffer(b.pairRollingTorqueJ, nl.pairs());
    sizeBuffer(b.ownRollingTorque, n);
  }
  std::vector<ForceTally> local(std::size_t(pool.size()), tally);
  pool.parallelFor(n, 256, [&](std::size_t first, std::size_t last, int worker) {
    ForceTally& mine = local[std::size_t(worker)];
    for (std::size_t i = first; i < last; ++i) {
      const PairParameters* row = pairs + p.species[i] * ns;
      Vec3 fi = Vec3::Zero(), fnci = Vec3::Zero(), fdi = Vec3::Zero(), ti = Vec3::Zero(), tri = Vec3::Zero();
      double di = 0.0, dri = 0.0;
      for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        ContactResponse resp;
        if (detail::pairResponse<Law>(p, nl, row[p.species[nl.partner[k]]], i, k, box, dt, resp, di, dri, mine)) {
          fi += resp.force;
          b.pairForce[k] = resp.force;
          fnci += resp.nonConservativeForce;
          b.pairNonConservative[k] = resp.nonConservativeForce;
          fdi += resp.dampingForce;
          b.pairDamping[k] = resp.dampingForce;
          if constexpr (Law::torques) {
            ti += resp.torqueI;
            b.pairTorqueJ[k] = resp.torqueJ;
          }
          if constexpr (Law::rolling) {
            tri += resp.rollingTorque;
            b.pairRollingTorqueJ[k] = -resp.rollingTorque;
          }
        } else {
          b.pairForce[k].setZero();
          b.pairNonConservative[k].setZero();
          b.pairDamping[k].setZero();
          if constexpr (Law::torques) b.pairTorqueJ[k].setZero();
          if constexpr (Law::rolling) b.pairRollingTorqueJ[k].setZero();
        }
      }
      b.ownForce[i] = fi;
      b.ownNonConservative[i] = fnci;
      b.ownDamping[i] = fdi;
      if constexpr (Law::torques) b.ownTorque[i] = ti;
      if constexpr (Law::rolling) b.ownRollingTorque[i] = tri;
      dissipation.total[i] += di;
      dissipation.rolling[i] += dri;
    }
  });
  for (const ForceTally& t : local) tally.merge(t);
  // each particle sums its shares as the serial pass does: as partner (ascending), then its own
  auto gather = [&](std::vector<Vec3>& sum, const std::vector<Vec3>& pair, const std::vector<Vec3>& own,
                    bool negated, std::size_t k) {
    Vec3 f = sum[k];
    for (std::uint32_t r = nl.reverseStart[k]; r < nl.reverseStart[k + 1]; ++r) {
      if (negated) f -= pair[nl.reversePair[r]];
      else f += pair[nl.reversePair[r]];
    }
    sum[k] = f + own[k];
  };
  pool.parallelFor(n, 512, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t k = first; k < last; ++k) {
      gather(p.force, b.pairForce, b.ownForce, true, k);
      gather(p.nonConservativeForce, b.pairNonConservative, b.ownNonConservative, true, k);
      gather(p.dampingForce, b.pairDamping, b.ownDamping, true, k);
      if constexpr (Law::torques) gather(p.torque, b.pairTorqueJ, b.ownTorque, false, k);
      if constexpr (Law::rolling) gather(p.rollingTorque, b.pairRollingTorqueJ, b.ownRollingTorque, false, k);
    }
  });
}

// Largest interaction range against a wall of species `wallSpecies` of a particle of any species
// up to radius `largestRadius` (the exact range is checked per contact).
template <class Law>
double wallRange(const SpeciesTable& table, std::uint32_t wallSpecies, double largestRadius) {
  double range = 0.0;
  if constexpr (Law::adhesion)
    for (std::size_t a = 0; a < table.size(); ++a)
      range = std::max(range, Law::range(table.pair(a, wallSpecies), largestRadius));
  (void)table, (void)wallSpecies, (void)largestRadius;
  return range;
}

// The wall's contact candidates, searched in parallel chunks of slots and joined in slot order.
inline void findWallContacts(const ParticleStore& p, const Wall& wall, double range, WallContacts& wc,
                             ThreadPool& pool) {
  constexpr std::size_t chunk = 4096;
  const std::size_t n = p.size(), chunks = (n + chunk - 1) / chunk;
  wc.candidates.clear();
  if (chunks <= 1 || pool.size() == 1) {
    wall.findContacts(p, range, wc.candidates);
    return;
  }
  if (wc.chunkCandidates.size() < chunks) wc.chunkCandidates.resize(chunks);
  pool.parallelFor(chunks, 1, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t c = first; c < last; ++c) {
      wc.chunkCandidates[c].clear();
      wall.findContacts(p, range, c * chunk, std::min(n, (c + 1) * chunk), wc.chunkCandidates[c]);
    }
  });
  for (std::size_t c = 0; c < chunks; ++c)
    wc.candidates.insert(wc.candidates.end(), wc.chunkCandidates[c].begin(), wc.chunkCandidates[c].end());
}

template <class Law>
void addWallForces(ParticleStore& p, const Wall& wall, std::uint32_t wallIndex, WallContacts& wc,
                   const SpeciesTable& table, double dt, double largestRadius, Dissipation& dissipation,
                   ForceTally& tally, ThreadPool& pool) {
  findWallContacts(p, wall, wallRange<Law>(table, wall.species, largestRadius), wc, pool);
  wc.nextParticle.clear();
  wc.nextSliding.clear();
  wc.nextRolling.clear();
  std::size_t old = 0;
  auto releaseOld = [&](std::size_t k) {
    const std::uint32_t i = wc.particle[k];
    dissipation.total[i] += Law::release(table.pair(p.species[i], wall.species),
                                         Law::sliding ? &wc.sliding[k] : nullptr,
                                         Law::rolling ? &wc.rolling[k] : nullptr, dissipation.rolling[i]);
  };
  for (const WallContactCandidate& c : wc.candidates) {
    const std::uint32_t i = c.particle;
    const PairParameters& pp = table.pair(p.species[i], wall.species);
    if (c.overlap <= -Law::range(pp, p.radius[i])) continue;  // range 0 without adhesion
    for (; old < wc.particle.size() && wc.particle[old] < i; ++old) releaseOld(old);
    Vec3 sliding = Vec3::Zero(), rolling = Vec3::Zero();
    if (old < wc.particle.size() && wc.particle[old] == i) {
      if constexpr (Law::sliding) sliding = wc.sliding[old];
      if constexpr (Law::rolling) rolling = wc.rolling[old];
      ++old;
    }
    const ContactGeometry g = detail::wallGeometry<Law>(p, c);
    ContactResponse resp;
    Law::respond(pp, g, dt, &sliding, &rolling, resp);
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
    tally.wallWork += (resp.force.dot(c.wallVelocity) - resp.torqueJ.dot(c.wallSpin)) * dt;
    detail::noteOverlap(g.overlap, p.radius[i], i, wallIndex, true, tally);
    wc.nextParticle.push_back(i);
    if constexpr (Law::sliding) wc.nextSliding.push_back(sliding);
    if constexpr (Law::rolling) wc.nextRolling.push_back(rolling);
  }
  for (; old < wc.particle.size(); ++old) releaseOld(old);
  wc.particle.swap(wc.nextParticle);
  wc.sliding.swap(wc.nextSliding);
  wc.rolling.swap(wc.nextRolling);
}

// Energy stored in all contacts now: normal springs, adhesion potentials, tangential springs.
template <class Law>
double storedContactEnergy(const ParticleStore& p, const NeighbourList& nl, const SpeciesTable& table,
                           const PeriodicBox& box, const std::vector<const Wall*>& walls,
                           std::vector<WallContacts>& wallContacts, double largestRadius) {
  double e = 0.0;
  const Vec3 zero = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const PairParameters& pp = table.pair(p.species[i], p.species[j]);
      const double sumR = p.radius[i] + p.radius[j];
      const double overlap = sumR - (p.position[i] - p.position[j] - box.shift(nl.image[k])).norm();
      e += Law::storedEnergy(pp, overlap, p.radius[i] * p.radius[j] / sumR,
                             Law::sliding ? &nl.slidingSpring[k] : &zero, Law::rolling ? &nl.rollingSpring[k] : &zero);
    }
  std::vector<WallContactCandidate> found;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    found.clear();
    walls[w]->findContacts(p, wallRange<Law>(table, walls[w]->species, largestRadius), found);
    const WallContacts& wc = wallContacts[w];
    std::size_t k = 0;
    for (const auto& c : found) {
      while (k < wc.particle.size() && wc.particle[k] < c.particle) ++k;
      const bool hasHistory = k < wc.particle.size() && wc.particle[k] == c.particle;
      e += Law::storedEnergy(table.pair(p.species[c.particle], walls[w]->species), c.overlap, p.radius[c.particle],
                             Law::sliding && hasHistory ? &wc.sliding[k] : &zero,
                             Law::rolling && hasHistory ? &wc.rolling[k] : &zero);
    }
  }
  return e;
}

}  // namespace dpm
