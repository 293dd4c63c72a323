// The solid fraction of a horizontal slab of a bed: spheres cut by two planes against the closed
// forms of a sphere and its caps, and a simple cubic lattice (pi / 6).
#include <gtest/gtest.h>

#include <cmath>

#include "Analysis/Spreading/SlabSolidFraction.h"

namespace dpm {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(SlabSolidFraction, SphereAndCapsMatchClosedForms) {
  const double R = 20e-6, z = 50e-6;
  EXPECT_NEAR(sphereSlabVolume(R, z, 0.0, 1.0), 4.0 / 3.0 * pi * R * R * R, 1e-12 * R * R * R);
  EXPECT_NEAR(sphereSlabVolume(R, z, z, 1.0), 2.0 / 3.0 * pi * R * R * R, 1e-12 * R * R * R);
  const double h = 0.3 * R;  // a cap of height h: pi h^2 (3 R - h) / 3
  EXPECT_NEAR(sphereSlabVolume(R, z, z + R - h, 1.0), pi * h * h * (3.0 * R - h) / 3.0, 1e-12 * R * R * R);
  EXPECT_NEAR(sphereSlabVolume(R, z, -1.0, z - R + h), pi * h * h * (3.0 * R - h) / 3.0, 1e-12 * R * R * R);
  EXPECT_EQ(sphereSlabVolume(R, z, z + R, 1.0), 0.0);    // above the sphere
  EXPECT_EQ(sphereSlabVolume(R, z, 0.0, z - R), 0.0);    // below it
  EXPECT_EQ(sphereSlabVolume(R, z, z + 1e-6, z), 0.0);   // an empty slab
  // two slabs that meet hold the sphere's volume between their outer planes
  const double a = sphereSlabVolume(R, z, z - 0.7 * R, z + 0.2 * R), b = sphereSlabVolume(R, z, z + 0.2 * R, 1.0);
  EXPECT_NEAR(a + b, sphereSlabVolume(R, z, z - 0.7 * R, 1.0), 1e-12 * R * R * R);
}

TEST(SlabSolidFraction, SimpleCubicLatticeGivesPiOverSix) {
  // spheres of diameter a on a cubic lattice of spacing a: any slab whose height is a whole number
  // of spacings, over whole cells in x, has the solid fraction pi / 6 whatever its offset
  const double a = 40e-6, width = 10 * a;
  ParticleStore p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 8; ++k) p.add(Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a), Vec3::Zero(), 0.5 * a, 4430.0, 0);
  for (const double offset : {0.0, 0.25 * a, 1.6 * a}) {
    const LayerVolume slab{2.0 * a, 12.0 * a, width, 3.0 * a, offset};
    const SlabSolidFraction s = SlabSolidFraction::measure(p, slab);
    EXPECT_NEAR(s.solidFraction, pi / 6.0, 1e-12) << "offset " << offset;
    EXPECT_DOUBLE_EQ(s.slabVolume, 10.0 * a * width * 3.0 * a);
  }
  // a slab above the lattice holds nothing
  EXPECT_EQ(SlabSolidFraction::measure(p, LayerVolume{0.0, 20 * a, width, a, 8.0 * a}).solidFraction, 0.0);
}

}  // namespace
}  // namespace dpm
