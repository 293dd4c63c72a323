// Coarse-graining: the kernel's normalisation, a simple cubic lattice (phi = pi/6), mass and
// momentum conservation, periodic images, the exact z-integral of the depth average, and the
// mass-conserving planar depth average.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Analysis/CoarseGraining.h"

namespace dpm {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double density = 4430.0;

// n[0] x n[1] x n[2] particles of diameter a at ((i + 1/2) a, ...), all with velocity v.
ParticleStore cubicLattice(double a, int nx, int ny, int nz, const Vec3& v = Vec3::Zero()) {
  ParticleStore p;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) p.add(Vec3(i + 0.5, j + 0.5, k + 0.5) * a, v, 0.5 * a, density, 0);
  return p;
}

double maxRelativeError(const std::vector<double>& values, double expected) {
  double worst = 0.0;
  for (double v : values) worst = std::max(worst, std::abs(v / expected - 1.0));
  return worst;
}

TEST(CgKernel, NormMatchesRadialQuadrature) {
  for (const double c : {1.0, 2.0, 3.0, 5.0}) {
    const CgKernel k{40e-6, c};
    // 4 pi int_0^{cw} r^2 exp(-r^2/2w^2) dr by Simpson's rule with 20000 intervals.
    const int n = 20000;
    const double R = k.radius(), h = R / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double r = i * h, f = r * r * std::exp(-r * r / (2.0 * k.width * k.width));
      sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * f;
    }
    const double integral = 4.0 * pi * sum * h / 3.0;
    EXPECT_NEAR(k.continuousNorm() * integral, 1.0, 1e-12) << "c = " << c;
  }
  const CgKernel k;
  EXPECT_EQ(k.value(k.radius() * k.radius()), 0.0);  // zero at and beyond the cut-off
  EXPECT_GT(k.value(0.99 * k.radius() * k.radius()), 0.0);
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

// Simple cubic lattice of spacing a and diameter a: phi = pi/6 away from the edges within 1 %
// (measured: 0.29 %, the ripple of the kernel's cut-off; the Gaussian alone would damp the lattice's
// modulation by exp(-2 pi^2 w^2 / a^2) = 3e-9).
TEST(CoarseGraining, SimpleCubicLatticeGivesPiOverSix) {
  const double a = 40e-6;  // w = a
  const Vec3 v(0.01, -0.02, 0.03);
  const ParticleStore p = cubicLattice(a, 14, 14, 14, v);
  const CoarseGraining cg(CgKernel{a, 3.0}, PeriodicBox{});
  // Points at least 4a from the lattice's faces (the cut-off is 3a); not aligned with the lattice.
  const CgGrid grid{Vec3::Constant(4.0 * a), Vec3::Constant(10.0 * a), {11, 13, 12}};
  const CgFields f = cg.fields(p, grid);
  EXPECT_LT(maxRelativeError(f.volumeFraction, pi / 6.0), 1e-2);
  EXPECT_LT(maxRelativeError(f.volumeFraction, pi / 6.0), 4e-3);  // what it achieves
  EXPECT_GT(maxRelativeError(f.volumeFraction, pi / 6.0), 1e-4);  // the ripple is real: not a constant
  EXPECT_LT(maxRelativeError(f.density, density * pi / 6.0), 4e-3);
  for (const Vec3& u : f.velocity) EXPECT_LT((u - v).norm(), 1e-15);
  // Near a face the field falls: half the kernel is outside at the lattice's boundary plane.
  const CgFields edge = cg.fields(p, CgGrid{Vec3(0.0, 6.0 * a, 6.0 * a), Vec3(0.2 * a, 6.2 * a, 6.2 * a), {1, 1, 1}});
  EXPECT_NEAR(edge.volumeFraction[0] / (pi / 6.0), 0.54, 0.03);
}

