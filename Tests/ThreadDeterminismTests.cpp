// The same scene with 1, 2 and 3 threads must end bit-identical (positions, velocities, spins,
// energy budget, largest overlap), with all effects on, particles crossing periodic boundaries,
// pairs crossing the blocks of the force pass and wall contacts in more than one chunk.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "Kernel/Simulation.h"
#include "Kernel/WallContacts.h"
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
  std::size_t blocks, crossingPairs;
  double maxOverlap;
};

Result runWith(int threads, const std::string& dashpots = "half-step") {
  FallingBed bed;
  const std::string out = "dpm-tests/threads" + std::to_string(threads) + dashpots;
  const std::string t = std::to_string(threads);
  const char* argv[] = {"FallingBed", "--out", out.c_str(), "--quiet", "--overwrite", "--time-max", "2e-3", "--threads",
                        t.c_str(), "--dashpot-velocity", dashpots.c_str()};
  EXPECT_TRUE(bed.configure(11, argv));
  bed.solve();
  const NeighbourList& nl = bed.neighbourList();
  return {bed.particles().position, bed.particles().velocity, bed.particles().angularVelocity, bed.energy(),
          nl.builds(), nl.blocks(), nl.crossingPairs(), bed.maxOverlapRatio()};
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

void expectIdentical(const Result& a, const Result& b) {
  EXPECT_TRUE(sameBits(a.x, b.x));
  EXPECT_TRUE(sameBits(a.v, b.v));
  EXPECT_TRUE(sameBits(a.w, b.w));
  EXPECT_EQ(a.e.dissipated, b.e.dissipated);
  EXPECT_EQ(a.e.dissipatedNormal, b.e.dissipatedNormal);
  EXPECT_EQ(a.e.dissipatedRolling, b.e.dissipatedRolling);
  EXPECT_EQ(a.e.elastic, b.e.elastic);
  EXPECT_EQ(a.e.wallWork, b.e.wallWork);
  EXPECT_EQ(a.maxOverlap, b.maxOverlap);
  EXPECT_EQ(a.builds, b.builds);
}

TEST(ThreadDeterminism, OneTwoAndThreeThreadsGiveIdenticalResults) {
  const Result one = runWith(1), two = runWith(2), three = runWith(3);
  ASSERT_EQ(one.x.size(), 1260u);
  EXPECT_GT(one.builds, 1u);  // the list was rebuilt, so histories were carried over
  EXPECT_GT(one.blocks, 2u);  // the parts the threads share out
  EXPECT_GT(one.crossingPairs, 100u);
  EXPECT_GT(one.x.size(), WallContacts<NoHistory<0>>::chunkSize);
  EXPECT_GT(one.e.dissipated, 0.0);
  EXPECT_GT(one.maxOverlap, 0.0);
  expectIdentical(one, two);
  expectIdentical(one, three);
}

TEST(ThreadDeterminism, PredictedDashpotsGiveIdenticalResultsForOneAndTwoThreads) {
  const Result one = runWith(1, "predicted"), two = runWith(2, "predicted");
  EXPECT_GT(one.builds, 1u);
  EXPECT_GT(one.crossingPairs, 100u);
  EXPECT_GT(one.e.dissipated, 0.0);
  expectIdentical(one, two);
  EXPECT_FALSE(sameBits(one.v, runWith(1).v));  // another run than the default's
}

}  // namespace
