// The same scene with 1 and 2 threads must end bit-identical (positions, velocities, spins,
// energy budget), with all effects on and particles crossing periodic boundaries.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "Kernel/Simulation.h"
#include "Walls/PlaneWall.h"

namespace {

using namespace dpm;

class FallingBed : public Simulation {
 public:
  FallingBed() : Simulation("FallingBed") {}

 protected:
  void setupInitialConditions() override {
    SpeciesParameters s;
    s.slidingFriction = 0.5;
    s.rollingFriction = 0.1;
    s.surfaceEnergy = 4e-4;
    species().add(s);
    periodicBox().setPeriodic(0, 0.0, 0.6e-3);
    periodicBox().setPeriodic(1, 0.0, 0.4e-3);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    std::uniform_real_distribution<double> radius(6e-6, 20e-6), jitter(-1.0, 1.0);
    const double spacing = 42e-6;
    for (int k = 0; k < 10; ++k)
      for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 14; ++i) {
          const Vec3 x((i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.6) * spacing);
          const Vec3 v(0.05 * jitter(random()), 0.05 * jitter(random()), -0.05);
          particles().add(x, v, radius(random()), s.density, 0);
        }
  }
};

struct Result {
  std::vector<Vec3> x, v, w;
  EnergyBudget e;
  std::uint64_t builds;
};

Result runWith(int threads) {
  FallingBed bed;
  const std::string out = "dpm-tests/threads" + std::to_string(threads);
  const std::string t = std::to_string(threads);
  const char* argv[] = {"FallingBed", "--out", out.c_str(), "--quiet", "--time-max", "2e-3", "--threads", t.c_str()};
  EXPECT_TRUE(bed.configure(8, argv));
  bed.solve();
  return {bed.particles().position, bed.particles().velocity, bed.particles().angularVelocity, bed.energy(),
          bed.neighbourList().builds()};
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(ThreadDeterminism, OneAndTwoThreadsGiveIdenticalResults) {
  const Result one = runWith(1), two = runWith(2);
  ASSERT_EQ(one.x.size(), 1260u);
  EXPECT_GT(one.builds, 1u);  // the list was rebuilt, so histories were carried over
  EXPECT_TRUE(sameBits(one.x, two.x));
  EXPECT_TRUE(sameBits(one.v, two.v));
  EXPECT_TRUE(sameBits(one.w, two.w));
  EXPECT_EQ(one.e.dissipated, two.e.dissipated);
  EXPECT_EQ(one.e.elastic, two.e.elastic);
  EXPECT_GT(one.e.dissipated, 0.0);
}

}  // namespace