// A lattice periodic in x and y with periods 4a < 2 c w (several images of one particle reach the
// same point): pi/6 everywhere in the period, including the boundary cells.
TEST(CoarseGraining, PeriodicImagesCompleteTheLattice) {
  const double a = 40e-6;
  const ParticleStore p = cubicLattice(a, 4, 4, 12);
  PeriodicBox box;
  box.setPeriodic(0, 0.0, 4.0 * a);
  box.setPeriodic(1, 0.0, 4.0 * a);
  const CoarseGraining cg(CgKernel{a, 3.0}, box);
  const CgFields f = cg.fields(p, CgGrid{Vec3(0, 0, 5.0 * a), Vec3(4.0 * a, 4.0 * a, 7.0 * a), {16, 16, 4}});
  EXPECT_LT(maxRelativeError(f.volumeFraction, pi / 6.0), 1e-2);  // measured 0.24 %
  // The lattice is invariant under a shift by a (4 grid cells), across the boundary too.
  double asymmetry = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t j = 0; j < 16; ++j)
      for (std::size_t i = 0; i < 16; ++i)
        asymmetry = std::max(asymmetry, std::abs(f.volumeFraction[f.grid.index(i, j, k)] -
                                                 f.volumeFraction[f.grid.index((i + 4) % 16, (j + 12) % 16, k)]));
  EXPECT_LT(asymmetry, 1e-12);
  // Without the periodic box the corner columns see only a quarter of the lattice.
  const CgFields open = CoarseGraining(CgKernel{a, 3.0}, PeriodicBox{})
                            .fields(p, CgGrid{Vec3(0, 0, 5.0 * a), Vec3(4.0 * a, 4.0 * a, 7.0 * a), {16, 16, 4}});
  EXPECT_LT(open.volumeFraction[0], 0.5 * pi / 6.0);
}

struct RandomPacking {
  ParticleStore p;
  double mass = 0.0;
  Vec3 momentum = Vec3::Zero();
};

RandomPacking randomParticles(double side, int count, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomPacking r;
  for (int i = 0; i < count; ++i) {
    const Vec3 x(u(random) * side, u(random) * side, u(random) * side);
    const Vec3 v(u(random) - 0.5, u(random) - 0.5, u(random) - 0.5);
    r.p.add(x, v, (6.0 + 34.0 * u(random)) * 1e-6, density, 0);
    r.mass += r.p.mass.back();
    r.momentum += r.p.mass.back() * v;
  }
  return r;
}

double integral(const std::vector<double>& field, double cellVolume) {
  double sum = 0.0;
  for (double x : field) sum += x;
  return sum * cellVolume;
}

// Integrating rho over a grid that covers every particle's support gives the total mass
// (measured: 7e-15 relative with the Grid normalisation; 8e-6 with the continuous one at h = w/4).
TEST(CoarseGraining, ConservesMassAndMomentum) {
  const double side = 0.3e-3, w = 40e-6, R = 3.0 * w;
  const RandomPacking r = randomParticles(side, 60, 11);
  const CgGrid grid{Vec3::Constant(-R - 5e-6), Vec3::Constant(side + R + 5e-6), {56, 56, 56}};
  const CgFields f = CoarseGraining(CgKernel{w, 3.0, CgNormalisation::Grid}, PeriodicBox{}).fields(r.p, grid);
  EXPECT_NEAR(integral(f.density, grid.cellVolume()) / r.mass, 1.0, 1e-6);
  EXPECT_NEAR(integral(f.density, grid.cellVolume()) / r.mass, 1.0, 1e-12);
  Vec3 momentum = Vec3::Zero();
  for (const Vec3& m : f.momentum) momentum += m * grid.cellVolume();
  EXPECT_LT((momentum - r.momentum).norm(), 1e-12 * r.mass);
  double volume = 0.0;
  for (std::size_t i = 0; i < r.p.size(); ++i) volume += r.p.volume(i);
  EXPECT_NEAR(integral(f.volumeFraction, grid.cellVolume()) / volume, 1.0, 1e-12);

  // The continuous normalisation loses no mass at the cut-off either: the grid sum is only a
  // quadrature of its exact integral.
  const CgFields c = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).fields(r.p, grid);
  EXPECT_NEAR(integral(c.density, grid.cellVolume()) / r.mass, 1.0, 1e-4);
}

// Periodic in y: a grid spanning the period collects every image; mass is conserved exactly.
TEST(CoarseGraining, ConservesMassAcrossAPeriodicBoundary) {
  const double side = 0.2e-3, w = 40e-6, R = 3.0 * w;
  RandomPacking r = randomParticles(side, 40, 5);
  PeriodicBox box;
  box.setPeriodic(1, 0.0, side);
  const CgGrid grid{Vec3(-R, 0.0, -R), Vec3(side + R, side, side + R), {44, 20, 44}};  // 10 um in y
  const CgFields f = CoarseGraining(CgKernel{w, 3.0, CgNormalisation::Grid}, box).fields(r.p, grid);
  EXPECT_NEAR(integral(f.density, grid.cellVolume()) / r.mass, 1.0, 1e-12);
  // Without the images the mass near y = 0 and y = side would be lost.
  const CgFields open = CoarseGraining(CgKernel{w, 3.0, CgNormalisation::Grid}, PeriodicBox{}).fields(r.p, grid);
  EXPECT_LT(integral(open.density, grid.cellVolume()) / r.mass, 0.9);
}

