// The rotating drum's wall (the inside of a cylinder): the contact geometry (overlap, normal
// towards the axis, surface velocity at the contact point), the search range, and two runs: a
// particle settles at the bottom with the static overlap m g / k_n, and one on the bottom of a
// turning drum with friction is dragged until its contact point moves with the drum.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "Kernel/Simulation.h"
#include "Walls/CylinderWall.h"

namespace {

using namespace dpm;

constexpr double g = standardGravity;
constexpr double radius = 20e-6;

void expectVec(const Vec3& actual, const Vec3& expected, double tol) {
  EXPECT_LE((actual - expected).norm(), tol) << actual.transpose() << " vs " << expected.transpose();
}

TEST(CylinderWallInside, ContactGeometryInsideTheCylinder) {
  // axis along y through (1e-4, *, 2e-4), radius 1 mm, turning at 30 rad/s
  const Vec3 axis(1e-4, 0, 2e-4);
  const double R = 1e-3, w = 30.0, overlap = 3e-8;
  CylinderWall drum(axis, Vec3(0, 2, 0), R, w, CylinderWall::Side::inside);  // the direction need not be unit
  // a particle towards (cos 30 deg, sin 30 deg) in x-z, touching the wall
  const Vec3 outward(std::cos(M_PI / 6), 0, std::sin(M_PI / 6));
  ParticleStore p;
  p.add(axis + Vec3(0, 5e-4, 0) + (R - radius + overlap) * outward, Vec3::Zero(), radius, 4430, 0);
  p.add(axis + (R - radius - 1e-6) * Vec3(0, 0, -1), Vec3::Zero(), radius, 4430, 0);  // 1 um short of the wall
  p.add(axis, Vec3::Zero(), radius, 4430, 0);                                           // on the axis
  EXPECT_NEAR(drum.distance(p.position[0]), radius - overlap, 1e-15);
  EXPECT_NEAR(drum.distance(p.position[2]), R, 1e-15);
  std::vector<WallContactCandidate> found;
  drum.findContacts(p, 0.0, found);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].particle, 0u);
  EXPECT_NEAR(found[0].overlap, overlap, 1e-15);
  expectVec(found[0].normal, -outward, 1e-12);  // from the wall towards the axis
  // the wall's material at the contact point, radius + overlap/2 from the axis, moves at
  // w y x (r outward) = w r (sin 30, 0, -cos 30)
  const double r = R + 0.5 * overlap;
  expectVec(found[0].wallVelocity, w * r * Vec3(std::sin(M_PI / 6), 0, -std::cos(M_PI / 6)), 1e-12);
  expectVec(found[0].wallVelocity, drum.surfaceVelocity(p.position[0] - found[0].normal * (radius - 0.5 * overlap)),
            1e-12);
  expectVec(found[0].wallSpin, Vec3(0, w, 0), 0.0);
  // within the adhesion range the particle 1 um short of the wall is listed, with overlap -1 um
  found.clear();
  drum.findContacts(p, 1.5e-6, found);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[1].particle, 1u);
  EXPECT_NEAR(found[1].overlap, -1e-6, 1e-15);
  expectVec(found[1].normal, Vec3(0, 0, 1), 1e-12);
  found.clear();
  drum.findContacts(p, 0.9e-6, found);
  EXPECT_EQ(found.size(), 1u);
}

TEST(CylinderWallInside, TranslatedAxisAndSpinChange) {
  CylinderWall drum(Vec3::Zero(), Vec3(0, 1, 0), 1e-3, 0.0, CylinderWall::Side::inside);
  drum.setTranslation(Vec3(0, 0, 0.1), 0.0);
  drum.moveTo(1e-3);
  expectVec(drum.axisPoint(), Vec3(0, 0, 1e-4), 1e-18);
  drum.setAngularVelocity(-5.0);
  expectVec(drum.surfaceVelocity(Vec3(0, 0, 1e-4 - 1e-3)), Vec3(0.005, 0, 0.1), 1e-15);
}

