// The vector pair pass of the linear laws (Kernel/LinearPairPass.h) gives the same bits as the
// scalar pass, for every combination of the paper's models (f_max per pair and per species), with
// the springs dropped or frozen in the adhesion range: on a random dense packing with two species,
// periodic images, pairs crossing blocks, pairs in the adhesion range only, pairs out of reach
// with a spring to release, and springs at and beyond the Coulomb limit; and step by step through
// pairs that separate into the adhesion range, stay there, touch again and leave it.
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
    table.setAdhesionReferenceRadius(5e-6);  // the per-species f_max, about that of the mean pair
    nl.setSkin(4e-6);
    nl.build(p, box, 1e-6);
  }
};

template <class Law, DashpotVelocity Dashpots = DashpotVelocity::halfStep>
PairPassState<Law> runPass(const Packing& k, VectorPath path, int threads, unsigned seed,
                           AdhesionRangeSprings rangeSprings) {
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
  addPairForces<Law, Dashpots>(s.p, k.nl, s.history, k.table, k.box, 1e-8, rangeSprings, s.d, s.tally, s.scratch,
                               pool);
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
template <class S, class R, class A>
using Linear = ContactLaw<LinearViscoelastic, S, R, A>;
using LinearLaws = ::testing::Types<
    Linear<NoSliding, NoRolling, NoCohesion>, Linear<NoSliding, NoRolling, ReversibleAdhesion>,
    Linear<SlidingFriction, NoRolling, NoCohesion>, Linear<NoSliding, RollingFriction, NoCohesion>,
    Linear<SlidingFriction, RollingFriction, NoCohesion>, Linear<SlidingFriction, NoRolling, ReversibleAdhesion>,
    Linear<NoSliding, RollingFriction, ReversibleAdhesion>, Linear<SlidingFriction, RollingFriction, ReversibleAdhesion>,
    Linear<NoSliding, NoRolling, ReversibleAdhesionPerSpecies>,
    Linear<SlidingFriction, NoRolling, ReversibleAdhesionPerSpecies>,
    Linear<NoSliding, RollingFriction, ReversibleAdhesionPerSpecies>,
    Linear<SlidingFriction, RollingFriction, ReversibleAdhesionPerSpecies>>;
TYPED_TEST_SUITE(LinearPairPass, LinearLaws);

constexpr AdhesionRangeSprings bothConventions[] = {AdhesionRangeSprings::drop, AdhesionRangeSprings::freeze};
const char* nameOf(AdhesionRangeSprings s) { return s == AdhesionRangeSprings::freeze ? "freeze" : "drop"; }

TYPED_TEST(LinearPairPass, VectorPathGivesTheBitsOfTheScalarPass) {
  using Law = TypeParam;
  static_assert(linearFamily<Law>);
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Packing k(seed);
    ASSERT_GT(k.nl.crossingPairs(), 0u);
    for (const AdhesionRangeSprings springs : bothConventions) {
      const auto scalar = runPass<Law>(k, VectorPath::scalar, 1, seed, springs);
      const auto vector = runPass<Law>(k, VectorPath::avx2, 1, seed, springs);
      const auto vector2 = runPass<Law>(k, VectorPath::avx2, 2, seed, springs);
      expectSameBits(scalar, vector);
      expectSameBits(scalar, vector2);
      // the scene has every case: contacts, yields, adhesion range only, releases
      EXPECT_GT(scalar.tally.maxOverlapRatio, 0.0);
      if constexpr (Law::hasHistory) {  // the springs come from the seed: another seed, other springs
        EXPECT_FALSE(sameBits(scalar.history, runPass<Law>(k, VectorPath::scalar, 1, seed + 7, springs).history));
      }
      if (::testing::Test::HasFailure()) FAIL() << "seed " << seed << ", " << nameOf(springs);
    }
    // the conventions differ exactly where there are springs in the adhesion range
    const auto dropped = runPass<Law>(k, VectorPath::scalar, 1, seed, AdhesionRangeSprings::drop);
    const auto frozen = runPass<Law>(k, VectorPath::scalar, 1, seed, AdhesionRangeSprings::freeze);
    EXPECT_EQ(sameBits(dropped.history, frozen.history), !(Law::hasRange && Law::hasHistory));
    EXPECT_EQ(sameBits(dropped.d.total, frozen.d.total), !(Law::hasRange && Law::hasHistory));
    EXPECT_TRUE(sameBits(dropped.p.force, frozen.p.force));  // the springs in the range give no force either way
  }
}

