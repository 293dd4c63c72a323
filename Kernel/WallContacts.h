#pragma once
// Contacts of one wall with the particles, with their sliding and rolling springs, kept sorted by
// particle slot from one step to the next.
#include <cstdint>
#include <vector>

#include "Kernel/ForceTally.h"
#include "Walls/Wall.h"

namespace dpm {

struct WallContacts {
  std::vector<std::uint32_t> particle;
  std::vector<Vec3> sliding, rolling;
  // Scratch of one chunk of slots, reused every step: the wall's force pass runs chunk by chunk
  // (in parallel) and joins the chunks in slot order.
  struct Chunk {
    std::vector<WallContactCandidate> candidates;
    std::vector<std::uint32_t> particle;
    std::vector<Vec3> sliding, rolling;
    ForceTally tally;  // the wall's work on this chunk's particles, their largest overlap
    std::size_t offset = 0;  // where the chunk's contacts go in the joined list
  };
  static constexpr std::size_t chunkSize = 1024;
  std::vector<Chunk> chunks;

  // Renumbers after the particle slots changed (oldToNew[old] == UINT32_MAX: removed).
  void remap(const std::vector<std::uint32_t>& oldToNew);
};

}  // namespace dpm
