// The neighbour list's parallel build gives the serial build's list, and its block index (which
// pairs cross into a later block, and who receives them) is complete and ordered.
#include <gtest/gtest.h>

#include <random>

#include "Kernel/NeighbourList.h"
#include "Kernel/ThreadPool.h"

namespace {

using namespace dpm;

ParticleStore randomCloud(std::size_t n, double side, std::uint32_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0.0, side), radius(6e-6, 20e-6);
  ParticleStore p;
  for (std::size_t i = 0; i < n; ++i) p.add(Vec3(u(random), u(random), u(random)), Vec3::Zero(), radius(random), 4430, 0);
  return p;
}

TEST(NeighbourListBlocks, ParallelBuildEqualsSerialBuild) {
  const double side = 0.6e-3;
  const ParticleStore p = randomCloud(5000, side, 3);
  PeriodicBox box;
  box.setPeriodic(0, 0.0, side);
  NeighbourList serial, parallel;
  for (NeighbourList* nl : {&serial, &parallel}) {
    nl->configure(true);
    nl->setSkin(4e-6);
  }
  ThreadPool pool(2);
  serial.build(p, box, 1e-6);
  parallel.build(p, box, 1e-6, nullptr, &pool);
  ASSERT_GT(serial.pairs(), 5000u);
  EXPECT_EQ(serial.start, parallel.start);
  EXPECT_EQ(serial.partner, parallel.partner);
  EXPECT_EQ(serial.image, parallel.image);
  EXPECT_EQ(serial.crossingTo, parallel.crossingTo);
}

TEST(NeighbourListBlocks, CrossingPairsAreIndexedOnceInOrder) {
  const double side = 0.5e-3;
  const ParticleStore p = randomCloud(3000, side, 5);
  PeriodicBox box;
  NeighbourList nl;
  nl.configure(false);
  nl.setSkin(4e-6);
  nl.build(p, box, 0.0);
  const std::size_t n = p.size(), b = nl.blockSize();
  ASSERT_EQ(b, NeighbourList::blockSizeFor(n));
  ASSERT_EQ(nl.blocks(), (n + b - 1) / b);
  ASSERT_GT(nl.blocks(), 2u);
  std::vector<std::vector<std::uint32_t>> received(n);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(nl.crossingBase[i], next);
    for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const bool crossing = k >= nl.crossingStart[i];
      EXPECT_EQ(crossing, nl.partner[k] / b != i / b) << "pair " << k;
      if (crossing) received[nl.partner[k]].push_back(next++);
    }
  }
  EXPECT_EQ(nl.crossingPairs(), next);
  EXPECT_GT(next, 100u);
  for (std::size_t j = 0; j < n; ++j) {
    const std::vector<std::uint32_t> listed(nl.crossingTo.begin() + nl.crossingToStart[j],
                                            nl.crossingTo.begin() + nl.crossingToStart[j + 1]);
    EXPECT_EQ(listed, received[j]) << "slot " << j;
  }
}

TEST(NeighbourListBlocks, BlockSizeGrowsWithTheParticleCountWithinItsBounds) {
  std::size_t last = 0;
  for (std::size_t n : {10, 1000, 10000, 17169, 100000, 1000000}) {
    const std::size_t b = NeighbourList::blockSizeFor(n);
    EXPECT_GE(b, 256u);
    EXPECT_LE(b, 4096u);
    EXPECT_GE(b, last);
    if (n >= 8192 && n <= 131072) {  // 16 to 32 blocks where the clamps do not bite
      EXPECT_GE((n + b - 1) / b, 16u) << n;
      EXPECT_LE((n + b - 1) / b, 32u) << n;
    }
    last = b;
  }
}

}  // namespace
