#include "Kernel/NeighbourList.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dpm {

namespace {
constexpr std::uint32_t removed = std::numeric_limits<std::uint32_t>::max();
template <class... Vectors>
void release(Vectors&... v) {
  (std::decay_t<Vectors>().swap(v), ...);
}
const char* axisName(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }
}  // namespace

bool NeighbourList::needsRebuild(const ParticleStore& p, std::size_t first, std::size_t last) const {
  if (reference_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = first; i < last; ++i)
    if ((p.position[i] - reference_[i]).squaredNorm() > limit2) return true;
  return false;
}

namespace {
template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return sizeof(T) * v.capacity();
}
}  // namespace

std::size_t NeighbourList::memoryBytes() const {
  std::size_t chunkBytes = 0;
  for (const Chunk& c : chunks_) chunkBytes += bytes(c.partner) + bytes(c.image);
  return bytes(start) + bytes(partner) + bytes(image) + bytes(carriedFrom) + bytes(crossingStart) +
         bytes(crossingBase) + bytes(crossingToStart) + bytes(crossingTo) + bytes(crossingReceivers) +
         bytes(reference_) + bytes(cellStart_) + bytes(cellMembers_) + bytes(cellOf_) + bytes(oldStart_) + bytes(oldPartner_) + bytes(oldToNew_) +
         bytes(carriedStart_) + bytes(carriedPartner_) + bytes(carriedOrder_) + bytes(carriedOrigin_) + chunkBytes;
}

void NeighbourList::writeState(RestartWriter& w) const {
  w.put(start);
  w.put(partner);
  w.put(image);
  w.put(reference_);
  w.put(std::uint64_t(builds_));
  w.put(cutoffMargin_);
}

void NeighbourList::readState(RestartReader& r) {
  r.get(start);
  r.get(partner);
  r.get(image);
  r.get(reference_);
  builds_ = r.getUint();
  cutoffMargin_ = r.getDouble();
  indexBlocks(start.empty() ? 0 : start.size() - 1);
}

void NeighbourList::binParticles(const ParticleStore& p, const PeriodicBox& box, double cellSize) {
  const std::size_t n = p.size();
  double lo[3], extent[3];
  for (int a = 0; a < 3; ++a) {
    if (box.periodic(a)) {
      lo[a] = box.lo(a);
      extent[a] = box.length(a);
    } else {
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (const auto& x : p.position) {
        mn = std::min(mn, x[a]);
        mx = std::max(mx, x[a]);
      }
      lo[a] = n ? mn : 0.0;
      extent[a] = n ? mx - mn : 0.0;
    }
  }
  // Cells no smaller than the cutoff; grow them if a sparse, spread-out scene would need too many.
  const double maxCells = 4.0 * double(n) + 64.0;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      cells_[a] = std::max(1, int(std::floor(extent[a] / cellSize)));
      total *= cells_[a];
    }
    if (total <= maxCells) break;
    cellSize *= 1.26;
  }
  for (int a = 0; a < 3; ++a) {
    cellLo_[a] = lo[a];
    cellWidth_[a] = extent[a] > 0.0 ? extent[a] / cells_[a] : cellSize;
  }
  const std::size_t cellCount = std::size_t(cells_[0]) * cells_[1] * cells_[2];
  cellStart_.assign(cellCount + 1, 0);
  cellOf_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(int(std::floor((p.position[i][a] - cellLo_[a]) / cellWidth_[a])), 0, cells_[a] - 1);
    cellOf_[i] = std::uint32_t(c[0] + cells_[0] * (c[1] + cells_[1] * c[2]));
    ++cellStart_[cellOf_[i] + 1];
  }
  for (std::size_t c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
  cellMembers_.resize(n);
  std::vector<std::uint32_t>& fill = carriedOrder_;  // reused scratch
  fill.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cellMembers_[fill[cellOf_[i]]++] = std::uint32_t(i);
}

void NeighbourList::findPartners(const ParticleStore& p, const PeriodicBox& box, std::size_t i,
                                 std::vector<std::uint32_t>& partners, std::vector<std::uint8_t>& images) const {
  const std::size_t first = partners.size();
  const int ci[3] = {int(cellOf_[i] % cells_[0]), int(cellOf_[i] / cells_[0] % cells_[1]),
                     int(cellOf_[i] / cells_[0] / cells_[1])};
  for (int oz = -1; oz <= 1; ++oz)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int o[3] = {ox, oy, oz};
        int c[3], s[3];
        bool inside = true;
        for (int a = 0; a < 3 && inside; ++a) {
          c[a] = ci[a] + o[a];
          s[a] = 0;
          if (box.periodic(a)) {
            if (c[a] < 0) c[a] += cells_[a], s[a] = -1;
            else if (c[a] >= cells_[a]) c[a] -= cells_[a], s[a] = 1;
          } else if (c[a] < 0 || c[a] >= cells_[a]) {
            inside = false;
          } else if (cells_[a] == 1 && o[a] != 0) {
            inside = false;
          }
        }
        if (!inside) continue;
        const std::uint8_t code = PeriodicBox::code(s[0], s[1], s[2]);
        const Vec3& shift = box.shift(code);
        const std::uint32_t cell = std::uint32_t(c[0] + cells_[0] * (c[1] + cells_[1] * c[2]));
        for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
          const std::uint32_t j = cellMembers_[k];
          if (j <= i) continue;
          const double reach = p.radius[i] + p.radius[j] + cutoffMargin_;
          if ((p.position[i] - p.position[j] - shift).squaredNorm() < reach * reach) {
            partners.push_back(j);
            images.push_back(code);
          }
        }
      }
  // partners ascending: the list, and so every force sum, is independent of the cell layout
  for (std::size_t a = first + 1; a < partners.size(); ++a)
    for (std::size_t b = a; b > first && partners[b - 1] > partners[b]; --b) {
      std::swap(partners[b - 1], partners[b]);
      std::swap(images[b - 1], images[b]);
    }
}

