// The kick sweeps (Kernel/KickSweep.h): the vector path and the scalar path give the same bits as
// the per-particle Eigen code they replace, on random arrays and in a whole run.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "Kernel/KickSweep.h"
#include "Kernel/VectorPath.h"
#include "TestScene.h"

namespace {

using namespace dpm;

// The per-particle code of the kicks before the sweeps (Simulation::kick, resetForces), verbatim.
void referenceKick(ParticleStore& p, Dissipation& d, std::size_t i, double halfStep) {
  const Vec3 v0 = p.velocity[i], w0 = p.angularVelocity[i];
  p.velocity[i] += (halfStep * p.inverseMass[i]) * p.force[i];
  p.angularVelocity[i] += (halfStep * p.inverseInertia[i]) * p.torque[i];
  const Vec3 vSum = v0 + p.velocity[i], wSum = w0 + p.angularVelocity[i];
  d.total[i] -= 0.5 * halfStep * (p.nonConservativeForce[i].dot(vSum) + p.torque[i].dot(wSum));
  d.normal[i] -= 0.5 * halfStep * p.dampingForce[i].dot(vSum);
  d.rolling[i] -= 0.5 * halfStep * p.rollingTorque[i].dot(wSum);
}
// With predicted velocities (when the store has them): v(t + dt/2) + dt/2 F/m, as the kick adds it.
void referenceFirst(ParticleStore& p, Dissipation& d, std::size_t first, std::size_t last, double dt, const Vec3& g) {
  for (std::size_t i = first; i < last; ++i) {
    referenceKick(p, d, i, 0.5 * dt);
    if (!p.predictedVelocity.empty()) {
      p.predictedVelocity[i] = p.velocity[i];
      p.predictedVelocity[i] += (0.5 * dt * p.inverseMass[i]) * p.force[i];
    }
    if (!p.predictedAngularVelocity.empty()) {
      p.predictedAngularVelocity[i] = p.angularVelocity[i];
      p.predictedAngularVelocity[i] += (0.5 * dt * p.inverseInertia[i]) * p.torque[i];
    }
    p.position[i] += dt * p.velocity[i];
    p.force[i] = p.mass[i] * g;
    p.nonConservativeForce[i].setZero();
    p.dampingForce[i].setZero();
    p.torque[i].setZero();
    p.rollingTorque[i].setZero();
  }
}
void referenceSecond(ParticleStore& p, Dissipation& d, const NeighbourList& nl, const PairPassScratch& s, bool torques,
                     std::size_t first, std::size_t last, double dt) {
  for (std::size_t i = first; i < last; ++i) {
    addCrossingShares(p, nl, s, i, torques);
    referenceKick(p, d, i, 0.5 * dt);
  }
}

// Random state for n slots: values over many magnitudes, signs, exact zeros; random crossing shares.
struct State {
  ParticleStore p;
  Dissipation d;
  NeighbourList nl;
  PairPassScratch scratch;

