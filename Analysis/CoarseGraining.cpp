#include "Analysis/CoarseGraining.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dpm {

namespace {

constexpr double pi = 3.14159265358979323846;

// The grid points along one axis within distance R of a centre c, with their Gaussian factors.
struct AxisSupport {
  long long first = 0, last = -1;    // index range (inclusive)
  std::vector<double> d2, gauss;     // squared distance and exp(-d^2 / 2w^2), per index - first
};

// clamp = false: the whole (unbounded) lattice, for the Grid normalisation.
AxisSupport axisSupport(const CgGrid& g, int a, double c, double R, double w, bool clamp) {
  AxisSupport s;
  const double h = g.spacing(a), c0 = g.coordinate(a, 0);
  s.first = (long long)std::ceil((c - R - c0) / h);
  s.last = (long long)std::floor((c + R - c0) / h);
  if (clamp) {
    s.first = std::max(s.first, 0LL);
    s.last = std::min(s.last, (long long)g.n[a] - 1);
  }
  for (long long i = s.first; i <= s.last; ++i) {
    const double d = c0 + double(i) * h - c;
    s.d2.push_back(d * d);
    s.gauss.push_back(std::exp(-d * d / (2.0 * w * w)));
  }
  return s;
}

void checkGrid(const CgGrid& g) {
  for (int a = 0; a < 3; ++a)
    if (g.n[a] == 0 || !(g.hi[a] > g.lo[a]))
      throw std::invalid_argument("CoarseGraining: grid axis " + std::to_string(a) +
                                  " needs at least one cell and hi > lo");
}

}  // namespace

double CgKernel::continuousNorm() const {
  const double c = cutoff;
  const double bracket = std::erf(c / std::sqrt(2.0)) - std::sqrt(2.0 / pi) * c * std::exp(-0.5 * c * c);
  return 1.0 / (std::pow(2.0 * pi, 1.5) * width * width * width * bracket);
}

double CgKernel::value(double r2) const {
  const double R = radius();
  return r2 < R * R ? continuousNorm() * std::exp(-r2 / (2.0 * width * width)) : 0.0;
}

std::vector<double> CgGrid::coordinates(int a) const {
  std::vector<double> c(n[a]);
  for (std::size_t i = 0; i < n[a]; ++i) c[i] = coordinate(a, i);
  return c;
}

CoarseGraining::CoarseGraining(const CgKernel& kernel, const PeriodicBox& box) : kernel_(kernel), box_(box) {
  if (!(kernel.width > 0.0) || !(kernel.cutoff > 0.0))
    throw std::invalid_argument("CoarseGraining: the kernel width and cut-off must be positive");
}

std::vector<Vec3> CoarseGraining::images(const Vec3& x, const CgGrid& grid) const {
  // Extent of the points the support may reach: the grid points, or the depth range in z for a
  // depth average (one cell in z).
  const double R = kernel_.radius();
  std::array<std::vector<double>, 3> shifts;
  for (int a = 0; a < 3; ++a) {
    const bool depth = a == 2 && grid.n[2] == 1;
    const double lo = depth ? grid.lo[a] : grid.coordinate(a, 0);
    const double hi = depth ? grid.hi[a] : grid.coordinate(a, grid.n[a] - 1);
    if (box_.periodic(a)) {
      const double L = box_.length(a);
      for (long long k = (long long)std::ceil((lo - R - x[a]) / L); k <= (long long)std::floor((hi + R - x[a]) / L); ++k)
        shifts[a].push_back(double(k) * L);
    } else if (x[a] + R > lo && x[a] - R < hi) {
      shifts[a].push_back(0.0);
    }
  }
  std::vector<Vec3> out;
  for (double sz : shifts[2])
    for (double sy : shifts[1])
      for (double sx : shifts[0]) out.push_back(x + Vec3(sx, sy, sz));
  return out;
}

