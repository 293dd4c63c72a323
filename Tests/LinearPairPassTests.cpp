// The vector pair pass of the linear laws (Kernel/LinearPairPass.h) gives the same bits as the
// scalar pass, for every combination of the paper's models, on a random dense packing with two
// species, periodic images, pairs crossing blocks, pairs in the adhesion range only, pairs out of
// reach with a spring to release, and springs at and beyond the Coulomb limit.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "Kernel/ForceLoop.h"
#include "Kernel/VectorPath.h"
#include "Species/AbsentSlots.h"
#include "TestScene.h"

namespace {

using namespace dpm;

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <class Law>
struct PairPassState {
  ParticleStore p;
  Dissipation d;
  std::vector<typename Law::History> history;
  PairPassScratch scratch;
  ForceTally tally;
};

struct Packing {
  SpeciesTable table;
  PeriodicBox box;
  NeighbourList nl;
  ParticleStore p;
  Dissipation d;

  explicit Packing(unsigned seed) {
    // two species: the pairs (0,0), (0,1), (1,1) have different constants
    table.add(test::makeSpecies(5e-6, 0.5, 9e-12, 0.5, 0.1, 4e-4));
    table.add(test::makeSpecies(4e-6, 0.3, 9e-12, 0.2, 0.3, 5e-2));  // a wide adhesion range
    const double L = 300e-6;
    box.setPeriodic(0, 0.0, L);
    box.setPeriodic(1, 0.0, L);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(-1.0, 1.0);
    for (int k = 0; k < 900; ++k) {
      const Vec3 x(L * u(rng), L * u(rng), 120e-6 * u(rng));
      p.add(x, Vec3(0.3 * s(rng), 0.3 * s(rng), 0.3 * s(rng)), 8e-6 + 6e-6 * u(rng), 4430.0,
            std::uint32_t(rng() % 2), Vec3(3e3 * s(rng), 3e3 * s(rng), 3e3 * s(rng)));
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.force[i] = Vec3(s(rng), s(rng), s(rng)) * 1e-9;
      p.torque[i] = Vec3(s(rng), s(rng), s(rng)) * 1e-14;
    }
    // predicted velocities (--dashpot-velocity predicted) near the half-step ones, as a step gives them
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.predictedVelocity.push_back(p.velocity[i] + 0.05 * Vec3(s(rng), s(rng), s(rng)));
      p.predictedAngularVelocity.push_back(p.angularVelocity[i] + 3e2 * Vec3(s(rng), s(rng), s(rng)));
    }
    d.resize(p.size());
    nl.setSkin(4e-6);
    nl.build(p, box, 1e-6);
  }
};

template <class Law, DashpotVelocity Dashpots = DashpotVelocity::halfStep>
PairPassState<Law> runPass(const Packing& k, VectorPath path, int threads, unsigned seed) {
  PairPassState<Law> s;
  s.p = k.p;
  s.d = k.d;
  if constexpr (Law::hasHistory) {
    // springs: none, small, or far beyond the Coulomb limit
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    s.history.resize(k.nl.pairs());
    for (auto& h : s.history) {
      const double scale = rng() % 3 == 0 ? 0.0 : (rng() % 2 ? 1e-9 : 1e-6);
      if constexpr (Law::sliding) h.tangential.spring = Vec3(u(rng), u(rng), u(rng)) * scale;
      if constexpr (Law::rolling) h.rolling.spring = Vec3(u(rng), u(rng), u(rng)) * scale;
    }
  }
  // the shares start zeroed: a law without torques leaves their torque parts unwritten
  const Vec3 zero = Vec3::Zero();
  s.scratch.shares.assign(k.nl.crossingPairs(), PartnerShare{zero, zero, zero, zero, zero});
  const VectorPath before = vectorPath();
  setVectorPath(path);
  ThreadPool pool(threads);
  addPairForces<Law, Dashpots>(s.p, k.nl, s.history, k.table, k.box, 1e-8, s.d, s.tally, s.scratch, pool);
  setVectorPath(before);
  return s;
}

template <class Law>
void expectSameBits(const PairPassState<Law>& a, const PairPassState<Law>& b) {
  EXPECT_TRUE(sameBits(a.p.force, b.p.force));
  EXPECT_TRUE(sameBits(a.p.nonConservativeForce, b.p.nonConservativeForce));
  EXPECT_TRUE(sameBits(a.p.dampingForce, b.p.dampingForce));
  EXPECT_TRUE(sameBits(a.p.torque, b.p.torque));
  EXPECT_TRUE(sameBits(a.p.rollingTorque, b.p.rollingTorque));
  EXPECT_TRUE(sameBits(a.d.total, b.d.total));
  EXPECT_TRUE(sameBits(a.d.rolling, b.d.rolling));
  if constexpr (Law::hasHistory) {
    EXPECT_TRUE(sameBits(a.history, b.history));
  }
  ASSERT_EQ(a.scratch.shares.size(), b.scratch.shares.size());
  EXPECT_EQ(std::memcmp(a.scratch.shares.data(), b.scratch.shares.data(),
                        a.scratch.shares.size() * sizeof(PartnerShare)),
            0);
  EXPECT_EQ(a.tally.maxOverlapRatio, b.tally.maxOverlapRatio);
  EXPECT_EQ(a.tally.maxOverlapI, b.tally.maxOverlapI);
  EXPECT_EQ(a.tally.maxOverlapJ, b.tally.maxOverlapJ);
}