  explicit State(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-12.0, 3.0);
    auto value = [&] { return rng() % 17 == 0 ? 0.0 : u(rng) * std::pow(10.0, e(rng)); };
    auto vec = [&] { return Vec3(value(), value(), value()); };
    for (std::size_t i = 0; i < n; ++i) {
      p.add(vec(), vec(), 1e-5 * (1.0 + std::abs(u(rng))), 4430.0, 0, vec());
      p.force[i] = vec(), p.torque[i] = vec(), p.nonConservativeForce[i] = vec(), p.dampingForce[i] = vec();
      p.rollingTorque[i] = vec();
    }
    d.resize(n);
    for (std::size_t i = 0; i < n; ++i) d.total[i] = value(), d.normal[i] = value(), d.rolling[i] = value();
    nl.crossingToStart.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t shares = rng() % 3 == 0 ? std::uint32_t(rng() % 4) : 0;
      nl.crossingToStart[i + 1] = nl.crossingToStart[i] + shares;
      if (shares > 0) nl.crossingReceivers.push_back(std::uint32_t(i));
    }
    const std::uint32_t total = nl.crossingToStart[n];
    for (std::uint32_t r = 0; r < total; ++r) nl.crossingTo.push_back(std::uint32_t(rng() % total));
    scratch.shares.resize(total);
    for (auto& s : scratch.shares) s = {vec(), vec(), vec(), vec(), vec()};
  }
};

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
void expectSameBits(const State& a, const State& b, const char* what) {
  EXPECT_TRUE(sameBits(a.p.position, b.p.position)) << what;
  EXPECT_TRUE(sameBits(a.p.velocity, b.p.velocity)) << what;
  EXPECT_TRUE(sameBits(a.p.angularVelocity, b.p.angularVelocity)) << what;
  EXPECT_TRUE(sameBits(a.p.force, b.p.force)) << what;
  EXPECT_TRUE(sameBits(a.p.torque, b.p.torque)) << what;
  EXPECT_TRUE(sameBits(a.p.nonConservativeForce, b.p.nonConservativeForce)) << what;
  EXPECT_TRUE(sameBits(a.p.dampingForce, b.p.dampingForce)) << what;
  EXPECT_TRUE(sameBits(a.p.rollingTorque, b.p.rollingTorque)) << what;
  EXPECT_TRUE(sameBits(a.d.total, b.d.total)) << what;
  EXPECT_TRUE(sameBits(a.d.normal, b.d.normal)) << what;
  EXPECT_TRUE(sameBits(a.d.rolling, b.d.rolling)) << what;
  EXPECT_TRUE(sameBits(a.p.predictedVelocity, b.p.predictedVelocity)) << what;
  EXPECT_TRUE(sameBits(a.p.predictedAngularVelocity, b.p.predictedAngularVelocity)) << what;
}

// Runs both sweeps on `path` over ranges of every alignment and length (the vector path's
// remainders included) and compares with the reference code, bit for bit. predict: 0 without
// predicted velocities, 1 with predicted velocities, 2 with predicted velocities and spins (their
// arrays start with other values, which the first sweep must overwrite in its range).
void checkPath(VectorPath path, int predict = 0) {
  const VectorPath before = vectorPath();
  setVectorPath(path);
  const double dt = 2.4e-7;
  const Vec3 g(0.3, -1.7, -9.80665);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    State start(259, seed);
    const State startAgain(259, seed + 10);
    if (predict > 0) start.p.predictedVelocity.assign(259, Vec3(1.0, -2.0, 3.0));
    if (predict > 1) start.p.predictedAngularVelocity.assign(259, Vec3(-4.0, 5.0, 6.0));
    for (std::size_t first : {0, 1, 2, 3, 5})
      for (std::size_t last : {std::size_t(first), first + 1, first + 3, first + 4, first + 7, std::size_t(259)})
        for (bool torques : {false, true}) {
          State sweep = start, reference = start;
          firstHalfSweep(KickArrays(sweep.p, sweep.d), first, last, dt, g);
          referenceFirst(reference.p, reference.d, first, last, dt, g);
          expectSameBits(sweep, reference, "first half");
          // the second sweep on fresh forces (the first one reset them)
          State again = startAgain, referenceAgain = startAgain;
          secondHalfSweep(KickArrays(again.p, again.d), again.p, again.nl, again.scratch, torques, first, last, dt);
          referenceSecond(referenceAgain.p, referenceAgain.d, referenceAgain.nl, referenceAgain.scratch, torques,
                          first, last, dt);
          expectSameBits(again, referenceAgain, "second half");
          if (::testing::Test::HasFailure()) {
            setVectorPath(before);
            FAIL() << "first slot " << first << ", last " << last << ", seed " << seed << ", torques " << torques
                   << ", predict " << predict;
          }
        }
  }
  setVectorPath(before);
}

TEST(KickSweep, ScalarPathGivesTheBitsOfThePerParticleCode) { checkPath(VectorPath::scalar); }