CgFields CoarseGraining::fields(const ParticleStore& p, const CgGrid& grid) const {
  checkGrid(grid);
  CgFields f;
  f.grid = grid;
  f.volumeFraction.assign(grid.size(), 0.0);
  f.density.assign(grid.size(), 0.0);
  f.momentum.assign(grid.size(), Vec3::Zero());
  const double w = kernel_.width, R = kernel_.radius(), R2 = R * R;
  for (std::size_t q = 0; q < p.size(); ++q) {
    const std::vector<Vec3> centres = images(p.position[q], grid);
    if (centres.empty()) continue;
    double norm = kernel_.continuousNorm();
    if (kernel_.normalisation == CgNormalisation::Grid) {
      // Sum of the weights over the unbounded lattice inside the cut-off sphere.
      AxisSupport s[3];
      for (int a = 0; a < 3; ++a) s[a] = axisSupport(grid, a, p.position[q][a], R, w, false);
      double sum = 0.0;
      for (std::size_t k = 0; k < s[2].d2.size(); ++k)
        for (std::size_t j = 0; j < s[1].d2.size(); ++j)
          for (std::size_t i = 0; i < s[0].d2.size(); ++i)
            if (s[0].d2[i] + s[1].d2[j] + s[2].d2[k] < R2) sum += s[0].gauss[i] * s[1].gauss[j] * s[2].gauss[k];
      norm = sum > 0.0 ? 1.0 / (sum * grid.cellVolume()) : 0.0;
    }
    const double volume = p.volume(q), mass = p.mass[q];
    const Vec3 momentum = mass * p.velocity[q];
    for (const Vec3& c : centres) {
      AxisSupport s[3];
      for (int a = 0; a < 3; ++a) s[a] = axisSupport(grid, a, c[a], R, w, true);
      for (std::size_t k = 0; k < s[2].d2.size(); ++k) {
        for (std::size_t j = 0; j < s[1].d2.size(); ++j) {
          const double dyz2 = s[1].d2[j] + s[2].d2[k];
          if (dyz2 >= R2) continue;
          const double gyz = norm * s[1].gauss[j] * s[2].gauss[k];
          const std::size_t row = grid.index(0, std::size_t(s[1].first) + j, std::size_t(s[2].first) + k);
          for (std::size_t i = 0; i < s[0].d2.size(); ++i) {
            if (dyz2 + s[0].d2[i] >= R2) continue;
            const double psi = gyz * s[0].gauss[i];
            const std::size_t at = row + std::size_t(s[0].first) + i;
            f.volumeFraction[at] += volume * psi;
            f.density[at] += mass * psi;
            f.momentum[at] += momentum * psi;
          }
        }
      }
    }
  }
  f.velocity.resize(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k)
    f.velocity[k] = f.density[k] > 0.0 ? Vec3(f.momentum[k] / f.density[k]) : Vec3::Zero();
  return f;
}

