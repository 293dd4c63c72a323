#include "Analysis/Drum/DrumSurface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Analysis/CoarseGraining.h"

namespace dpm {

std::pair<double, double> fitLine(const std::vector<double>& x, const std::vector<double>& z) {
  if (x.size() != z.size() || x.size() < 2) throw std::invalid_argument("fitLine: needs two or more points");
  double mx = 0.0, mz = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    mz += z[i];
  }
  mx /= double(x.size());
  mz /= double(x.size());
  double sxx = 0.0, sxz = 0.0;  // about the means, which keeps the sums well conditioned
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxz += (x[i] - mx) * (z[i] - mz);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("fitLine: all points have the same x");
  const double b = sxz / sxx;
  return {mz - b * mx, b};
}

DrumSurface measureDrumSurface(const ParticleStore& p, const PeriodicBox& box, double centreX, double centreZ,
                               double radius, double sliceLo, double sliceHi, const DrumSurfaceSettings& s) {
  if (!(s.spacing > 0.0) || s.depthPoints < 1 || !(s.fitFraction > 0.0 && s.fitFraction <= 1.0))
    throw std::invalid_argument("measureDrumSurface: spacing > 0, depthPoints >= 1, 0 < fitFraction <= 1");
  const std::size_t n = std::size_t(std::ceil(2.0 * radius / s.spacing));
  CgGrid grid;
  grid.lo = Vec3(centreX - radius, sliceLo, centreZ - radius);
  grid.hi = Vec3(centreX + radius, sliceHi, centreZ + radius);
  grid.n = {{n, std::size_t(s.depthPoints), n}};
  CgKernel kernel;
  kernel.width = s.cgWidth;
  const CgFields f = CoarseGraining(kernel, box).fields(p, grid);

  // phi(x, z) averaged over y; each column's points inside the drum, from the top down
  DrumSurface out;
  std::vector<double> columnMax(n, 0.0);
  std::vector<std::vector<double>> columns(n);  // phi from the top down
  std::vector<double> top(n, 0.0);               // z of each column's first point
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = grid.coordinate(0, i) - centreX;
    if (std::abs(dx) >= radius) continue;
    const double halfChord = std::sqrt(radius * radius - dx * dx);
    for (std::size_t kk = n; kk-- > 0;) {
      const double z = grid.coordinate(2, kk);
      if (std::abs(z - centreZ) >= halfChord) continue;
      double phi = 0.0;
      for (std::size_t j = 0; j < grid.n[1]; ++j) phi += f.volumeFraction[grid.index(i, j, kk)];
      phi /= double(grid.n[1]);
      if (columns[i].empty()) top[i] = z;
      columns[i].push_back(phi);
      columnMax[i] = std::max(columnMax[i], phi);
    }
  }
  std::vector<double> filled;
  for (double m : columnMax)
    if (m > 0.0) filled.push_back(m);
  if (filled.empty()) return out;
  std::nth_element(filled.begin(), filled.begin() + filled.size() / 2, filled.end());
  out.bulkVolumeFraction = filled[filled.size() / 2];
  const double threshold = 0.5 * out.bulkVolumeFraction;

  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& c = columns[i];
    // the first point from the top at or above the threshold; a column full up to the drum's top
    // (or empty) has no free surface
    std::size_t k = 0;
    while (k < c.size() && c[k] < threshold) ++k;
    if (k == 0 || k == c.size()) continue;
    const double zAbove = top[i] - double(k - 1) * s.spacing;
    const double t = (threshold - c[k - 1]) / (c[k] - c[k - 1]);  // c[k-1] < threshold <= c[k]
    out.x.push_back(grid.coordinate(0, i));
    out.z.push_back(zAbove - t * s.spacing);
  }
  if (out.x.size() < 3) return out;
  const double x0 = out.x.front(), x1 = out.x.back(), mid = 0.5 * (x0 + x1);
  out.xFitLo = mid - 0.5 * s.fitFraction * (x1 - x0);
  out.xFitHi = mid + 0.5 * s.fitFraction * (x1 - x0);
  std::vector<double> fx, fz;
  for (std::size_t i = 0; i < out.x.size(); ++i)
    if (out.x[i] >= out.xFitLo && out.x[i] <= out.xFitHi) {
      fx.push_back(out.x[i]);
      fz.push_back(out.z[i]);
    }
  out.fitPoints = fx.size();
  if (fx.size() < 3) return out;
  const auto [a, b] = fitLine(fx, fz);
  out.intercept = a;
  out.slope = b;
  out.angleDeg = std::atan(b) * 180.0 / M_PI;
  out.valid = true;
  return out;
}

}  // namespace dpm