TYPED_TEST(LinearPairPass, VectorPathGivesTheBitsOfTheScalarPassWithPredictedDashpots) {
  using Law = TypeParam;
  constexpr DashpotVelocity predicted = DashpotVelocity::predicted;
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const Packing k(seed);
    for (const AdhesionRangeSprings springs : bothConventions) {
      const auto scalar = runPass<Law, predicted>(k, VectorPath::scalar, 1, seed, springs);
      const auto vector = runPass<Law, predicted>(k, VectorPath::avx2, 1, seed, springs);
      const auto vector2 = runPass<Law, predicted>(k, VectorPath::avx2, 2, seed, springs);
      expectSameBits(scalar, vector);
      expectSameBits(scalar, vector2);
      // the dashpots do see the predicted velocities (on both paths: they agree)
      const auto halfStep = runPass<Law>(k, VectorPath::scalar, 1, seed, springs);
      EXPECT_FALSE(sameBits(scalar.p.dampingForce, halfStep.p.dampingForce));
      EXPECT_TRUE(sameBits(scalar.p.dampingForce, vector.p.dampingForce));
      if constexpr (Law::sliding || Law::rolling) {
        EXPECT_FALSE(sameBits(scalar.p.torque, halfStep.p.torque));
      }
      if (::testing::Test::HasFailure()) FAIL() << "seed " << seed << ", " << nameOf(springs);
    }
  }
}

// The packing has every case the pass distinguishes, in numbers.
TEST(LinearPairPassScene, HasContactsAdhesionRangeOnlyAndPairsOutOfReach) {
  const Packing k(1);
  std::size_t contacts = 0, adhesionOnly = 0, adhesionOnlyPerSpecies = 0, outOfReach = 0;
  for (std::size_t i = 0; i + 1 < k.nl.start.size(); ++i)
    for (std::uint32_t q = k.nl.start[i]; q < k.nl.start[i + 1]; ++q) {
      const std::uint32_t j = k.nl.partner[q];
      const double d = (k.p.position[i] - k.p.position[j] - k.box.shift(k.nl.image[q])).norm();
      const double sumR = k.p.radius[i] + k.p.radius[j], reff = k.p.radius[i] * k.p.radius[j] / sumR;
      const PairParameters& pp = k.table.pair(k.p.species[i], k.p.species[j]);
      const double range = ReversibleAdhesion::range(pp, reff), rangePerSpecies = ReversibleAdhesionPerSpecies::range(pp, reff);
      if (d < sumR) ++contacts;
      else if (d < sumR + range) ++adhesionOnly;
      else ++outOfReach;
      if (d >= sumR && d < sumR + rangePerSpecies) ++adhesionOnlyPerSpecies;
    }
  EXPECT_GT(contacts, 1000u);
  EXPECT_GT(adhesionOnly, 20u);
  EXPECT_GT(adhesionOnlyPerSpecies, 20u);
  EXPECT_GT(outOfReach, 1000u);
}

// Ten isolated pairs, each stepping through the same schedule of overlaps (shifted by its index, so
// that the lanes of a group are in different states): touching while they slide and roll, then in
// the adhesion range without overlap, touching again, out of reach, touching again.
struct SeparatingPairs {
  static constexpr int pairs = 10, steps = 30;
  SpeciesTable table;
  PeriodicBox box;
  NeighbourList nl;
  ParticleStore p;
  Vec3 normal = Vec3(1.0, 0.3, -0.2).normalized();

  SeparatingPairs() {
    table.add(test::makeSpecies(5e-6, 0.5, 9e-12, 0.5, 0.1, 4e-3));
    table.setAdhesionReferenceRadius(5e-6);
    for (int m = 0; m < pairs; ++m) {
      const double ri = 8e-6 + 0.5e-6 * m, rj = 13e-6 - 0.4e-6 * m;
      const Vec3 a(200e-6 * m, 0, 0), spin(2e3, -1e3 * m, 5e2);
      p.add(a, Vec3(0.01, 0.02 * m, 0), ri, 4430.0, 0, spin);
      p.add(a + normal * (ri + rj), Vec3(-0.01, 0, 0.03), rj, 4430.0, 0, -spin);
    }
    nl.setSkin(4e-6);
    nl.build(p, box, 2e-6);
  }
  // overlap of pair m at step t, as a multiple of its adhesion range (> 0: touching)
  static double overlapInRanges(int m, int t) {
    const int phase = (t + m) % steps;
    if (phase < 8) return 0.02 * (phase + 1);  // touching, deeper and deeper
    if (phase < 14) return -0.1 - 0.1 * (phase - 8);  // in the adhesion range without overlap
    if (phase < 20) return 0.05;                     // touching again
    if (phase < 23) return -1.5;                      // out of reach
    return 0.05;
  }
  template <class Law>
  double range(int m) const {
    const double ri = p.radius[2 * m], rj = p.radius[2 * m + 1];
    return Law::range(table.pair(0, 0), ri * rj / (ri + rj));
  }
  template <class Law>
  void place(ParticleStore& q, int t) const {
    for (int m = 0; m < pairs; ++m) {
      const double sumR = p.radius[2 * m] + p.radius[2 * m + 1];
      q.position[2 * m + 1] = q.position[2 * m] + normal * (sumR - overlapInRanges(m, t) * range<Law>(m));
      q.force[2 * m].setZero(), q.force[2 * m + 1].setZero();
      q.torque[2 * m].setZero(), q.torque[2 * m + 1].setZero();
    }
  }
};

