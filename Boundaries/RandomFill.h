#pragma once
// Inserts particles at rest, without overlap, into a box until a target particle volume is reached.
#include <cstddef>
#include <cstdint>
#include <random>

#include "Boundaries/ParticleSizeDistribution.h"
#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"
#include "Base/Vec3.h"

namespace dpm {

struct FillResult {
  std::size_t inserted = 0;  // particles added (they occupy the last slots of the store)
  double volume = 0.0;       // their total volume
  double mass = 0.0;         // their total mass
  Vec3 hi = Vec3::Zero();    // upper corner of the insertion box at the end (hi.z may have grown)
};

class RandomFill {
 public:
  // Draws diameters from psd and places each centre uniformly in [lo, hi] shrunk by its radius, with
  // no overlap with any particle already in p or inserted. A periodic axis of `box` that the
  // insertion box spans uses the full periodic width and checks overlaps across the boundary.
  // Stops once the inserted volume reaches targetVolume; the last particle is kept only if it
  // brings the total closer to the target. A particle that finds no room in attemptsPerParticle
  // tries raises hi.z by 5% of the box height and tries again (with the same diameter, so the
  // size distribution is not biased). Deterministic for a given state of rng.
  // Throws std::invalid_argument if the box cannot hold a particle of the largest diameter.
  static FillResult fill(ParticleStore& p, const PeriodicBox& box, const ParticleSizeDistribution& psd,
                              const Vec3& lo, const Vec3& hi, double targetVolume, double density,
                              std::uint32_t species, std::mt19937_64& rng, int attemptsPerParticle = 200);
};

}  // namespace dpm