template <class Law>
class LinearPairPass : public ::testing::Test {};
using LinearLaws = ::testing::Types<
    ContactLaw<LinearViscoelastic>, ContactLaw<LinearViscoelastic, NoSliding, NoRolling, ReversibleAdhesion>,
    ContactLaw<LinearViscoelastic, SlidingFriction>, ContactLaw<LinearViscoelastic, NoSliding, RollingFriction>,
    ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction>,
    ContactLaw<LinearViscoelastic, SlidingFriction, NoRolling, ReversibleAdhesion>,
    ContactLaw<LinearViscoelastic, NoSliding, RollingFriction, ReversibleAdhesion>,
    ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction, ReversibleAdhesion>>;
TYPED_TEST_SUITE(LinearPairPass, LinearLaws);

TYPED_TEST(LinearPairPass, VectorPathGivesTheBitsOfTheScalarPass) {
  using Law = TypeParam;
  static_assert(linearFamily<Law>);
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Packing k(seed);
    ASSERT_GT(k.nl.crossingPairs(), 0u);
    const auto scalar = runPass<Law>(k, VectorPath::scalar, 1, seed);
    const auto vector = runPass<Law>(k, VectorPath::avx2, 1, seed);
    const auto vector2 = runPass<Law>(k, VectorPath::avx2, 2, seed);
    expectSameBits(scalar, vector);
    expectSameBits(scalar, vector2);
    // the scene has every case: contacts, yields, adhesion range only, releases
    EXPECT_GT(scalar.tally.maxOverlapRatio, 0.0);
    if constexpr (Law::hasHistory) {  // the springs come from the seed: another seed, other springs
      EXPECT_FALSE(sameBits(scalar.history, runPass<Law>(k, VectorPath::scalar, 1, seed + 7).history));
    }
    if (::testing::Test::HasFailure()) FAIL() << "seed " << seed;
  }
}

TYPED_TEST(LinearPairPass, VectorPathGivesTheBitsOfTheScalarPassWithPredictedDashpots) {
  using Law = TypeParam;
  constexpr DashpotVelocity predicted = DashpotVelocity::predicted;
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const Packing k(seed);
    const auto scalar = runPass<Law, predicted>(k, VectorPath::scalar, 1, seed);
    const auto vector = runPass<Law, predicted>(k, VectorPath::avx2, 1, seed);
    const auto vector2 = runPass<Law, predicted>(k, VectorPath::avx2, 2, seed);
    expectSameBits(scalar, vector);
    expectSameBits(scalar, vector2);
    // the dashpots do see the predicted velocities (on both paths: they agree)
    const auto halfStep = runPass<Law>(k, VectorPath::scalar, 1, seed);
    EXPECT_FALSE(sameBits(scalar.p.dampingForce, halfStep.p.dampingForce));
    EXPECT_TRUE(sameBits(scalar.p.dampingForce, vector.p.dampingForce));
    if constexpr (Law::sliding || Law::rolling) {
      EXPECT_FALSE(sameBits(scalar.p.torque, halfStep.p.torque));
    }
    if (::testing::Test::HasFailure()) FAIL() << "seed " << seed;
  }
}

// The packing has every case the pass distinguishes, in numbers.
TEST(LinearPairPassScene, HasContactsAdhesionRangeOnlyAndPairsOutOfReach) {
  const Packing k(1);
  std::size_t contacts = 0, adhesionOnly = 0, outOfReach = 0;
  for (std::size_t i = 0; i + 1 < k.nl.start.size(); ++i)
    for (std::uint32_t q = k.nl.start[i]; q < k.nl.start[i + 1]; ++q) {
      const std::uint32_t j = k.nl.partner[q];
      const double d = (k.p.position[i] - k.p.position[j] - k.box.shift(k.nl.image[q])).norm();
      const double sumR = k.p.radius[i] + k.p.radius[j], reff = k.p.radius[i] * k.p.radius[j] / sumR;
      const double range = ReversibleAdhesion::range(k.table.pair(k.p.species[i], k.p.species[j]), reff);
      if (d < sumR) ++contacts;
      else if (d < sumR + range) ++adhesionOnly;
      else ++outOfReach;
    }
  EXPECT_GT(contacts, 1000u);
  EXPECT_GT(adhesionOnly, 20u);
  EXPECT_GT(outOfReach, 1000u);
}

}  // namespace
