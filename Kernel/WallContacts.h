#pragma once
// Contacts of one wall with the particles, with their sliding and rolling springs, kept sorted by
// particle slot from one step to the next.
#include <cstdint>
#include <vector>

#include "Walls/Wall.h"

namespace dpm {

struct WallContacts {
  std::vector<std::uint32_t> particle;
  std::vector<Vec3> sliding, rolling;
  // this step's geometry and the next list, reused every step
  std::vector<WallContactCandidate> candidates;
  std::vector<std::vector<WallContactCandidate>> chunkCandidates;  // of the parallel search
  std::vector<std::uint32_t> nextParticle;
  std::vector<Vec3> nextSliding, nextRolling;

  // Renumbers after the particle slots changed (oldToNew[old] == UINT32_MAX: removed).
  void remap(const std::vector<std::uint32_t>& oldToNew);
};

}  // namespace dpm
