#include "Analysis/Calibration/HeapProfile.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dpm {

SurfaceProfile SurfaceProfile::measure(const ParticleStore& p, double xMin, double xMax, double binWidth,
                                       double floor) {
  if (!(xMax > xMin && binWidth > 0.0)) throw std::invalid_argument("SurfaceProfile: need xMax > xMin, binWidth > 0");
  const std::size_t bins = std::size_t(std::ceil((xMax - xMin) / binWidth - 1e-9));
  SurfaceProfile s;
  s.xMin = xMin;
  s.xMax = xMax;
  s.x.resize(bins);
  s.height.assign(bins, floor);
  for (std::size_t b = 0; b < bins; ++b) s.x[b] = xMin + (double(b) + 0.5) * binWidth;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double xi = p.position[i].x(), r = p.radius[i];
    // the bins whose centre line passes through the sphere
    const double first = std::ceil((xi - r - xMin) / binWidth - 0.5), last = std::floor((xi + r - xMin) / binWidth - 0.5);
    for (double bb = std::max(first, 0.0); bb <= last && bb < double(bins); bb += 1.0) {
      const std::size_t b = std::size_t(bb);
      const double dx = s.x[b] - xi;
      if (dx * dx >= r * r) continue;
      s.height[b] = std::max(s.height[b], p.position[i].z() + std::sqrt(r * r - dx * dx));
    }
  }
  return s;
}

LineFit LineFit::fit(const std::vector<double>& x, const std::vector<double>& z) {
  if (x.size() != z.size()) throw std::invalid_argument("LineFit: x and z differ in length");
  LineFit f;
  f.points = x.size();
  if (x.size() < 2) return f;
  // centred x keeps the system well conditioned for x far from 0
  double mean = 0.0;
  for (double v : x) mean += v / double(x.size());
  Eigen::MatrixXd a(x.size(), 2);
  Eigen::VectorXd b(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    a(Eigen::Index(k), 0) = x[k] - mean;
    a(Eigen::Index(k), 1) = 1.0;
    b(Eigen::Index(k)) = z[k];
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(b);
  f.slope = c(0);
  f.intercept = c(1) - c(0) * mean;
  f.rmsResidual = std::sqrt((a * c - b).squaredNorm() / double(x.size()));
  return f;
}

HeapFit HeapFit::fit(const SurfaceProfile& s, double lowFraction, double highFraction, double floor) {
  if (!(0.0 <= lowFraction && lowFraction < highFraction && highFraction <= 1.0))
    throw std::invalid_argument("HeapFit: need 0 <= lowFraction < highFraction <= 1");
  HeapFit h;
  if (s.x.empty()) return h;
  const std::size_t peak = std::size_t(std::max_element(s.height.begin(), s.height.end()) - s.height.begin());
  h.peakX = s.x[peak];
  h.height = s.height[peak] - floor;
  const double lo = floor + lowFraction * h.height, hi = floor + highFraction * h.height;
  std::vector<double> xl, zl, xr, zr;
  for (std::size_t b = 0; b < s.x.size(); ++b) {
    if (s.height[b] < lo || s.height[b] > hi) continue;
    if (b < peak) {
      xl.push_back(s.x[b]);
      zl.push_back(s.height[b]);
    } else if (b > peak) {
      xr.push_back(s.x[b]);
      zr.push_back(s.height[b]);
    }
  }
  h.left = LineFit::fit(xl, zl);
  h.right = LineFit::fit(xr, zr);
  const double degrees = 180.0 / M_PI;
  h.angleLeftDeg = std::atan(std::abs(h.left.slope)) * degrees;
  h.angleRightDeg = std::atan(std::abs(h.right.slope)) * degrees;
  h.angleDeg = 0.5 * (h.angleLeftDeg + h.angleRightDeg);
  // the toes: where the lines meet the floor, kept within the profile's range (a line that does
  // not descend towards its side reaches no toe there)
  h.toeLeft = h.left.slope > 0.0 ? std::clamp(h.left.xAt(floor), s.xMin, h.peakX) : s.xMin;
  h.toeRight = h.right.slope < 0.0 ? std::clamp(h.right.xAt(floor), h.peakX, s.xMax) : s.xMax;
  return h;
}

}  // namespace dpm
