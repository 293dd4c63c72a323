#include "Boundaries/RandomFill.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dpm {

namespace {

// One axis of the overlap grid: either the periodic length of `box` (cells wrap around), or the
// insertion interval padded by one cell on each side (particles beyond cannot touch a candidate).
struct GridAxis {
  bool wraps = false;
  double origin = 0.0, width = 1.0, length = 0.0;
  int cells = 1;

  // Cell of coordinate x, or -1 if x lies outside a non-wrapping axis.
  int cellOf(double x) const {
    int i = int(std::floor((x - origin) / width));
    if (!wraps) return (i >= 0 && i < cells) ? i : -1;
    i %= cells;
    if (i < 0) i += cells;
    return std::min(i, cells - 1);
  }
  // The distinct cells at offsets -1, 0, +1 from cell i; returns how many.
  int neighbours(int i, std::array<int, 3>& out) const {
    int count = 0;
    for (int offset = -1; offset <= 1; ++offset) {
      int j = i + offset;
      if (wraps) {
        j = (j + cells) % cells;
        if (std::find(out.begin(), out.begin() + count, j) != out.begin() + count) continue;
      } else if (j < 0 || j >= cells) {
        continue;
      }
      out[count++] = j;
    }
    return count;
  }
  // Separation along this axis, as the nearest periodic image where the axis wraps.
  double separation(double dx) const { return wraps ? dx - length * std::round(dx / length) : dx; }
};

// Cell grid (cell >= largest diameter) over the particles of a store, as linked lists per cell.
class OverlapGrid {
 public:
  OverlapGrid(const PeriodicBox& box, const Vec3& lo, const Vec3& hi, double cellSize, const ParticleStore& p) {
    for (int a = 0; a < 3; ++a) {
      GridAxis& g = axis_[a];
      if (box.periodic(a)) {
        g.wraps = true;
        g.origin = box.lo(a);
        g.length = box.length(a);
        g.cells = std::max(1, int(std::floor(g.length / cellSize)));
        g.width = g.length / g.cells;
      } else {
        g.origin = lo[a] - cellSize;
        g.width = cellSize;
        g.cells = int(std::ceil((hi[a] - lo[a]) / cellSize)) + 2;
      }
    }
    head_.assign(std::size_t(axis_[0].cells) * axis_[1].cells * axis_[2].cells, -1);
    next_.assign(p.size(), -1);
    for (std::size_t i = 0; i < p.size(); ++i) insert(p, i);
  }

  // Adds slot i (the store may have grown by one since the last call).
  void insert(const ParticleStore& p, std::size_t i) {
    if (next_.size() <= i) next_.resize(i + 1, -1);
    const Vec3& x = p.position[i];
    const int cx = axis_[0].cellOf(x[0]), cy = axis_[1].cellOf(x[1]), cz = axis_[2].cellOf(x[2]);
    if (cx < 0 || cy < 0 || cz < 0) return;
    int& first = head_[index(cx, cy, cz)];
    next_[i] = first;
    first = int(i);
  }

  // Does a sphere (x, r) overlap any particle in the grid?
  bool overlaps(const ParticleStore& p, const Vec3& x, double r) const {
    std::array<std::array<int, 3>, 3> near;
    std::array<int, 3> count;
    for (int a = 0; a < 3; ++a) {
      const int c = axis_[a].cellOf(x[a]);
      if (c < 0) return false;  // not reached for candidates inside the insertion box
      count[a] = axis_[a].neighbours(c, near[a]);
    }
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j)
        for (int k = 0; k < count[2]; ++k)
          for (int s = head_[index(near[0][i], near[1][j], near[2][k])]; s >= 0; s = next_[s]) {
            const Vec3 d = x - p.position[s];
            const Vec3 gap(axis_[0].separation(d[0]), axis_[1].separation(d[1]), axis_[2].separation(d[2]));
            const double contact = r + p.radius[s];
            if (gap.squaredNorm() < contact * contact) return true;
          }
    return false;
  }

