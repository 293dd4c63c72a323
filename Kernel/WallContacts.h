#pragma once
// Contacts of one wall with the particles, with the contact law's history of each, kept sorted by
// particle slot from one step to the next.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "Kernel/ForceTally.h"
#include "Walls/Wall.h"

namespace dpm {

template <class History>
struct WallContacts {
  std::vector<std::uint32_t> particle;
  std::vector<History> history;  // empty when the law keeps none
  // Scratch of one chunk of slots, reused every step: the wall's force pass runs chunk by chunk
  // (in parallel) and joins the chunks in slot order.
  struct Chunk {
    std::vector<WallContactCandidate> candidates;
    std::vector<std::uint32_t> particle;
    std::vector<History> history;
    ForceTally tally;  // the wall's work on this chunk's particles, their largest overlap
    std::size_t offset = 0;  // where the chunk's contacts go in the joined list
  };
  static constexpr std::size_t chunkSize = 1024;
  std::vector<Chunk> chunks;

  // Renumbers after the particle slots changed (oldToNew[old] == UINT32_MAX: removed).
  void remap(const std::vector<std::uint32_t>& oldToNew) {
    constexpr std::uint32_t removed = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < particle.size(); ++k)
      if (oldToNew[particle[k]] != removed) order.push_back(k);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return oldToNew[particle[a]] < oldToNew[particle[b]]; });
    std::vector<std::uint32_t> p(order.size());
    std::vector<History> h(history.empty() ? 0 : order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      p[k] = oldToNew[particle[order[k]]];
      if (!h.empty()) h[k] = history[order[k]];
    }
    particle.swap(p);
    history.swap(h);
  }
  std::size_t memoryBytes() const {
    std::size_t b = particle.capacity() * sizeof(std::uint32_t) + history.capacity() * sizeof(History);
    for (const Chunk& c : chunks)
      b += c.candidates.capacity() * sizeof(WallContactCandidate) + c.particle.capacity() * sizeof(std::uint32_t) +
           c.history.capacity() * sizeof(History);
    return b;
  }
};

}  // namespace dpm