void NeighbourList::build(const ParticleStore& p, const PeriodicBox& box, double range,
                          const std::vector<std::uint32_t>* newToOld, ThreadPool* pool,
                          const std::function<bool(std::uint32_t)>& hasHistory) {
  const std::size_t n = p.size();
  const std::size_t oldCount = start.empty() ? 0 : start.size() - 1;
  oldStart_.swap(start);
  oldPartner_.swap(partner);

  cutoffMargin_ = range + skin_;
  double maxRadius = 0.0;
  for (double r : p.radius) maxRadius = std::max(maxRadius, r);
  const double cellSize = std::max(2.0 * maxRadius + cutoffMargin_, 1e-300);
  for (int a = 0; a < 3; ++a)
    if (box.periodic(a) && box.length(a) < 2.0 * cellSize) {
      std::ostringstream msg;
      msg << "periodic length along " << axisName(a) << " (" << box.length(a)
          << " m) must be at least twice the interaction cutoff 2 R_max + range + skin (" << cellSize << " m)";
      throw std::runtime_error(msg.str());
    }
  binParticles(p, box, cellSize);

  // each chunk of slots finds its partners apart; the chunks are then joined in slot order
  constexpr std::size_t chunkSize = 1024;
  const std::size_t chunkCount = (n + chunkSize - 1) / chunkSize;
  if (chunks_.size() < chunkCount) chunks_.resize(chunkCount);
  start.assign(n + 1, 0);
  auto search = [&](std::size_t firstChunk, std::size_t lastChunk, int) {
    for (std::size_t c = firstChunk; c < lastChunk; ++c) {
      Chunk& chunk = chunks_[c];
      chunk.partner.clear();
      chunk.image.clear();
      for (std::size_t i = c * chunkSize; i < std::min(n, (c + 1) * chunkSize); ++i) {
        findPartners(p, box, i, chunk.partner, chunk.image);
        start[i + 1] = std::uint32_t(chunk.partner.size());  // within the chunk for now
      }
    }
  };
  if (pool) pool->parallelFor(chunkCount, 1, search);
  else search(0, chunkCount, 0);
  std::vector<std::uint32_t> chunkOffset(chunkCount + 1, 0);
  for (std::size_t c = 0; c < chunkCount; ++c) chunkOffset[c + 1] = chunkOffset[c] + chunks_[c].partner.size();
  partner.resize(chunkOffset[chunkCount]);
  image.resize(chunkOffset[chunkCount]);
  for (std::size_t c = 0; c < chunkCount; ++c) {
    std::copy(chunks_[c].partner.begin(), chunks_[c].partner.end(), partner.begin() + chunkOffset[c]);
    std::copy(chunks_[c].image.begin(), chunks_[c].image.end(), image.begin() + chunkOffset[c]);
    for (std::size_t i = c * chunkSize; i < std::min(n, (c + 1) * chunkSize); ++i) start[i + 1] += chunkOffset[c];
  }
  if (carriesHistory_) carriedFrom.assign(partner.size(), noHistory);
  carryHistory(oldCount, newToOld, pool, hasHistory);
  indexBlocks(n);
  reference_ = p.position;
  ++builds_;
  // The previous list and the carry-over scratch are given back: between rebuilds the list costs
  // its own size only (a rebuild allocates them anew; no step without a rebuild allocates).
  release(oldStart_, oldPartner_, oldToNew_, carriedStart_, carriedPartner_, carriedOrder_, carriedOrigin_);
}

std::size_t NeighbourList::blockSizeFor(std::size_t particles) {
  // 16 to 32 blocks (enough to balance a few threads), of 256 to 4096 slots (few crossing pairs)
  std::size_t size = 256;
  while (size < 4096 && size * 32 < particles) size *= 2;
  return size;
}