// One particle fully inside [0, H]: sum of phi_bar dx dy = V / H (Grid normalisation: to
// round-off, measured 2e-15; continuous: 1.2e-5 at h = w/8).
TEST(CoarseGraining, DepthAverageOfOneParticleIntegratesToItsVolume) {
  const double w = 40e-6, R = 3.0 * w, H = 300e-6;
  ParticleStore p;
  p.add(Vec3(0.137e-3, 0.211e-3, 0.151e-3), Vec3::Zero(), 20e-6, density, 0);
  const double volume = p.volume(0);
  const CgGrid grid{Vec3(0.137e-3 - R - 7e-6, 0.211e-3 - R - 3e-6, 0.0), Vec3(0.137e-3 + R + 8e-6, 0.211e-3 + R + 9e-6, H),
                    {50, 52, 1}};
  const double dA = grid.spacing(0) * grid.spacing(1);
  const auto exact = CoarseGraining(CgKernel{w, 3.0, CgNormalisation::Grid}, PeriodicBox{})
                         .depthAveragedVolumeFraction(p, grid);
  EXPECT_NEAR(integral(exact, dA) * H / volume, 1.0, 1e-12);
  const auto continuous = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).depthAveragedVolumeFraction(p, grid);
  EXPECT_NEAR(integral(continuous, dA) * H / volume, 1.0, 1e-4);
  // A particle whose kernel reaches below z = 0 loses that part (the paper's integral over [0, H]).
  ParticleStore low;
  low.add(Vec3(0.137e-3, 0.211e-3, 20e-6), Vec3::Zero(), 20e-6, density, 0);
  const auto cut = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).depthAveragedVolumeFraction(low, grid);
  EXPECT_NEAR(integral(cut, dA) * H / volume, 0.5 * (1.0 + std::erf(20.0 / 40.0 / std::sqrt(2.0))), 0.02);
}

// The exact z-integral against a fine midpoint quadrature of the 3D field, for particles cut by
// z = 0 and z = H (measured: 4e-6 of the peak with 4000 z-cells).
TEST(CoarseGraining, DepthAverageEqualsTheZIntegralOfTheField) {
  const double w = 40e-6, H = 100e-6;
  ParticleStore p;
  p.add(Vec3(0.10e-3, 0.10e-3, 15e-6), Vec3::Zero(), 15e-6, density, 0);
  p.add(Vec3(0.17e-3, 0.13e-3, 70e-6), Vec3::Zero(), 30e-6, density, 0);
  p.add(Vec3(0.05e-3, 0.16e-3, 160e-6), Vec3::Zero(), 25e-6, density, 0);  // above H, its tail reaches in
  const CoarseGraining cg(CgKernel{w, 3.0}, PeriodicBox{});
  const CgGrid plane{Vec3(0, 0, 0), Vec3(0.25e-3, 0.25e-3, H), {10, 10, 1}};
  const std::vector<double> phiBar = cg.depthAveragedVolumeFraction(p, plane);
  const std::size_t nz = 4000;
  const CgFields f = cg.fields(p, CgGrid{plane.lo, plane.hi, {10, 10, nz}});
  double peak = 0.0, worst = 0.0;
  for (std::size_t j = 0; j < 10; ++j)
    for (std::size_t i = 0; i < 10; ++i) {
      double sum = 0.0;
      for (std::size_t k = 0; k < nz; ++k) sum += f.volumeFraction[f.grid.index(i, j, k)];
      const double quadrature = sum / double(nz);  // (1/H) sum phi dz
      peak = std::max(peak, quadrature);
      worst = std::max(worst, std::abs(phiBar[i + 10 * j] - quadrature));
    }
  EXPECT_GT(peak, 0.01);
  EXPECT_LT(worst, 1e-4 * peak);
}

// A lattice periodic in x, y and z with the depth range one z-period: phi_bar = pi/6 everywhere.
TEST(CoarseGraining, DepthAverageOfAPeriodicLatticeIsPiOverSix) {
  const double a = 40e-6;
  const ParticleStore p = cubicLattice(a, 5, 4, 3);
  PeriodicBox box;
  box.setPeriodic(0, 0.0, 5.0 * a);
  box.setPeriodic(1, 0.0, 4.0 * a);
  box.setPeriodic(2, 0.0, 3.0 * a);
  const auto phiBar = CoarseGraining(CgKernel{a, 3.0}, box)
                          .depthAveragedVolumeFraction(p, CgGrid{Vec3::Zero(), Vec3(5.0 * a, 4.0 * a, 3.0 * a), {20, 16, 1}});
  EXPECT_LT(maxRelativeError(phiBar, pi / 6.0), 1e-2);  // measured 0.26 %
  EXPECT_NEAR(mean(phiBar) / (pi / 6.0), 1.0, 1e-3);
}