 private:
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * axis_[1].cells + j) * axis_[0].cells + i;
  }
  std::array<GridAxis, 3> axis_;
  std::vector<int> head_, next_;
};

[[noreturn]] void reject(const std::string& why) {
  throw std::invalid_argument("RandomFill::fill: " + why);
}

}  // namespace

FillResult RandomFill::fill(ParticleStore& p, const PeriodicBox& box, const ParticleSizeDistribution& psd,
                                        const Vec3& lo, const Vec3& hi, double targetVolume, double density,
                                        std::uint32_t species, std::mt19937_64& rng, int attemptsPerParticle) {
  const double dmax = psd.maxDiameter();
  if (!(density > 0.0)) reject("density must be positive");
  if (!(targetVolume >= 0.0 && std::isfinite(targetVolume))) reject("target volume must be finite and >= 0");
  if (attemptsPerParticle < 1) reject("attemptsPerParticle must be >= 1");

  // Axes on which centres use the full periodic width.
  std::array<bool, 3> spans{};
  for (int a = 0; a < 3; ++a) {
    const double tolerance = 1e-12 * std::max(1.0, std::abs(box.length(a)));
    spans[a] = box.periodic(a) && lo[a] <= box.lo(a) + tolerance && hi[a] >= box.hi(a) - tolerance;
    if (box.periodic(a) && !(box.length(a) >= 2.0 * dmax)) reject("a periodic length must be at least 2 dmax");
    if (!(hi[a] > lo[a])) reject("the insertion box needs hi > lo on every axis");
    if (a < 2 && !spans[a] && hi[a] - lo[a] < dmax) reject("the insertion box is narrower than dmax in x or y");
  }

  double cellSize = dmax;
  for (double r : p.radius) cellSize = std::max(cellSize, 2.0 * r);

  FillResult result;
  result.hi = hi;
  OverlapGrid grid(box, lo, result.hi, cellSize, p);

  const auto candidate = [&](double r) {
    Vec3 x;
    for (int a = 0; a < 3; ++a) {
      const double u = uniformUnit(rng);
      x[a] = spans[a] ? box.lo(a) + u * box.length(a) : lo[a] + r + u * (result.hi[a] - lo[a] - 2.0 * r);
    }
    return x;
  };

  // Draw the sizes first, then place the largest first: random sequential addition packs far
  // denser that way, so the heap starts lower; the size distribution is the same.
  std::vector<double> radii;
  for (double volume = 0.0; volume < targetVolume;) {
    const double r = 0.5 * psd.sample(rng);
    const double v = 4.0 / 3.0 * M_PI * r * r * r;
    const double overshoot = volume + v - targetVolume;
    if (overshoot > 0.0 && overshoot >= targetVolume - volume) break;  // stopping is closer
    radii.push_back(r);
    volume += v;
  }
  std::stable_sort(radii.begin(), radii.end(), [](double a, double b) { return a > b; });

  for (const double r : radii) {
    Vec3 x;
    bool placed = false;
    while (!placed) {
      if (result.hi[2] - lo[2] >= 2.0 * r)
        for (int attempt = 0; attempt < attemptsPerParticle && !placed; ++attempt) {
          x = candidate(r);
          placed = !grid.overlaps(p, x, r);
        }
      if (placed) break;
      if (spans[2]) reject("no room left and the box cannot grow along a periodic z");
      result.hi[2] += 0.05 * (result.hi[2] - lo[2]);
      grid = OverlapGrid(box, lo, result.hi, cellSize, p);
    }
    const std::size_t slot = p.add(x, Vec3::Zero(), r, density, species);
    grid.insert(p, slot);
    ++result.inserted;
    result.volume += p.volume(slot);
    result.mass += p.mass[slot];
  }
  return result;
}

}  // namespace dpm
