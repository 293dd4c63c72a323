// The drum's free surface (Analysis/Drum/DrumSurface.h) on synthetic beds: a lattice bed with a
// plane surface at a known angle gives that angle back, a level bed gives 0 also with a particle
// thrown above it, the fit leaves the walls out, and the line fit is exact on exact points.
#include <gtest/gtest.h>

#include <cmath>

#include "Analysis/Drum/DrumSurface.h"

namespace {

using namespace dpm;

constexpr double R = 0.6e-3, r = 20e-6, d = 2 * r, width = 4 * d;

// A simple cubic lattice (spacing d, solid fraction pi/6) inside the drum (axis y through the
// origin) below the plane z = z0 + tan(angle) x.
ParticleStore latticeBed(double angleDeg, double z0) {
  ParticleStore p;
  const double slope = std::tan(angleDeg * M_PI / 180.0);
  for (double x = -R + r; x < R; x += d)
    for (double z = -R + r; z < R; z += d)
      for (int j = 0; j < 4; ++j)
        if (std::hypot(x, z) < R - r && z + r <= z0 + slope * x) p.add(Vec3(x, (j + 0.5) * d, z), Vec3::Zero(), r, 4430, 0);
  return p;
}

PeriodicBox slice() {
  PeriodicBox b;
  b.setPeriodic(1, 0.0, width);
  return b;
}

DrumSurfaceSettings settings() {
  DrumSurfaceSettings s;
  s.cgWidth = d;
  s.spacing = 0.5 * d;
  return s;
}

TEST(DrumSurface, LineFitIsExactOnExactPoints) {
  const auto [a, b] = fitLine({-1.0, 0.0, 2.0, 3.0}, {2.5, 0.5, -3.5, -5.5});
  EXPECT_NEAR(a, 0.5, 1e-14);
  EXPECT_NEAR(b, -2.0, 1e-14);
  EXPECT_THROW(fitLine({1.0, 1.0}, {0.0, 1.0}), std::invalid_argument);
}

TEST(DrumSurface, TiltedLatticeBedGivesItsAngle) {
  for (double angle : {-35.0, 20.0, 30.0}) {
    const DrumSurface s = measureDrumSurface(latticeBed(angle, 0.0), slice(), 0.0, 0.0, R, 0.0, width, settings());
    ASSERT_TRUE(s.valid) << angle;
    EXPECT_NEAR(s.angleDeg, angle, 1.5) << angle;
    EXPECT_NEAR(s.bulkVolumeFraction, M_PI / 6, 0.06);
    // the fit covers the middle 60 % of the surface's extent, away from the walls
    const double extent = s.x.back() - s.x.front();
    EXPECT_NEAR(s.xFitHi - s.xFitLo, 0.6 * extent, 1e-12);
    EXPECT_GT(extent, 1.2 * R * std::cos(angle * M_PI / 180.0));
    EXPECT_GE(s.fitPoints, 10u);
  }
}

TEST(DrumSurface, ParticleThrownAboveALevelBedIsNotTheSurface) {
  ParticleStore p = latticeBed(0.0, -0.2e-3);
  const DrumSurface level = measureDrumSurface(p, slice(), 0.0, 0.0, R, 0.0, width, settings());
  p.add(Vec3(0.05e-3, 0.5 * d, 0.1e-3), Vec3::Zero(), r, 4430, 0);  // 0.3 mm above the middle
  const DrumSurface s = measureDrumSurface(p, slice(), 0.0, 0.0, R, 0.0, width, settings());
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.angleDeg, 0.0, 0.5);
  EXPECT_NEAR(s.angleDeg, level.angleDeg, 1e-9);
  // the surface lies within a particle radius of the lattice's top (its half-volume contour)
  EXPECT_NEAR(s.intercept, -0.2e-3 - r, r);
}

TEST(DrumSurface, EmptyDrumHasNoSurface) {
  const DrumSurface s = measureDrumSurface(ParticleStore(), slice(), 0.0, 0.0, R, 0.0, width, settings());
  EXPECT_FALSE(s.valid);
  EXPECT_TRUE(s.x.empty());
}

}  // namespace