class DrumScene : public Simulation {
 public:
  DrumScene() : Simulation("DrumScene") {}
  std::function<void(DrumScene&)> setup, afterStep;
  void runFor(const std::string& name, double timeMax) {
    const std::string out = "dpm-tests/drum-" + name, tmax = std::to_string(timeMax);
    const char* argv[] = {"DrumScene", "--out", out.c_str(), "--quiet", "--overwrite", "--time-max", tmax.c_str()};
    ASSERT_TRUE(configure(7, argv));
    solve();
  }

 protected:
  void setupInitialConditions() override { setup(*this); }
  void actionsAfterTimeStep() override {
    if (afterStep) afterStep(*this);
  }
};

// Dropped from 2 um above the bottom of a drum at rest, a particle comes to rest straight below
// the axis with the static overlap m g / k_n (a normal of the wrong sign would let it fall out).
TEST(CylinderWallInside, ParticleRestsAtTheBottomWithTheStaticOverlap) {
  const double R = 0.5e-3;
  DrumScene scene;
  const SpeciesParameters s;
  scene.setup = [&](DrumScene& sim) {
    sim.species().add(s);
    sim.addWall<CylinderWall>(Vec3::Zero(), Vec3(0, 1, 0), R, 0.0, CylinderWall::Side::inside);
    sim.particles().add(Vec3(0, 0, -(R - radius - 2e-6)), Vec3::Zero(), radius, s.density, 0);
  };
  scene.runFor("rest", 0.01);
  const double sag = sphereMass(radius, s.density) * g / s.normalStiffness;
  const Vec3 x = scene.particles().position[0];
  EXPECT_NEAR(x.z(), -(R - radius + sag), 1e-3 * sag);
  EXPECT_NEAR(x.x(), 0.0, 1e-12);
}

// A particle at rest on the bottom of a drum turning at w = 20 rad/s (surface speed U = 1 cm/s at
// R = 0.5 mm) with mu_s = 1: friction drags it until its contact point moves with the drum's
// surface, and it is carried up the side towards which the bottom moves (-x for a positive spin
// about +y).
TEST(CylinderWallInside, FrictionDragsAParticleUntilItsContactPointMovesWithTheDrum) {
  const double R = 0.5e-3, w = 20.0, U = w * R;
  DrumScene scene;
  CylinderWall* drum = nullptr;
  SpeciesParameters s;
  s.slidingFriction = 1.0;
  double slip = 1.0, stickTime = -1.0;
  scene.setup = [&](DrumScene& sim) {
    sim.species().add(s);
    drum = &sim.addWall<CylinderWall>(Vec3::Zero(), Vec3(0, 1, 0), R, w, CylinderWall::Side::inside);
    const double sag = sphereMass(radius, s.density) * g / s.normalStiffness;
    sim.particles().add(Vec3(0, 0, -(R - radius + sag)), Vec3::Zero(), radius, s.density, 0);
  };
  scene.afterStep = [&](DrumScene& sim) {
    const ParticleStore& p = sim.particles();
    const Vec3 x = p.position[0], outward = Vec3(x.x(), 0, x.z()).normalized();
    const double overlap = radius - drum->distance(x);
    const Vec3 arm = (radius - 0.5 * overlap) * outward;
    Vec3 v = p.velocity[0] + p.angularVelocity[0].cross(arm) - drum->surfaceVelocity(x + arm);
    v -= outward * outward.dot(v);
    slip = v.norm() / U;
    if (stickTime < 0.0 && slip < 0.01) stickTime = sim.time();
  };
  scene.runFor("drag", 2e-3);
  EXPECT_GT(stickTime, 0.1e-3);  // it slides first: the contact point reaches U after ~ 2U/(7 mu g)
  EXPECT_LT(stickTime, 0.6e-3);
  EXPECT_LT(slip, 0.01);
  EXPECT_LT(scene.particles().position[0].x(), -1e-7);
  EXPECT_GT(scene.energy().wallWork, 0.0);
}

}  // namespace
