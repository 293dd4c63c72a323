// The force hook: a driver's external forces (here linear drag F = -c v) enter between the
// contact forces and the second half-kick, their work is booked as external_work so that the
// energy budget closes, a scene without them keeps no arrays for them, and they do not make the
// result depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "Tests/TestScene.h"

namespace {

using namespace dpm;
using dpm::test::Scene;

void dragOn(Scene& scene, double c) {
  scene.external = [c](Scene& s) {
    for (std::size_t i = 0; i < s.particles().size(); ++i) s.addExternalForce(i, -c * s.particles().velocity[i]);
  };
}

TEST(ExternalForce, DragGivesTheTerminalVelocityAndTheBudgetCloses) {
  const double r = 20e-6, m = test::mass(r), tau = 1e-3, c = m / tau;  // relaxation time m / c
  Scene scene;
  scene.setup = [r](Scene& s) {
    s.species().add(SpeciesParameters{});
    s.particles().add(Vec3(0, 0, 1.0), Vec3(0.02, 0, 0), r, test::density, 0);
  };
  dragOn(scene, c);
  scene.run("drag", 10.0 * tau);
  const Vec3 v = scene.particles().velocity[0];
  const double terminal = test::gravity * tau;  // m g / c
  EXPECT_NEAR(v.z(), -terminal, 1e-3 * terminal);
  // e^(-t/tau): the drag sees the half-step velocity, an error of a few 1e-3 after 10 tau here
  EXPECT_NEAR(v.x(), 0.02 * std::exp(-10.0), 1e-2 * 0.02 * std::exp(-10.0));
  const EnergyBudget e = scene.energy();
  EXPECT_LT(e.externalWork, 0.0);  // drag takes energy out
  EXPECT_DOUBLE_EQ(e.dissipated, 0.0);
  // the budget at the start is the kinetic and potential energy of the particle
  const double start = 0.5 * m * 0.02 * 0.02 + m * test::gravity * 1.0;
  EXPECT_LT(std::abs(e.balance() - start) / std::abs(e.externalWork), 1e-6);
}

TEST(ExternalForce, NoneUsedNoneKept) {
  Scene with, without;
  for (Scene* s : {&with, &without})
    s->setup = [](Scene& sc) {
      sc.species().add(SpeciesParameters{});
      sc.particles().add(Vec3(0, 0, 1.0), Vec3::Zero(), 20e-6, test::density, 0);
    };
  dragOn(with, 1e-7);
  with.run("with-drag", 1e-4);
  without.run("without-drag", 1e-4);
  EXPECT_EQ(without.energy().externalWork, 0.0);
  EXPECT_GT(with.memoryBytes(), without.memoryBytes());
}

TEST(ExternalForce, ThreadCountDoesNotChangeTheResult) {
  std::vector<Vec3> position[2];
  double balance[2];
  for (int k = 0; k < 2; ++k) {
    Scene scene;
    scene.setup = [](Scene& s) {
      SpeciesParameters species;
      species.slidingFriction = 0.5;
      species.rollingFriction = 0.1;
      s.species().add(species);
      s.periodicBox().setPeriodic(0, 0.0, 0.4e-3);
      s.periodicBox().setPeriodic(1, 0.0, 0.4e-3);
      s.addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
      for (int z = 0; z < 6; ++z)
        for (int y = 0; y < 9; ++y)
          for (int x = 0; x < 9; ++x)
            s.particles().add(Vec3((x + 0.5) * 44e-6, (y + 0.5) * 44e-6, (z + 0.6) * 44e-6),
                              Vec3(0.01 * (x - 4), 0.0, -0.05), 18e-6 + 1e-6 * ((x + y + z) % 3), test::density, 0);
    };
    dragOn(scene, 1e-8);
    scene.run("drag-threads" + std::to_string(k + 1), 2e-3, {"--threads", std::to_string(k + 1)});
    position[k] = scene.particles().position;
    balance[k] = scene.energy().balance();
  }
  ASSERT_EQ(position[0].size(), position[1].size());
  EXPECT_EQ(0, std::memcmp(position[0].data(), position[1].data(), position[0].size() * sizeof(Vec3)));
  EXPECT_EQ(balance[0], balance[1]);
}

}  // namespace