// The mass-conserving depth average: a particle centred in [0, H) counts in full however close
// it is to z = 0 (Grid normalisation: to round-off; continuous: the grid's quadrature error),
// a particle centred above H not at all.
TEST(CoarseGraining, PlanarDepthAverageKeepsTheVolumeCentredInTheDepthRange) {
  const double w = 40e-6, R = 3.0 * w, H = 100e-6;
  const CgGrid grid{Vec3(0.137e-3 - R - 7e-6, 0.211e-3 - R - 3e-6, 0.0), Vec3(0.137e-3 + R + 8e-6, 0.211e-3 + R + 9e-6, H),
                    {50, 52, 1}};
  const double dA = grid.spacing(0) * grid.spacing(1);
  for (const double z : {20e-6, 60e-6}) {
    ParticleStore p;
    p.add(Vec3(0.137e-3, 0.211e-3, z), Vec3::Zero(), 20e-6, density, 0);
    const double volume = p.volume(0);
    const auto exact = CoarseGraining(CgKernel{w, 3.0, CgNormalisation::Grid}, PeriodicBox{}).planarVolumeFraction(p, grid);
    EXPECT_NEAR(integral(exact, dA) * H / volume, 1.0, 1e-12);
    const auto continuous = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).planarVolumeFraction(p, grid);
    EXPECT_NEAR(integral(continuous, dA) * H / volume, 1.0, 3e-4);  // measured 1.2e-4 at h = w/8
    // the paper's formula loses the tail below z = 0 for the low particle only
    const auto paper = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).depthAveragedVolumeFraction(p, grid);
    if (z < 30e-6) {
      EXPECT_LT(integral(paper, dA) * H / volume, 0.8);
    }
  }
  ParticleStore above;
  above.add(Vec3(0.137e-3, 0.211e-3, 110e-6), Vec3::Zero(), 20e-6, density, 0);
  const auto none = CoarseGraining(CgKernel{w, 3.0}, PeriodicBox{}).planarVolumeFraction(above, grid);
  EXPECT_EQ(integral(none, dA), 0.0);
}

// A single particle's planar field is the 2-D Gaussian: its value at the centre is
// V / (H 2 pi w^2 (1 - exp(-c^2/2))) and it falls by exp(-1/2) at one w.
TEST(CoarseGraining, PlanarDepthAverageIsATwoDimensionalGaussian) {
  const double w = 40e-6, H = 100e-6, c = 3.0;
  ParticleStore p;
  p.add(Vec3(0.5e-3, 0.5e-3, 50e-6), Vec3::Zero(), 20e-6, density, 0);
  // cell centres at 0.5e-3 (i = 50) and 0.5e-3 + w (i = 54): spacing w / 4
  const CgGrid grid{Vec3(0.5e-3 - 50.5 * w / 4, 0.5e-3 - 50.5 * w / 4, 0.0), Vec3(0.5e-3 + 50.5 * w / 4, 0.5e-3 + 50.5 * w / 4, H),
                    {101, 101, 1}};
  const auto phi = CoarseGraining(CgKernel{w, c}, PeriodicBox{}).planarVolumeFraction(p, grid);
  const double centre = p.volume(0) / (H * 2.0 * pi * w * w * (1.0 - std::exp(-0.5 * c * c)));
  EXPECT_NEAR(phi[50 + 101 * 50] / centre, 1.0, 1e-12);
  EXPECT_NEAR(phi[54 + 101 * 50] / centre, std::exp(-0.5), 1e-12);
  EXPECT_EQ(phi[50 + 101 * 100], 0.0);  // 50 spacings = 12.5 w: beyond the cut-off
}

TEST(CoarseGraining, RejectsBadInput) {
  EXPECT_THROW(CoarseGraining(CgKernel{0.0, 3.0}, PeriodicBox{}), std::invalid_argument);
  const CoarseGraining cg(CgKernel{}, PeriodicBox{});
  ParticleStore p;
  EXPECT_THROW(cg.fields(p, CgGrid{Vec3::Zero(), Vec3::Zero(), {1, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(cg.depthAveragedVolumeFraction(p, CgGrid{Vec3::Zero(), Vec3::Ones(), {2, 2, 2}}), std::invalid_argument);
  EXPECT_THROW(cg.planarVolumeFraction(p, CgGrid{Vec3::Zero(), Vec3::Ones(), {2, 2, 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace dpm
