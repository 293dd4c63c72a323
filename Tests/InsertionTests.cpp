// Particles added during a run: the insertion boundary's batches follow its rate, a hook may add
// particles at any step, the energy budget books what they bring ("inserted") and closes, and the
// result does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "Boundaries/InsertionBoundary.h"
#include "Tests/TestScene.h"

namespace {

using namespace dpm;
using dpm::test::Scene;

constexpr double width = 0.3e-3;

InsertionSettings pourSettings(double rate, double total) {
  InsertionSettings s;
  s.lo = Vec3(0.0, 0.0, 0.25e-3);
  s.hi = Vec3(width, width, 0.4e-3);
  s.volumeRate = rate;
  s.totalVolume = total;
  s.interval = 1e-3;
  s.density = test::density;
  s.velocity = Vec3(0.0, 0.0, -0.05);
  return s;
}

TEST(InsertionBoundary, BatchesFollowTheRateUntilTheTotal) {
  ParticleStore p;
  PeriodicBox box;
  box.setPeriodic(0, 0.0, width);
  box.setPeriodic(1, 0.0, width);
  const double rate = 1e-9, total = 4.5e-12;  // 1e-12 m^3 per batch: 5 batches, the last one half
  InsertionBoundary pour(ParticleSizeDistribution::paperTi6Al4V(), pourSettings(rate, total));
  std::mt19937_64 rng(7);
  EXPECT_EQ(pour.batchCount(), 5u);
  EXPECT_DOUBLE_EQ(pour.endTime(), 4e-3);
  const double largest = ParticleSizeDistribution::paperTi6Al4V().maxDiameter();
  const double oneParticle = M_PI / 6.0 * largest * largest * largest;
  std::size_t added = pour.insert(p, box, 0.0, rng);  // batch 0 is due at t = 0
  EXPECT_EQ(pour.batches(), 1u);
  EXPECT_NEAR(pour.volume(), 1e-12, oneParticle);
  added += pour.insert(p, box, 0.5e-3, rng);  // nothing due yet
  EXPECT_EQ(pour.batches(), 1u);
  added += pour.insert(p, box, 2.0e-3, rng);  // batches 1 and 2
  EXPECT_EQ(pour.batches(), 3u);
  EXPECT_NEAR(pour.volume(), 3e-12, oneParticle);
  added += pour.insert(p, box, 1.0, rng);
  EXPECT_TRUE(pour.done());
  EXPECT_NEAR(pour.volume(), total, oneParticle);
  EXPECT_EQ(added, p.size());
  EXPECT_EQ(pour.count(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.velocity[i], Vec3(0.0, 0.0, -0.05));
    EXPECT_GE(p.position[i].z(), 0.25e-3);
  }
  EXPECT_EQ(pour.insert(p, box, 2.0, rng), 0u);
}

TEST(InsertionBoundary, RefusesSettingsOutOfRange) {
  const ParticleSizeDistribution psd = ParticleSizeDistribution::paperTi6Al4V();
  InsertionSettings s = pourSettings(1e-9, 1e-12);
  s.volumeRate = 0.0;
  EXPECT_THROW(InsertionBoundary(psd, s), std::invalid_argument);
  s = pourSettings(1e-9, NAN);
  EXPECT_THROW(InsertionBoundary(psd, s), std::invalid_argument);
  s = pourSettings(1e-9, 1e-12);
  s.hi.z() = s.lo.z();
  EXPECT_THROW(InsertionBoundary(psd, s), std::invalid_argument);
  s = pourSettings(1e-9, 1e-12);
  s.interval = -1.0;
  EXPECT_THROW(InsertionBoundary(psd, s), std::invalid_argument);
  s = pourSettings(1e-30, 1.0);  // 1e33 batches
  EXPECT_THROW(InsertionBoundary(psd, s), std::invalid_argument);
}

// A plate in a periodic square; powder with friction and adhesion poured on it by an insertion
// boundary, and (with addByHook) one more particle added by a hook every 500 steps.
struct PourCounts {
  const InsertionBoundary* boundary = nullptr;
  std::size_t byHook = 0;
};

void pourScene(Scene& scene, bool addByHook, bool callParticlesAdded, PourCounts& counts) {
  const ParticleSizeDistribution psd = ParticleSizeDistribution::paperTi6Al4V();
  scene.setup = [psd, &counts](Scene& s) {
    SpeciesParameters species;  // Table 1
    species.slidingFriction = 0.5;
    species.rollingFriction = 0.1;
    species.surfaceEnergy = 1e-4;
    s.species().add(species);
    s.setRadiiForTimeStep(0.5 * psd.minDiameter(), 0.5 * psd.d50(), 0.5 * psd.maxDiameter());
    s.periodicBox().setPeriodic(0, 0.0, width);
    s.periodicBox().setPeriodic(1, 0.0, width);
    s.addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    counts.boundary = &s.addInsertionBoundary(psd, pourSettings(2e-9, 6e-12));
  };
  if (addByHook)
    scene.after = [callParticlesAdded, &counts](Scene& s) {
      if (s.steps() % 500 != 250) return;
      const double x = 1e-6 * double(s.steps() % 280) + 10e-6;
      s.particles().add(Vec3(x, 0.5 * width, 0.45e-3), Vec3(0.01, 0.0, -0.1), 15e-6, test::density, 0,
                        Vec3(0.0, 100.0, 0.0));
      ++counts.byHook;
      if (callParticlesAdded) s.particlesAdded();
    };
}

TEST(Insertion, DuringARunTheBudgetBooksWhatTheParticlesBring) {
  Scene scene;
  PourCounts counts;
  pourScene(scene, false, false, counts);
  scene.run("insertion-budget", 6e-3);
  EXPECT_TRUE(counts.boundary->done());
  EXPECT_EQ(counts.boundary->count(), scene.particles().size());
  const EnergyBudget e = scene.energy();
  EXPECT_GT(scene.particles().size(), 100u);
  EXPECT_GT(e.inserted, 0.0);
  EXPECT_GT(e.dissipated, 0.0);
  // the scene starts empty (balance 0); every joule since came in with the particles
  EXPECT_LT(std::abs(e.balance()) / e.inserted, 1e-3);
}

TEST(Insertion, HookMayAddParticlesAtAnyStep) {
  for (bool call : {false, true}) {
    Scene scene;
    PourCounts counts;
    pourScene(scene, true, call, counts);
    scene.run(call ? "insertion-hook-called" : "insertion-hook", 3e-3);
    const EnergyBudget e = scene.energy();
    EXPECT_GT(counts.byHook, 5u);
    EXPECT_EQ(scene.particles().size(), counts.boundary->count() + counts.byHook);
    EXPECT_LT(std::abs(e.balance()) / e.inserted, 1e-3) << "particlesAdded() called: " << call;
    for (const Vec3& v : scene.particles().velocity) EXPECT_TRUE(v.allFinite());
  }
}

TEST(Insertion, ThreadCountDoesNotChangeTheResult) {
  std::vector<Vec3> position[2], velocity[2];
  double balance[2];
  for (int k = 0; k < 2; ++k) {
    Scene scene;
    PourCounts counts;
    pourScene(scene, true, false, counts);
    scene.run("insertion-threads" + std::to_string(k + 1), 4e-3, {"--threads", std::to_string(k + 1)});
    position[k] = scene.particles().position;
    velocity[k] = scene.particles().velocity;
    balance[k] = scene.energy().balance();
  }
  ASSERT_EQ(position[0].size(), position[1].size());
  EXPECT_EQ(0, std::memcmp(position[0].data(), position[1].data(), position[0].size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(velocity[0].data(), velocity[1].data(), velocity[0].size() * sizeof(Vec3)));
  EXPECT_EQ(balance[0], balance[1]);
}

}  // namespace
