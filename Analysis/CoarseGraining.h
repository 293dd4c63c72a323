#pragma once
// Coarse-grained (CG) continuum fields from particle data (paper, section 2.5.2): a Gaussian
// kernel psi of width (standard deviation) w, cut off at c*w, normalised over the truncated sphere
// so that no mass is lost at the cut-off. Each particle visits only the grid points inside its
// cut-off sphere (cost ~ particles x kernel support, not particles x grid points); periodic
// directions of the PeriodicBox are handled by images. Usable at any time from any driver:
//
//   CoarseGraining cg(CgKernel{}, periodicBox());
//   CgFields f = cg.fields(particles(), CgGrid{lo, hi, {nx, ny, nz}});
//   std::vector<double> phiBar = cg.depthAveragedVolumeFraction(particles(), CgGrid{lo, hi, {nx, ny, 1}});
#include <array>
#include <cstddef>
#include <vector>

#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"

namespace dpm {

// How the kernel's weights are normalised.
//  Continuous: psi integrates to exactly 1 over the truncated sphere; the fields are the exact
//              continuum fields sampled at the grid points (the paper's definition; the default).
//  Grid:       per particle, the weights at the grid lattice points inside the cut-off sum to 1 / (cell
//              volume), so sums over a grid that covers the support conserve mass and momentum to
//              round-off. Tends to Continuous as the spacing goes to zero. (A periodic axis keeps this
//              exact when the grid spans the period with a whole number of cells.)
enum class CgNormalisation { Continuous, Grid };

struct CgKernel {
  double width = 40e-6;  // w [m], the paper's value (about the largest particle radius)
  double cutoff = 3.0;   // c: psi = 0 beyond c*w
  CgNormalisation normalisation = CgNormalisation::Continuous;

  double radius() const { return cutoff * width; }
  // 1 / N with N = integral of exp(-r^2 / 2w^2) over the sphere r < c w
  //              = (2 pi)^(3/2) w^3 [erf(c / sqrt 2) - sqrt(2 / pi) c exp(-c^2 / 2)].
  double continuousNorm() const;
  // psi(r) with the continuous normalisation (0 for r >= c w).
  double value(double r2) const;
};

// A regular grid of points at cell centres: n[a] cells of [lo[a], hi[a]] along axis a.
// For a depth average the grid has one cell in z, and [lo.z, hi.z] is the depth range.
struct CgGrid {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();
  std::array<std::size_t, 3> n{{1, 1, 1}};

  double spacing(int a) const { return (hi[a] - lo[a]) / double(n[a]); }
  double coordinate(int a, std::size_t i) const { return lo[a] + (double(i) + 0.5) * spacing(a); }
  std::vector<double> coordinates(int a) const;
  std::size_t size() const { return n[0] * n[1] * n[2]; }
  // x fastest, z slowest: an HDF5 array of shape (nz, ny, nx).
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return i + n[0] * (j + n[1] * k); }
  double cellVolume() const { return spacing(0) * spacing(1) * spacing(2); }
};

struct CgFields {
  CgGrid grid;
  std::vector<double> volumeFraction;  // phi = sum_i V_i psi(r - r_i)
  std::vector<double> density;         // rho = sum_i m_i psi(r - r_i)
  std::vector<Vec3> momentum;          // p = sum_i m_i v_i psi(r - r_i)
  std::vector<Vec3> velocity;          // p / rho (zero where rho = 0)
};

class CoarseGraining {
 public:
  // Throws std::invalid_argument for a non-positive width or cut-off.
  CoarseGraining(const CgKernel& kernel, const PeriodicBox& box);
  const CgKernel& kernel() const { return kernel_; }

  // Volume fraction, density, momentum and velocity at every point of `grid`.
  CgFields fields(const ParticleStore& p, const CgGrid& grid) const;

  // phi_bar(x, y) = 1/H int_{lo.z}^{hi.z} phi dz, H = hi.z - lo.z, on the nx x ny points of a grid
  // with one cell in z; values[i + nx j]. The z-integral of the truncated kernel is exact: at in-plane
  // distance rho the sphere spans |z - z_i| < L = sqrt(c^2 w^2 - rho^2), so
  //   int psi dz = norm exp(-rho^2/2w^2) sqrt(pi/2) w [erf(b / sqrt2 w) - erf(a / sqrt2 w)],
  //   a = max(lo.z - z_i, -L), b = min(hi.z - z_i, L).
  // (Grid normalisation: the in-plane lattice sum of the full z-integral is normalised.)
  std::vector<double> depthAveragedVolumeFraction(const ParticleStore& p, const CgGrid& grid) const;

  // The mass-conserving depth average (MercuryDPM's CG<XY>): the particles whose centres lie in
  // [lo.z, hi.z) spread their volume in the plane with a 2-D Gaussian of width w cut off at c w,
  //   phi_xy(x, y) = 1/H sum_i V_i psi_2(x - x_i, y - y_i),  psi_2 normalised over the disc
  //   (continuous: 1 / [2 pi w^2 (1 - exp(-c^2/2))]; Grid: per particle over the lattice),
  // so that its integral over the plane is the solid volume centred in the depth range over H:
  // its mean over a region is that region's mass fraction, up to the kernel's spill at the edges.
  std::vector<double> planarVolumeFraction(const ParticleStore& p, const CgGrid& grid) const;

 private:
  // The images of a particle at x whose support reaches the grid's points (all axes).
  std::vector<Vec3> images(const Vec3& x, const CgGrid& grid) const;

  CgKernel kernel_;
  PeriodicBox box_;
};

}  // namespace dpm
