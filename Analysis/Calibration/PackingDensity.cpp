#include "Analysis/Calibration/PackingDensity.h"

#include "Analysis/Spreading/SlabSolidFraction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dpm {

namespace {
bool inside(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y() && x.z() >= lo.z() &&
         x.z() <= hi.z();
}
}  // namespace

Packing Packing::inBox(const ParticleStore& p, const Vec3& lo, const Vec3& hi) {
  Packing k;
  const Vec3 size = hi - lo;
  k.volume = std::max(0.0, size.x()) * std::max(0.0, size.y()) * std::max(0.0, size.z());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!inside(p.position[i], lo, hi)) continue;
    k.mass += p.mass[i];
    k.solidVolume += p.volume(i);
    ++k.particles;
  }
  return k;
}

double surfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double cell, double floor) {
  if (!(cell > 0.0 && hi.x() > lo.x() && hi.y() > lo.y()))
    throw std::invalid_argument("surfaceHeight: need cell > 0 and a box of positive area");
  const double lx = hi.x() - lo.x(), ly = hi.y() - lo.y();
  const std::size_t nx = std::size_t(std::ceil(lx / cell - 1e-9)), ny = std::size_t(std::ceil(ly / cell - 1e-9));
  std::vector<double> top(nx * ny, floor);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if (!inside(x, lo, hi)) continue;
    const std::size_t cx = std::min(nx - 1, std::size_t((x.x() - lo.x()) / cell));
    const std::size_t cy = std::min(ny - 1, std::size_t((x.y() - lo.y()) / cell));
    double& t = top[cx * ny + cy];
    t = std::max(t, x.z() + p.radius[i]);
  }
  double sum = 0.0;
  for (std::size_t cx = 0; cx < nx; ++cx)
    for (std::size_t cy = 0; cy < ny; ++cy) {
      const double wx = std::min(cell, lx - double(cx) * cell), wy = std::min(cell, ly - double(cy) * cell);
      sum += wx * wy * (top[cx * ny + cy] - floor);
    }
  return sum / (lx * ly);
}

double halfBulkSurfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double dz, double bulk,
                             double floor) {
  if (!(dz > 0.0 && bulk > 0.0 && hi.x() > lo.x() && hi.y() > lo.y()))
    throw std::invalid_argument("halfBulkSurfaceHeight: need dz > 0, bulk > 0 and a box of positive area");
  double top = floor;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (inside(p.position[i], Vec3(lo.x(), lo.y(), floor - p.radius[i]), hi)) top = std::max(top, p.position[i].z() + p.radius[i]);
  const std::size_t n = std::size_t(std::ceil((top - floor) / dz)) + 1;
  std::vector<double> solid(n, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    if (!inside(x, Vec3(lo.x(), lo.y(), floor - r), hi)) continue;
    const std::size_t k0 = std::size_t(std::max(0.0, std::floor((x.z() - r - floor) / dz)));
    const std::size_t k1 = std::min(n - 1, std::size_t(std::floor((x.z() + r - floor) / dz)));
    for (std::size_t k = k0; k <= k1; ++k)
      solid[k] += sphereSlabVolume(r, x.z(), floor + double(k) * dz, floor + double(k + 1) * dz);
  }
  const double sliceVolume = (hi.x() - lo.x()) * (hi.y() - lo.y()) * dz, half = 0.5 * bulk;
  for (std::size_t k = n; k-- > 1;) {
    const double above = solid[k] / sliceVolume, below = solid[k - 1] / sliceVolume;
    if (above < half && below >= half)
      return floor + (double(k) - 0.5 + (half - below) / (above - below)) * dz;  // between the two centres
  }
  return floor;
}

}  // namespace dpm
