// The calibration drivers' analysis (Analysis/Calibration/) against hand-computed cases: the
// surface profile of known spheres, least-squares lines, the angles of a synthetic heap, the bulk
// packing of a lattice, the surface height of columns, the Hausner ratio, and the drivers' rest
// criterion (kinetic energy over M g D50).
#include <gtest/gtest.h>

#include <cmath>

#include "Analysis/Calibration/HeapProfile.h"
#include "Analysis/Calibration/PackingDensity.h"
#include "Drivers/Calibration/RestCriterion.h"

namespace dpm {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(SurfaceProfile, OneSphereGivesItsCapAndTheFloorElsewhere) {
  ParticleStore p;
  p.add(Vec3(5e-6, 1e-6, 20e-6), Vec3::Zero(), 4e-6, 4430.0, 0);
  // bins of 2 um on [0, 12 um]: centres 1, 3, 5, 7, 9, 11 um
  const SurfaceProfile s = SurfaceProfile::measure(p, 0.0, 12e-6, 2e-6, -1e-6);
  ASSERT_EQ(s.x.size(), 6u);
  EXPECT_DOUBLE_EQ(s.x[2], 5e-6);
  EXPECT_EQ(s.height[0], -1e-6);                                  // dx = 4 um = r: the line only touches
  EXPECT_NEAR(s.height[1], 20e-6 + std::sqrt(12.0) * 1e-6, 1e-18);  // dx = 2 um: z + sqrt(16 - 4) um
  EXPECT_DOUBLE_EQ(s.height[2], 24e-6);                           // over the centre: z + r
  EXPECT_NEAR(s.height[3], 20e-6 + std::sqrt(12.0) * 1e-6, 1e-18);
  EXPECT_EQ(s.height[4], -1e-6);
  EXPECT_EQ(s.height[5], -1e-6);
}

TEST(SurfaceProfile, TheTopmostOfOverlappingSpheresCounts) {
  ParticleStore p;
  p.add(Vec3(5e-6, 0.0, 10e-6), Vec3::Zero(), 5e-6, 4430.0, 0);
  p.add(Vec3(6e-6, 3e-6, 12e-6), Vec3::Zero(), 2e-6, 4430.0, 0);  // behind it in y, higher
  const SurfaceProfile s = SurfaceProfile::measure(p, 0.0, 10e-6, 2e-6);  // centres 1, 3, 5, 7, 9
  EXPECT_DOUBLE_EQ(s.height[2], std::max(15e-6, 12e-6 + std::sqrt(3.0) * 1e-6));  // 15 um
  EXPECT_DOUBLE_EQ(s.height[3], std::max(10e-6 + std::sqrt(21.0) * 1e-6, 12e-6 + std::sqrt(3.0) * 1e-6));
}

TEST(LineFit, ThreePointsByHand) {
  // (0, 0), (1, 1), (2, 1): slope 1/2, intercept 1/6, residuals -1/6, 1/3, -1/6
  const LineFit f = LineFit::fit({0.0, 1.0, 2.0}, {0.0, 1.0, 1.0});
  EXPECT_NEAR(f.slope, 0.5, 1e-15);
  EXPECT_NEAR(f.intercept, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(f.rmsResidual, std::sqrt(1.0 / 18.0), 1e-15);
  EXPECT_EQ(f.points, 3u);
}

TEST(LineFit, ExactLineFarFromTheOrigin) {
  std::vector<double> x, z;
  for (int k = 0; k < 20; ++k) {
    x.push_back(1.0 + 1e-5 * k);
    z.push_back(-0.7 * x.back() + 0.3);
  }
  const LineFit f = LineFit::fit(x, z);
  EXPECT_NEAR(f.slope, -0.7, 1e-9);
  EXPECT_NEAR(f.intercept, 0.3, 1e-9);
  EXPECT_NEAR(f.xAt(0.3 - 0.7), 1.0, 1e-9);
}

TEST(LineFit, TooFewPointsGiveNoLine) {
  const LineFit f = LineFit::fit({1.0}, {2.0});
  EXPECT_EQ(f.points, 1u);
  EXPECT_EQ(f.slope, 0.0);
  EXPECT_THROW(LineFit::fit({1.0, 2.0}, {1.0}), std::invalid_argument);
}

// A heap with straight flanks at 30 deg (left) and 40 deg (right), apex H at x = 0.4, its top
// rounded (cut at 0.9 H) and a flat toe layer of 0.1 H: the fit between 0.2 H and 0.8 H sees the
// straight parts only.
SurfaceProfile syntheticHeap(double h, double left, double right, double bin, std::size_t apexBin) {
  SurfaceProfile s;
  s.xMin = 0.0;
  s.xMax = 1.0;
  const double apex = (double(apexBin) + 0.5) * bin;
  for (std::size_t k = 0; double(k) * bin < 1.0; ++k) {
    const double x = (double(k) + 0.5) * bin;
    const double z = h - std::abs(x - apex) * std::tan((x < apex ? left : right) * pi / 180.0);
    s.x.push_back(x);
    s.height.push_back(k == apexBin ? h : std::clamp(z, 0.1 * h, 0.9 * h));
  }
  return s;
}

TEST(HeapFit, RecoversTheFlankAnglesTheHeightAndTheToes) {
  const double h = 0.2, bin = 1e-3, apex = 0.4005;
  const SurfaceProfile s = syntheticHeap(h, 30.0, 40.0, bin, 400);
  const HeapFit f = HeapFit::fit(s, 0.2, 0.8);
  ASSERT_TRUE(f.valid());
  EXPECT_NEAR(f.height, h, 1e-12);
  EXPECT_NEAR(f.peakX, apex, 1e-12);
  EXPECT_NEAR(f.angleLeftDeg, 30.0, 1e-9);
  EXPECT_NEAR(f.angleRightDeg, 40.0, 1e-9);
  EXPECT_NEAR(f.angleDeg, 35.0, 1e-9);
  EXPECT_NEAR(f.toeLeft, apex - h / std::tan(30.0 * pi / 180.0), 1e-9);
  EXPECT_NEAR(f.toeRight, apex + h / std::tan(40.0 * pi / 180.0), 1e-9);
  EXPECT_NEAR(f.base(), h / std::tan(30.0 * pi / 180.0) + h / std::tan(40.0 * pi / 180.0), 1e-9);
  // the points between 0.2 H and 0.8 H: 0.6 H / tan(theta) of x on each side
  EXPECT_NEAR(double(f.left.points) * bin, 0.6 * h / std::tan(30.0 * pi / 180.0), 2.0 * bin);
  EXPECT_NEAR(f.left.rmsResidual, 0.0, 1e-12);
}

TEST(HeapFit, ToesOutsideTheProfileAreClampedToItsRange) {
  // a 45-deg heap cut by the profile's ends at height 0.5 H: the lines reach the floor outside
  SurfaceProfile s;
  s.xMin = 0.25;
  s.xMax = 0.75;
  for (double x = 0.2505; x < 0.75; x += 1e-3) {
    s.x.push_back(x);
    s.height.push_back(0.5 - std::abs(x - 0.5));
  }
  const HeapFit f = HeapFit::fit(s, 0.6, 0.9);
  EXPECT_NEAR(f.angleDeg, 45.0, 1e-9);
  EXPECT_EQ(f.toeLeft, 0.25);
  EXPECT_EQ(f.toeRight, 0.75);
  EXPECT_THROW(HeapFit::fit(s, 0.8, 0.2), std::invalid_argument);
}

TEST(HeapFit, AFlatBedHasNoFlanks) {
  SurfaceProfile s;
  s.xMin = 0.0;
  s.xMax = 1.0;
  for (int k = 0; k < 10; ++k) {
    s.x.push_back(0.05 + 0.1 * k);
    s.height.push_back(k == 3 ? 0.011 : 0.01);  // one bump: the peak
  }
  const HeapFit f = HeapFit::fit(s, 0.2, 0.8);  // band [0.0022, 0.0088]: no point in it
  EXPECT_FALSE(f.valid());
  EXPECT_EQ(f.angleDeg, 0.0);
  EXPECT_EQ(f.base(), 1.0);
}

// Spheres of radius r on a simple cubic lattice of spacing 2r: solid fraction pi / 6.
ParticleStore cubicLattice(int nx, int ny, int nz, double r) {
  ParticleStore p;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) p.add(Vec3((2 * i + 1) * r, (2 * j + 1) * r, (2 * k + 1) * r), Vec3::Zero(), r, 4000.0, 0);
  return p;
}

TEST(Packing, CubicLatticeHasSolidFractionPiOverSix) {
  const double r = 10e-6;
  const ParticleStore p = cubicLattice(3, 3, 3, r);
  const Packing k = Packing::inBox(p, Vec3::Zero(), Vec3(6 * r, 6 * r, 6 * r));
  EXPECT_EQ(k.particles, 27u);
  EXPECT_NEAR(k.solidFraction(), pi / 6.0, 1e-12);
  EXPECT_NEAR(k.density(), 4000.0 * pi / 6.0, 1e-8);
  EXPECT_NEAR(k.mass, 27 * 4000.0 * 4.0 / 3.0 * pi * r * r * r, 1e-20);
  // the lower two layers only: their centres at r and 3r
  const Packing lower = Packing::inBox(p, Vec3::Zero(), Vec3(6 * r, 6 * r, 4 * r));
  EXPECT_EQ(lower.particles, 18u);
  EXPECT_NEAR(lower.solidFraction(), 18.0 * 4.0 / 3.0 * pi / (6.0 * 6.0 * 4.0), 1e-12);
  EXPECT_EQ(Packing().density(), 0.0);
}

TEST(SurfaceHeight, MeanOfTheColumnTopsWeightedByArea) {
  const double r = 10e-6;
  ParticleStore p = cubicLattice(2, 1, 3, r);  // two columns of three spheres: tops at 6r
  p.add(Vec3(3 * r, r, 7 * r), Vec3::Zero(), r, 4000.0, 0);  // one more on the second column: top 8r
  // columns of side 2r over [0, 4r] x [0, 2r]
  EXPECT_NEAR(surfaceHeight(p, Vec3::Zero(), Vec3(4 * r, 2 * r, 1.0), 2 * r, 0.0), 7 * r, 1e-18);
  // measured from a floor at z = r
  EXPECT_NEAR(surfaceHeight(p, Vec3::Zero(), Vec3(4 * r, 2 * r, 1.0), 2 * r, r), 6 * r, 1e-18);
  // a third, empty column (the floor) of half the width: (6r + 8r) * 2r + 0 * r over 5r of length
  EXPECT_NEAR(surfaceHeight(p, Vec3::Zero(), Vec3(5 * r, 2 * r, 1.0), 2 * r, 0.0), (14.0 * 2.0) / 5.0 * r, 1e-18);
  EXPECT_THROW(surfaceHeight(p, Vec3::Zero(), Vec3(4 * r, 2 * r, 1.0), 0.0, 0.0), std::invalid_argument);
}

TEST(SurfaceHeight, HalfBulkContourOfACubicLattice) {
  const double r = 10e-6;
  ParticleStore p = cubicLattice(3, 3, 4, r);  // top layer's centres at 7r
  const Vec3 lo = Vec3::Zero(), hi(6 * r, 6 * r, 1.0);
  // a slice through the top layer at u from its centres holds pi (r^2 - u^2) / (4 r^2): half of
  // the lattice's pi / 6 at u = r sqrt(2/3)
  const double level = halfBulkSurfaceHeight(p, lo, hi, r / 20, pi / 6.0, 0.0);
  EXPECT_NEAR(level, 7 * r + std::sqrt(2.0 / 3.0) * r, 0.005 * r);
  // one grain on top (a column top 2r higher: their mean 2r/9 higher) does not move the contour
  p.add(Vec3(r, r, 9 * r), Vec3::Zero(), r, 4000.0, 0);
  EXPECT_NEAR(surfaceHeight(p, lo, hi, 2 * r, 0.0) - 8 * r, 2.0 * r / 9.0, 1e-18);
  EXPECT_NEAR(halfBulkSurfaceHeight(p, lo, hi, r / 20, pi / 6.0, 0.0), level, 1e-12 * r);
  // no bed: the floor
  EXPECT_EQ(halfBulkSurfaceHeight(ParticleStore(), lo, hi, r / 20, pi / 6.0, 2 * r), 2 * r);
  EXPECT_THROW(halfBulkSurfaceHeight(p, lo, hi, 0.0, pi / 6.0, 0.0), std::invalid_argument);
}

TEST(HausnerRatio, TappedOverApparent) {
  EXPECT_DOUBLE_EQ(hausnerRatio(2500.0, 2000.0), 1.25);
  EXPECT_EQ(hausnerRatio(2500.0, 0.0), 0.0);
  // a bed of spheres compacted from height 5 to 4 at the same mass: H = 5/4
  const double mass = 1e-6, area = 1e-6;
  EXPECT_DOUBLE_EQ(hausnerRatio(mass / (area * 4e-4), mass / (area * 5e-4)), 1.25);
}

TEST(RestCriterion, KineticEnergyOverMgD50) {
  ParticleStore p;
  const double r = 20e-6, rho = 4000.0, g = 9.81, d50 = 37e-6;
  p.add(Vec3::Zero(), Vec3(3e-3, 0.0, -4e-3), r, rho, 0, Vec3(0.0, 100.0, 0.0));  // |v| = 5 mm/s
  p.add(Vec3(1e-4, 0.0, 0.0), Vec3::Zero(), r, rho, 0);                          // at rest
  const double m = rho * 4.0 / 3.0 * pi * r * r * r, inertia = 0.4 * m * r * r;
  const double e = 0.5 * m * 25e-6 + 0.5 * inertia * 1e4;
  EXPECT_NEAR(kineticEnergy(p), e, 1e-12 * e);
  EXPECT_NEAR(kineticEnergyRatio(p, g, d50), e / (2.0 * m * g * d50), 1e-12);
  EXPECT_EQ(kineticEnergyRatio(ParticleStore(), g, d50), 0.0);
}

}  // namespace
}  // namespace dpm
