#pragma once
// Verlet neighbour list built from a cell grid, with a skin: every pair closer than
// R_i + R_j + range + skin is listed once (under the lower slot, partners ascending), and the list
// is rebuilt only when some particle has moved more than half the skin. Each build tells where each
// listed pair was in the previous list (`carriedFrom`), so that the force engine can carry the
// pairs' contact history over; a pair that drops out loses its history.
// Slots are grouped in blocks of a size that depends on the particle count only; the force pass
// runs block by block (in parallel), and pairs whose partner lies in a later block are "crossing":
// their shares for the partner are buffered and summed afterwards, in a fixed order.
#include <cstdint>
#include <functional>
#include <vector>

#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"
#include "IO/RestartFile.h"
#include "Kernel/ThreadPool.h"

namespace dpm {

class NeighbourList {
 public:
  // Whether the pairs have a history to carry over (without one, builds skip the bookkeeping).
  void configure(bool carriesHistory) { carriesHistory_ = carriesHistory; }
  void setSkin(double skin) { skin_ = skin; }
  double skin() const { return skin_; }

  // True once a particle has moved more than half the skin since the last build.
  bool needsRebuild(const ParticleStore& p) const { return needsRebuild(p, 0, p.size()); }
  // The same test for slots [first, last) only (the Kernel tests chunks in parallel).
  bool needsRebuild(const ParticleStore& p, std::size_t first, std::size_t last) const;

  // Builds the list for the particles now in `p`. When slots changed since the last build,
  // newToOld[newSlot] gives the old slot of each particle kept (others were removed).
  // `range` is the largest separation beyond contact at which any pair still interacts. With a
  // pool, slots are searched in parallel chunks (the list is the same). When slots changed, only
  // the old pairs for which `hasHistory(k)` is true are looked up (null: all).
  void build(const ParticleStore& p, const PeriodicBox& box, double range,
             const std::vector<std::uint32_t>* newToOld = nullptr, ThreadPool* pool = nullptr,
             const std::function<bool(std::uint32_t)>& hasHistory = nullptr);

  std::size_t pairs() const { return partner.size(); }
  // Slots the list was built for (particles added since have no pairs until the next build).
  std::size_t listedSlots() const { return start.empty() ? 0 : start.size() - 1; }
  // The list as it stands (with its reference positions), for restarts.
  std::size_t memoryBytes() const;  // the list and its scratch (capacity)
  void writeState(RestartWriter& w) const;
  void readState(RestartReader& r);
  std::size_t builds() const { return builds_; }
  double cutoffMargin() const { return cutoffMargin_; }

  std::vector<std::uint32_t> start;    // pairs of slot i: [start[i], start[i+1])
  std::vector<std::uint32_t> partner;  // slot j > i
  std::vector<std::uint8_t> image;     // periodic image code of the partner
  // After a build with history: for each pair, the index of the same pair in the previous list,
  // with `swappedPartners` set when its i and j changed places, or `noHistory`. The force engine
  // takes its history over, then calls releaseCarriedFrom().
  static constexpr std::uint32_t noHistory = 0xffffffffu, swappedPartners = 0x80000000u;
  std::vector<std::uint32_t> carriedFrom;
  void releaseCarriedFrom() { std::vector<std::uint32_t>().swap(carriedFrom); }
  // blocks of slots [b * blockSize(), (b + 1) * blockSize())
  std::size_t blockSize() const { return blockSize_; }
  std::size_t blocks() const { return blocks_; }
  static std::size_t blockSizeFor(std::size_t particles);
  // pairs of slot i with partners in its own block: [start[i], crossingStart[i]); the rest are
  // crossing, numbered crossingBase[i], crossingBase[i] + 1, ... (ascending in the pair)
  std::vector<std::uint32_t> crossingStart, crossingBase;
  std::size_t crossingPairs() const { return crossingPairs_; }
  // crossing pairs in which slot k is the partner, ascending: [crossingToStart[k], crossingToStart[k+1])
  std::vector<std::uint32_t> crossingToStart, crossingTo;
  // the slots that are the partner of some crossing pair, ascending (those with crossing shares)
  std::vector<std::uint32_t> crossingReceivers;

 private:
  void binParticles(const ParticleStore& p, const PeriodicBox& box, double cellSize);
  // appends the partners of slot i (ascending) with their image codes
  void findPartners(const ParticleStore& p, const PeriodicBox& box, std::size_t i, std::vector<std::uint32_t>& partners,
                    std::vector<std::uint8_t>& images) const;
  void carryHistory(std::size_t oldCount, const std::vector<std::uint32_t>* newToOld, ThreadPool* pool,
                    const std::function<bool(std::uint32_t)>& hasHistory);
  // the common case, slots unchanged since the last build: each slot merges its old pairs into its
  // new ones (both sorted by partner), slots in parallel
  void carryHistoryInPlace(ThreadPool* pool);
  // Points the new pairs of slot i at the old entries [first, last) with the same partner (both
  // sorted by partner); origin[c] is the entry's old pair (null: c itself).
  void takeOrigins(std::size_t i, const std::uint32_t* partners, const std::uint32_t* origin, std::uint32_t first,
                   std::uint32_t last);
  void indexBlocks(std::size_t n);

  bool carriesHistory_ = false;
  double skin_ = 0.0;
  double cutoffMargin_ = 0.0;
  std::size_t builds_ = 0;
  std::size_t blockSize_ = 1, blocks_ = 0, crossingPairs_ = 0;
  std::vector<Vec3> reference_;  // positions at the last build

  // cell grid
  int cells_[3] = {1, 1, 1};
  double cellLo_[3] = {0, 0, 0}, cellWidth_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cellStart_, cellMembers_, cellOf_;

  // scratch kept between builds (no allocation once sizes settle)
  std::vector<std::uint32_t> oldStart_, oldPartner_;
  struct Chunk {  // the partners found for one chunk of slots
    std::vector<std::uint32_t> partner;
    std::vector<std::uint8_t> image;
  };
  std::vector<Chunk> chunks_;
  std::vector<std::uint32_t> oldToNew_, carriedStart_, carriedPartner_, carriedOrder_, carriedOrigin_;
};

}  // namespace dpm