std::vector<double> CoarseGraining::depthAveragedVolumeFraction(const ParticleStore& p, const CgGrid& grid) const {
  checkGrid(grid);
  if (grid.n[2] != 1) throw std::invalid_argument("CoarseGraining: a depth average needs a grid with one cell in z");
  const std::size_t nx = grid.n[0];
  std::vector<double> phiBar(nx * grid.n[1], 0.0);
  const double w = kernel_.width, R = kernel_.radius(), R2 = R * R;
  const double H = grid.hi.z() - grid.lo.z(), s = std::sqrt(2.0) * w;
  const double zFactor = std::sqrt(pi / 2.0) * w;  // int exp(-z^2/2w^2) dz = zFactor [erf(b/s) - erf(a/s)]
  for (std::size_t q = 0; q < p.size(); ++q) {
    const std::vector<Vec3> centres = images(p.position[q], grid);
    if (centres.empty()) continue;
    double norm = kernel_.continuousNorm();
    if (kernel_.normalisation == CgNormalisation::Grid) {
      const AxisSupport sx = axisSupport(grid, 0, p.position[q].x(), R, w, false);
      const AxisSupport sy = axisSupport(grid, 1, p.position[q].y(), R, w, false);
      double sum = 0.0;
      for (std::size_t j = 0; j < sy.d2.size(); ++j)
        for (std::size_t i = 0; i < sx.d2.size(); ++i) {
          const double rho2 = sx.d2[i] + sy.d2[j];
          if (rho2 < R2) sum += sx.gauss[i] * sy.gauss[j] * 2.0 * zFactor * std::erf(std::sqrt(R2 - rho2) / s);
        }
      norm = sum > 0.0 ? 1.0 / (sum * grid.spacing(0) * grid.spacing(1)) : 0.0;
    }
    const double weight = p.volume(q) * norm / H;
    for (const Vec3& c : centres) {
      const AxisSupport sx = axisSupport(grid, 0, c.x(), R, w, true);
      const AxisSupport sy = axisSupport(grid, 1, c.y(), R, w, true);
      const double zLo = grid.lo.z() - c.z(), zHi = grid.hi.z() - c.z();
      for (std::size_t j = 0; j < sy.d2.size(); ++j) {
        if (sy.d2[j] >= R2) continue;
        const std::size_t row = (std::size_t(sy.first) + j) * nx + std::size_t(sx.first);
        for (std::size_t i = 0; i < sx.d2.size(); ++i) {
          const double rho2 = sx.d2[i] + sy.d2[j];
          if (rho2 >= R2) continue;
          const double L = std::sqrt(R2 - rho2);
          const double a = std::max(zLo, -L), b = std::min(zHi, L);
          if (b <= a) continue;
          phiBar[row + i] += weight * sx.gauss[i] * sy.gauss[j] * zFactor * (std::erf(b / s) - std::erf(a / s));
        }
      }
    }
  }
  return phiBar;
}

std::vector<double> CoarseGraining::planarVolumeFraction(const ParticleStore& p, const CgGrid& grid) const {
  checkGrid(grid);
  if (grid.n[2] != 1) throw std::invalid_argument("CoarseGraining: a depth average needs a grid with one cell in z");
  const std::size_t nx = grid.n[0];
  std::vector<double> phiXY(nx * grid.n[1], 0.0);
  const double w = kernel_.width, R = kernel_.radius(), R2 = R * R, c = kernel_.cutoff;
  const double H = grid.hi.z() - grid.lo.z();
  const double continuousNorm = 1.0 / (2.0 * pi * w * w * (1.0 - std::exp(-0.5 * c * c)));
  for (std::size_t q = 0; q < p.size(); ++q) {
    const double z = p.position[q].z();
    if (z < grid.lo.z() || z >= grid.hi.z()) continue;
    const std::vector<Vec3> centres = images(p.position[q], grid);
    double norm = continuousNorm;
    if (kernel_.normalisation == CgNormalisation::Grid) {
      const AxisSupport sx = axisSupport(grid, 0, p.position[q].x(), R, w, false);
      const AxisSupport sy = axisSupport(grid, 1, p.position[q].y(), R, w, false);
      double sum = 0.0;
      for (std::size_t j = 0; j < sy.d2.size(); ++j)
        for (std::size_t i = 0; i < sx.d2.size(); ++i)
          if (sx.d2[i] + sy.d2[j] < R2) sum += sx.gauss[i] * sy.gauss[j];
      norm = sum > 0.0 ? 1.0 / (sum * grid.spacing(0) * grid.spacing(1)) : 0.0;
    }
    const double weight = p.volume(q) * norm / H;
    for (const Vec3& image : centres) {
      if (image.z() != z) continue;  // images in z would count the particle twice
      const AxisSupport sx = axisSupport(grid, 0, image.x(), R, w, true);
      const AxisSupport sy = axisSupport(grid, 1, image.y(), R, w, true);
      for (std::size_t j = 0; j < sy.d2.size(); ++j) {
        if (sy.d2[j] >= R2) continue;
        const std::size_t row = (std::size_t(sy.first) + j) * nx + std::size_t(sx.first);
        for (std::size_t i = 0; i < sx.d2.size(); ++i)
          if (sx.d2[i] + sy.d2[j] < R2) phiXY[row + i] += weight * sx.gauss[i] * sy.gauss[j];
      }
    }
  }
  return phiXY;
}

}  // namespace dpm