template <class Law>
void separateAndTouchAgain(AdhesionRangeSprings springs) {
  const SeparatingPairs k;
  ASSERT_EQ(k.nl.pairs(), std::size_t(SeparatingPairs::pairs));
  PairPassState<Law> scalar, vector;
  for (auto* s : {&scalar, &vector}) {
    s->p = k.p;
    s->d.resize(k.p.size());
    s->history.resize(k.nl.pairs());
  }
  ThreadPool pool(1);
  const bool freeze = springs == AdhesionRangeSprings::freeze;
  int frozenSteps = 0, releases = 0, kept = 0;
  for (int t = 0; t < SeparatingPairs::steps + 5; ++t) {
    const std::vector<typename Law::History> before = scalar.history;
    const std::vector<double> dissipatedBefore = scalar.d.total;
    for (auto [s, path] : {std::pair{&scalar, VectorPath::scalar}, std::pair{&vector, VectorPath::avx2}}) {
      k.place<Law>(s->p, t);
      const Vec3 zero = Vec3::Zero();
      s->scratch.shares.assign(k.nl.crossingPairs(), PartnerShare{zero, zero, zero, zero, zero});
      setVectorPath(path);
      addPairForces<Law>(s->p, k.nl, s->history, k.table, k.box, 1e-8, springs, s->d, s->tally, s->scratch, pool);
    }
    setVectorPath(VectorPath::avx2);
    expectSameBits(scalar, vector);
    if (::testing::Test::HasFailure()) return (void)(ADD_FAILURE() << "step " << t);
    for (int m = 0; m < SeparatingPairs::pairs; ++m) {
      const double overlap = SeparatingPairs::overlapInRanges(m, t);
      const auto& h = scalar.history[std::size_t(m)];
      const std::size_t i = std::size_t(2 * m);
      const PairParameters& pp = k.table.pair(0, 0);
      const double stored = Law::TangentialModel::energy(pp, before[std::size_t(m)].tangential) +
                            Law::RollingModel::energy(pp, before[std::size_t(m)].rolling);
      if (overlap > 0.0) {  // friction: torques at the contact
        EXPECT_GT(scalar.p.torque[i].norm(), 0.0) << m << " " << t;
      } else {
        EXPECT_EQ(scalar.p.torque[i].norm(), 0.0);  // no friction, in range or beyond
        EXPECT_NEAR(scalar.p.force[i].cross(k.normal).norm(), 0.0, 1e-12 * scalar.p.force[i].norm());
        const bool inRange = overlap > -1.0, keeps = freeze && inRange;
        if (keeps) {  // frozen: the springs as they were, nothing dissipated
          EXPECT_EQ(std::memcmp(&h, &before[std::size_t(m)], sizeof h), 0) << m << " " << t;
          EXPECT_EQ(scalar.d.total[i], dissipatedBefore[i]);
          frozenSteps += stored > 0.0;
        } else {  // released: their energy dissipated
          EXPECT_TRUE(h.isZero());
          EXPECT_NEAR(scalar.d.total[i] - dissipatedBefore[i], stored, 1e-13 * stored + 1e-300);
          releases += stored > 0.0;
        }
      }
      // touching again after the range: the frozen springs act from where they were
      if (overlap > 0.0 && SeparatingPairs::overlapInRanges(m, t - 1) < 0.0 &&
          SeparatingPairs::overlapInRanges(m, t - 1) > -1.0)
        kept += !before[std::size_t(m)].isZero();
    }
  }
  EXPECT_GT(releases, 5);  // springs released: on leaving the range (freeze), on entering it (drop)
  if (freeze) {
    EXPECT_GT(frozenSteps, 20);
    EXPECT_GT(kept, 5);
  } else {
    EXPECT_EQ(frozenSteps + kept, 0);
  }
}

TEST(LinearPairPassSequence, PairsSeparateIntoTheAdhesionRangeStayAndTouchAgain) {
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  const VectorPath before = vectorPath();
  for (const AdhesionRangeSprings springs : bothConventions) {
    separateAndTouchAgain<Linear<SlidingFriction, RollingFriction, ReversibleAdhesion>>(springs);
    separateAndTouchAgain<Linear<SlidingFriction, NoRolling, ReversibleAdhesionPerSpecies>>(springs);
    separateAndTouchAgain<Linear<NoSliding, RollingFriction, ReversibleAdhesion>>(springs);
    if (::testing::Test::HasFailure()) FAIL() << nameOf(springs);
  }
  setVectorPath(before);
}

}  // namespace