TEST(KickSweep, VectorPathGivesTheBitsOfThePerParticleCode) {
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  EXPECT_EQ(vectorPath(), std::getenv("DPM_VECTOR") ? vectorPath() : VectorPath::avx2);  // chosen by default
  checkPath(VectorPath::avx2);
}

TEST(KickSweep, PredictedVelocitiesOnBothPathsAreTheBitsOfThePerParticleCode) {
  for (int predict : {1, 2}) {
    checkPath(VectorPath::scalar, predict);
    if (vectorPathAvailable(VectorPath::avx2)) checkPath(VectorPath::avx2, predict);
  }
}

TEST(KickSweep, RefusesAPathTheCpuDoesNotHave) {
  if (vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has AVX2";
  EXPECT_THROW(setVectorPath(VectorPath::avx2), std::invalid_argument);
}

// A whole run with all effects (friction, rolling, adhesion, a wall, pairs crossing blocks) on the
// two paths: the same positions, velocities, spins and energy budget to the bit. (This checks the
// dynamics; a last-bit change of a kick's dissipation is mostly absorbed into a particle's much
// larger total, so the tests above, on random arrays, are the sharp ones for the bookkeeping.)
struct RunResult {
  std::vector<Vec3> x, v, w;
  EnergyBudget e;
  std::size_t crossingPairs;
};
RunResult runOn(VectorPath path, const std::string& dashpots = "half-step") {
  const VectorPath before = vectorPath();
  setVectorPath(path);
  test::Scene scene;
  scene.setup = [](test::Scene& s) {
    SpeciesParameters sp = test::makeSpecies(5e-6, 0.5, 9e-12, 0.5, 0.1, 4e-4);
    s.species().add(sp);
    s.addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> radius(6e-6, 11e-6), jitter(-1.0, 1.0);
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 15; ++i)
          s.particles().add(Vec3(i * 24e-6, j * 24e-6, (k + 0.5) * 24e-6),
                            Vec3(0.3 * jitter(rng), 0.3 * jitter(rng), 0.3 * jitter(rng) - 0.2), radius(rng), sp.density, 0,
                            Vec3(1e3 * jitter(rng), 1e3 * jitter(rng), 1e3 * jitter(rng)));
  };
  scene.run(path == VectorPath::scalar ? "kick-scalar" : "kick-vector", 3e-4,
            {"--time-step", "2e-8", "--dashpot-velocity", dashpots});
  setVectorPath(before);
  return {scene.particles().position, scene.particles().velocity, scene.particles().angularVelocity, scene.energy(),
          scene.neighbourList().crossingPairs()};
}

TEST(KickSweep, ScalarAndVectorRunsAreBitIdentical) {
  if (!vectorPathAvailable(VectorPath::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  std::vector<std::vector<Vec3>> velocities;
  for (const std::string dashpots : {"half-step", "predicted"}) {
    const RunResult scalar = runOn(VectorPath::scalar, dashpots), vector = runOn(VectorPath::avx2, dashpots);
    velocities.push_back(vector.v);
    ASSERT_EQ(scalar.x.size(), 1080u);
    EXPECT_GT(scalar.crossingPairs, 0u);
    EXPECT_TRUE(sameBits(scalar.x, vector.x)) << dashpots;
    EXPECT_TRUE(sameBits(scalar.v, vector.v)) << dashpots;
    EXPECT_TRUE(sameBits(scalar.w, vector.w)) << dashpots;
    EXPECT_EQ(std::memcmp(&scalar.e, &vector.e, sizeof(EnergyBudget)), 0) << dashpots;
    EXPECT_GT(scalar.e.dissipatedNormal, 0.0);
    EXPECT_GT(scalar.e.dissipatedRolling, 0.0);
    EXPECT_GT(scalar.e.dissipated - scalar.e.dissipatedNormal - scalar.e.dissipatedRolling, 0.0);
  }
  // the two dashpot velocities give two different runs
  EXPECT_FALSE(sameBits(velocities[0], velocities[1]));
}

}  // namespace