void NeighbourList::indexBlocks(std::size_t n) {
  blockSize_ = blockSizeFor(n);
  blocks_ = (n + blockSize_ - 1) / blockSize_;
  crossingStart.resize(n);
  crossingBase.resize(n);
  crossingToStart.assign(n + 1, 0);
  std::uint32_t crossing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t blockEnd = std::uint32_t(std::min(n, (i / blockSize_ + 1) * blockSize_));
    std::uint32_t k = start[i];
    while (k < start[i + 1] && partner[k] < blockEnd) ++k;
    crossingStart[i] = k;
    crossingBase[i] = crossing;
    for (; k < start[i + 1]; ++k, ++crossing) ++crossingToStart[partner[k] + 1];
  }
  crossingPairs_ = crossing;
  crossingReceivers.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (crossingToStart[k + 1] > 0) crossingReceivers.push_back(std::uint32_t(k));
    crossingToStart[k + 1] += crossingToStart[k];
  }
  crossingTo.resize(crossing);
  std::vector<std::uint32_t> fill(crossingToStart.begin(), crossingToStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = crossingStart[i], c = crossingBase[i]; k < start[i + 1]; ++k, ++c)
      crossingTo[fill[partner[k]]++] = c;
}

void NeighbourList::takeOrigins(std::size_t i, const std::uint32_t* partners, const std::uint32_t* origin,
                                std::uint32_t first, std::uint32_t last) {
  std::uint32_t c = first;
  for (std::uint32_t k = start[i]; k < start[i + 1] && c < last; ++k) {
    while (c < last && partners[c] < partner[k]) ++c;
    if (c < last && partners[c] == partner[k]) {
      carriedFrom[k] = origin ? origin[c] : c;
      ++c;
    }
  }
}

void NeighbourList::carryHistoryInPlace(ThreadPool* pool) {
  const std::size_t n = start.size() - 1;
  auto merge = [&](std::size_t first, std::size_t last, int) {
    for (std::size_t i = first; i < last; ++i) takeOrigins(i, oldPartner_.data(), nullptr, oldStart_[i], oldStart_[i + 1]);
  };
  if (pool) pool->parallelFor(n, 1024, merge);
  else merge(0, n, 0);
}

void NeighbourList::carryHistory(std::size_t oldCount, const std::vector<std::uint32_t>* newToOld, ThreadPool* pool,
                                 const std::function<bool(std::uint32_t)>& hasHistory) {
  if (!carriesHistory_ || oldCount == 0 || oldPartner_.empty()) return;
  const std::size_t n = start.size() - 1;
  if (!newToOld && oldCount == n) {
    carryHistoryInPlace(pool);
    return;
  }
  oldToNew_.assign(oldCount, removed);
  if (newToOld) {
    for (std::size_t k = 0; k < newToOld->size(); ++k)  // slots past oldCount were added since: no history
      if ((*newToOld)[k] < oldCount) oldToNew_[(*newToOld)[k]] = std::uint32_t(k);
  } else {
    for (std::size_t k = 0; k < std::min(oldCount, n); ++k) oldToNew_[k] = std::uint32_t(k);
  }
  auto carries = [&](std::uint32_t k) { return !hasHistory || hasHistory(k); };
  // bucket the surviving histories by their new lower slot
  carriedStart_.assign(n + 1, 0);
  for (std::size_t a = 0; a < oldCount; ++a)
    for (std::uint32_t k = oldStart_[a]; k < oldStart_[a + 1]; ++k) {
      const std::uint32_t na = oldToNew_[a], nb = oldToNew_[oldPartner_[k]];
      if (na == removed || nb == removed || !carries(k)) continue;
      ++carriedStart_[std::min(na, nb) + 1];
    }
  for (std::size_t i = 0; i < n; ++i) carriedStart_[i + 1] += carriedStart_[i];
  const std::size_t carried = carriedStart_[n];
  carriedPartner_.resize(carried);
  carriedOrigin_.resize(carried);
  carriedOrder_.assign(carriedStart_.begin(), carriedStart_.end() - 1);
  for (std::size_t a = 0; a < oldCount; ++a)
    for (std::uint32_t k = oldStart_[a]; k < oldStart_[a + 1]; ++k) {
      const std::uint32_t na = oldToNew_[a], nb = oldToNew_[oldPartner_[k]];
      if (na == removed || nb == removed || !carries(k)) continue;
      const std::uint32_t slot = carriedOrder_[std::min(na, nb)]++;
      carriedPartner_[slot] = std::max(na, nb);
      carriedOrigin_[slot] = na > nb ? (k | swappedPartners) : k;  // i and j swapped: the normal reverses
    }
  // merge each bucket (sorted by partner) into the new list (sorted by partner)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t b0 = carriedStart_[i], b1 = carriedStart_[i + 1];
    for (std::uint32_t a = b0 + 1; a < b1; ++a)
      for (std::uint32_t b = a; b > b0 && carriedPartner_[b - 1] > carriedPartner_[b]; --b) {
        std::swap(carriedPartner_[b - 1], carriedPartner_[b]);
        std::swap(carriedOrigin_[b - 1], carriedOrigin_[b]);
      }
    takeOrigins(i, carriedPartner_.data(), carriedOrigin_.data(), b0, b1);
  }
}

}  // namespace dpm
