// Walls: exact distances of the convex polyhedron (faces, edges, corners, inside), particles at
// rest on a face, an edge and a corner, prescribed motion, the turning roller (sticking and
// sliding friction, the counter-rotating roller's 2v) and the work done by a moving wall.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <Eigen/Geometry>

#include "Drivers/Spreading/ToolReturnPath.h"
#include "Kernel/Simulation.h"
#include "Walls/ConvexPolyhedronWall.h"
#include "Walls/CylinderWall.h"
#include "Walls/PlaneWall.h"

namespace {

using namespace dpm;

constexpr double g = standardGravity;
constexpr double radius = 20e-6;

void expectRelative(double actual, double expected, double tol) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected)) << "expected " << expected;
}
void expectVec(const Vec3& actual, const Vec3& expected, double tol) {
  EXPECT_LE((actual - expected).norm(), tol * expected.norm()) << actual.transpose() << " vs " << expected.transpose();
}

// ---- distances -------------------------------------------------------------------------------

struct BladeFixture : ::testing::Test {
  const double front = 1e-3, gap = 50e-6, thickness = 200e-6, height = 1e-3;
  ConvexPolyhedronWall blade = ConvexPolyhedronWall::blade(front, gap, thickness, height);
  Vec3 n;
};

TEST_F(BladeFixture, HasFourEdgesAndNoVertices) {
  EXPECT_EQ(blade.faceCount(), 4u);
  EXPECT_EQ(blade.edgeCount(), 4u);
  EXPECT_EQ(blade.vertexCount(), 0u);
}

TEST_F(BladeFixture, BelowTheBottomFace) {
  const double h = 13e-6;
  expectRelative(blade.signedDistance(Vec3(front - 0.3 * thickness, 0.7e-3, gap - h), n), h, 1e-12);
  expectVec(n, Vec3(0, 0, -1), 1e-12);
}

TEST_F(BladeFixture, BesideTheFrontFace) {
  const double h = 7e-6;
  expectRelative(blade.signedDistance(Vec3(front + h, -2e-3, gap + 0.4 * height), n), h, 1e-12);
  expectVec(n, Vec3(1, 0, 0), 1e-12);
}

TEST_F(BladeFixture, DiagonallyOffTheBottomFrontEdge) {
  const double a = 9e-6, b = 14e-6;
  expectRelative(blade.signedDistance(Vec3(front + a, 0.1e-3, gap - b), n), std::hypot(a, b), 1e-12);
  expectVec(n, Vec3(a, 0, -b) / std::hypot(a, b), 1e-12);
}

TEST_F(BladeFixture, InsideGetsTheNearestFace) {
  const double depth = 0.1 * thickness;  // the front face is nearer than the others
  expectRelative(blade.signedDistance(Vec3(front - depth, 0, gap + 0.5 * height), n), -depth, 1e-12);
  expectVec(n, Vec3(1, 0, 0), 0.0);
  const double up = 0.2 * thickness;  // near the bottom: the bottom face
  expectRelative(blade.signedDistance(Vec3(front - 0.5 * thickness, 0, gap + up), n), -up, 1e-12);
  expectVec(n, Vec3(0, 0, -1), 0.0);
}

TEST_F(BladeFixture, MovesWithItsTranslation) {
  blade.setTranslation(Vec3(0.02, 0, 0), 0.0);
  blade.moveTo(0.5e-3);  // 10 um forward
  const double a = 9e-6, b = 14e-6;
  expectRelative(blade.signedDistance(Vec3(front + 10e-6 + a, 0, gap - b), n), std::hypot(a, b), 1e-9);
  expectVec(n, Vec3(a, 0, -b) / std::hypot(a, b), 1e-9);
}

// A cube [c - L/2, c + L/2]^3 turned by `turn` about its centre c.
ConvexPolyhedronWall cube(const Vec3& c, double L, const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  ConvexPolyhedronWall w;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const Vec3 n = side * turn.col(axis);
      w.addFace(n, c + 0.5 * L * n);
    }
  return w;
}

TEST(CubeDistance, OffACornerAndAnEdge) {
  const double L = 100e-6;
  const ConvexPolyhedronWall w = cube(Vec3(L / 2, L / 2, L / 2), L);
  EXPECT_EQ(w.edgeCount(), 12u);
  EXPECT_EQ(w.vertexCount(), 8u);
  Vec3 n;
  const Vec3 off(3e-6, 5e-6, -7e-6);  // beyond the corner (L, L, 0)
  expectRelative(w.signedDistance(Vec3(L, L, 0) + off, n), off.norm(), 1e-12);
  expectVec(n, off.normalized(), 1e-12);
  const Vec3 side(-4e-6, 0, 6e-6);  // beyond the edge x = 0, z = L, at y = L/3
  expectRelative(w.signedDistance(Vec3(0, L / 3, L) + side, n), side.norm(), 1e-12);
  expectVec(n, side.normalized(), 1e-12);
  expectRelative(w.signedDistance(Vec3(0.5 * L, 0.45 * L, 0.6 * L), n), -0.4 * L, 1e-12);
  expectVec(n, Vec3(0, 0, 1), 0.0);
}

// A sharp wedge (half-angle 10 deg) whose apex is closest although y violates only one face.
TEST(PolyhedronDistance, SharpApexWithOnlyOneViolatedFace) {
  const double a = 10.0 * M_PI / 180.0;
  ConvexPolyhedronWall w;
  w.addFace(Vec3(std::sin(a), 0, std::cos(a)), Vec3::Zero());
  w.addFace(Vec3(std::sin(a), 0, -std::cos(a)), Vec3::Zero());
  Vec3 n;
  const Vec3 x = Vec3(1.0, 0.3, 0.5) * 1e-4;
  expectRelative(w.signedDistance(x, n), std::hypot(x.x(), x.z()), 1e-12);
  expectVec(n, Vec3(x.x(), 0, x.z()).normalized(), 1e-12);
}

// Projection onto an intersection of half-spaces by Dykstra's alternating projections.
Vec3 dykstra(const std::vector<std::pair<Vec3, Vec3>>& faces, const Vec3& x, int sweeps) {
  Vec3 y = x;
  std::vector<Vec3> increment(faces.size(), Vec3::Zero());
  for (int it = 0; it < sweeps; ++it)
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const Vec3 z = y + increment[k];
      const double s = faces[k].first.dot(z - faces[k].second);
      y = s > 0.0 ? Vec3(z - s * faces[k].first) : z;
      increment[k] = z - y;
    }
  return y;
}

TEST(PolyhedronDistance, MatchesDykstraOnARandomPolyhedron) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::pair<Vec3, Vec3>> faces;
  ConvexPolyhedronWall w;
  for (int k = 0; k < 9; ++k) {
    const Vec3 n = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    const Vec3 point = (1.0 + 0.5 * std::abs(uniform(rng))) * 1e-4 * n;
    faces.push_back({n, point});
    w.addFace(n, point);
  }
  int outside = 0;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Vec3 x = 3e-4 * Vec3(uniform(rng), uniform(rng), uniform(rng));
    Vec3 n;
    const double d = w.signedDistance(x, n);
    if (d <= 0.0) continue;
    ++outside;
    const Vec3 q = dykstra(faces, x, 4000);
    worst = std::max(worst, std::abs(d - (x - q).norm()) / d);
    EXPECT_LE((n - (x - q).normalized()).norm(), 1e-8);
  }
  EXPECT_GT(outside, 150);
  EXPECT_LT(worst, 1e-9);
}

TEST(PolyhedronContacts, CheapRejectionAndRange) {
  const ConvexPolyhedronWall w = cube(Vec3::Zero(), 100e-6);
  ParticleStore p;
  p.add(Vec3(0, 0, 50e-6 + radius - 1e-7), Vec3::Zero(), radius, 4430, 0);  // overlapping the top
  p.add(Vec3(0, 0, 50e-6 + radius + 1e-7), Vec3::Zero(), radius, 4430, 0);  // 0.1 um away
  p.add(Vec3(0, 0, 50e-6 + 3 * radius), Vec3::Zero(), radius, 4430, 0);     // far
  std::vector<WallContactCandidate> found;
  w.findContacts(p, 0.0, found);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].particle, 0u);
  expectRelative(found[0].overlap, 1e-7, 1e-6);
  found.clear();
  w.findContacts(p, 2e-7, found);
  ASSERT_EQ(found.size(), 2u);
  expectRelative(found[1].overlap, -1e-7, 1e-6);
}

// ---- in-process scenes -----------------------------------------------------------------------

class WallScene : public Simulation {
 public:
  WallScene() : Simulation("WallScene") {}
  std::function<void(WallScene&)> setup, afterStep;
  EnergyBudget start;

  void runFor(const std::string& name, double timeMax) {
    const std::string out = "dpm-tests/walls-" + name, tmax = std::to_string(timeMax);
    const char* argv[] = {"WallScene", "--out", out.c_str(), "--quiet", "--overwrite", "--time-max", tmax.c_str()};
    ASSERT_TRUE(configure(7, argv));
    solve();
  }

 protected:
  void setupInitialConditions() override { setup(*this); }
  void actionsBeforeTimeStep() override {
    if (steps() == 0) start = energy();
  }
  void actionsAfterTimeStep() override {
    if (afterStep) afterStep(*this);
  }
};

// A particle dropped from touching on the highest point of a turned cube comes to rest straight
// above it, with the static overlap m g / k_n.
void restOnTop(const std::string& name, const Eigen::Matrix3d& turn, const Vec3& top) {
  const double L = 100e-6;
  WallScene scene;
  ConvexPolyhedronWall* wall = nullptr;
  const SpeciesParameters s;
  scene.setup = [&](WallScene& sim) {
    sim.species().add(s);
    wall = &sim.addWall<ConvexPolyhedronWall>(cube(Vec3::Zero(), L, turn));
    sim.particles().add(top + Vec3(0, 0, radius), Vec3::Zero(), radius, s.density, 0);
  };
  scene.runFor(name, 2e-3);
  const Vec3 x = scene.particles().position[0];
  Vec3 n;
  const double overlap = radius - wall->signedDistance(x, n);
  expectRelative(overlap, sphereMass(radius, s.density) * g / s.normalStiffness, 0.01);
  EXPECT_LE(std::hypot(x.x() - top.x(), x.y() - top.y()), 1e-9 * radius);
  EXPECT_LE((n - Vec3(0, 0, 1)).norm(), 1e-9);
  EXPECT_LT(scene.particles().velocity[0].norm(), 1e-6);
}

TEST(PolyhedronResting, OnTheTopFace) {
  restOnTop("face", Eigen::Matrix3d::Identity(), Vec3(10e-6, -20e-6, 50e-6));
}
TEST(PolyhedronResting, OnATopEdge) {  // turned 45 deg about y: the ridge x = 0, z = L/sqrt(2)
  restOnTop("edge", Eigen::AngleAxisd(-M_PI / 4, Vec3::UnitY()).toRotationMatrix(),
            Vec3(0, 15e-6, 100e-6 / std::sqrt(2.0)));
}
TEST(PolyhedronResting, OnATopCorner) {  // body diagonal along z: the corner at z = L sqrt(3)/2
  const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(Vec3(1, 1, 1), Vec3::UnitZ()).toRotationMatrix();
  restOnTop("corner", turn, turn * Vec3(50e-6, 50e-6, 50e-6));
}

// ---- prescribed motion -----------------------------------------------------------------------

TEST(WallMotion, TranslationBeforeDuringAndAfter) {
  PlaneWall w(Vec3(0, 0, 1), Vec3(1, 2, 3));
  const Vec3 v(0.1, -0.2, 0.3);
  w.setTranslation(v, 0.5, 1.5);
  w.moveTo(0.25);
  expectVec(w.displacement(), Vec3::Zero(), 0.0);
  expectVec(w.velocity(), Vec3::Zero(), 0.0);
  w.moveTo(1.0);
  expectVec(w.displacement(), 0.5 * v, 1e-15);
  expectVec(w.velocity(), v, 0.0);
  expectVec(w.point(), Vec3(1, 2, 3) + 0.5 * v, 1e-15);
  w.moveTo(2.0);
  expectVec(w.displacement(), v, 1e-15);
  expectVec(w.velocity(), Vec3::Zero(), 0.0);
  w.setTranslation(-v, 3.0);  // chained: starts where the first one stopped
  w.moveTo(3.5);
  expectVec(w.displacement(), 0.5 * v, 1e-15);
  expectVec(w.velocity(), -v, 0.0);
}

TEST(WallMotion, GeneralMotionAndConstantVelocityPlane) {
  CylinderWall roller(Vec3(0, 0, 1e-3), Vec3(0, 1, 0), 1e-3, 0.0);
  const double a = 1e-4, f = 50.0;
  roller.setMotion([=](double t) { return Vec3(a * std::sin(f * t), 0, 0); },
                   [=](double t) { return Vec3(a * f * std::cos(f * t), 0, 0); });
  expectVec(roller.velocity(), Vec3(a * f, 0, 0), 1e-15);  // takes the state at t = 0 at once
  roller.moveTo(0.01);
  expectVec(roller.axisPoint(), Vec3(a * std::sin(0.5), 0, 1e-3), 1e-15);
  expectVec(roller.velocity(), Vec3(a * f * std::cos(0.5), 0, 0), 1e-15);
  PlaneWall plane(Vec3(0, 0, 1), Vec3::Zero(), Vec3(0, 0, 0.02));
  plane.moveTo(0.5);
  expectVec(plane.point(), Vec3(0, 0, 0.01), 1e-15);
  ParticleStore p;
  p.add(Vec3(0, 0, 0.01 + radius - 1e-8), Vec3::Zero(), radius, 4430, 0);
  std::vector<WallContactCandidate> found;
  plane.findContacts(p, 0.0, found);
  ASSERT_EQ(found.size(), 1u);
  expectRelative(found[0].overlap, 1e-8, 1e-6);
  expectVec(found[0].wallVelocity, Vec3(0, 0, 0.02), 0.0);
}

// ---- the multi-layer tool's way back ---------------------------------------------------------

// MultiLayerSpreading's return from x = 3 mm: up 0.3 mm, back to x = 0, down 0.2 mm, at most
// 0.5 m/s and g/2 vertically (or without the acceleration limit).
ToolReturnPath returnFromThreeMillimetres(double maxVerticalAcceleration) {
  return ToolReturnPath::plan(Vec3(3e-3, 0, 0), 0.1, 1e-4, 2e-4, 1e-4, 0.5, maxVerticalAcceleration);
}

TEST(ToolReturnPath, EachLegStartsAndEndsAtRestWithinItsSpeedAndAcceleration) {
  const ToolReturnPath p = returnFromThreeMillimetres(0.5 * g);
  expectVec(p.displacement(0.0), Vec3(3e-3, 0, 0), 0.0);
  expectVec(p.displacement(p.times[1]), Vec3(3e-3, 0, 3e-4), 1e-15);
  expectVec(p.displacement(p.times[2]), Vec3(0, 0, 3e-4), 1e-15);
  expectVec(p.displacement(p.endTime() + 1.0), Vec3(0, 0, 1e-4), 0.0);
  // the lift and the lowering are set by the acceleration (pi sqrt(dz / g)), the way back by the speed
  expectRelative(p.times[1] - p.times[0], M_PI * std::sqrt(3e-4 / g), 1e-12);
  expectRelative(p.times[2] - p.times[1], M_PI * 3e-3 / (2 * 0.5), 1e-12);
  expectRelative(p.times[3] - p.times[2], M_PI * std::sqrt(2e-4 / g), 1e-12);
  double topSpeed = 0.0, topVerticalAcceleration = 0.0;
  const double h = 1e-6;
  for (double t = p.times[0] + h; t < p.endTime() - h; t += 1e-5) {
    const Vec3 v = p.velocity(t);
    expectVec(v, (p.displacement(t + h) - p.displacement(t - h)) / (2 * h), 1e-6);
    topSpeed = std::max(topSpeed, v.norm());
    topVerticalAcceleration = std::max(topVerticalAcceleration, std::abs(p.velocity(t + h).z() - p.velocity(t - h).z()) / (2 * h));
  }
  EXPECT_LE(topSpeed, 0.5 * (1 + 1e-9));
  EXPECT_GT(topSpeed, 0.499);
  EXPECT_LE(topVerticalAcceleration, 0.5 * g * (1 + 1e-6));
  for (double t : p.times) EXPECT_LT(p.velocity(t).norm(), 1e-12);
}

// A grain lying on the tool (a plane following the path) rides the lift and the lowering without
// leaving it; with the legs only as slow as the speed requires, the stop at the top throws it off.
double highestFlightOverTheTool(const std::string& name, const ToolReturnPath& path) {
  WallScene scene;
  PlaneWall* tool = nullptr;
  const SpeciesParameters s;
  double highest = 0.0;
  scene.setup = [&](WallScene& sim) {
    sim.species().add(s);
    tool = &sim.addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    path.apply(*tool);
    const double sag = sphereMass(radius, s.density) * g / s.normalStiffness;
    sim.particles().add(path.displacement(0.0) + Vec3(0, 0, radius - sag), Vec3::Zero(), radius, s.density, 0);
  };
  scene.afterStep = [&](WallScene& sim) {
    const double gap = sim.particles().position[0].z() - radius - tool->point().z();
    highest = std::max(highest, gap);
  };
  scene.runFor(name, path.endTime() + 0.02);
  return highest;
}

TEST(ToolReturnPath, AGrainOnTheToolStaysOnIt) {
  EXPECT_LT(highestFlightOverTheTool("return-limited", returnFromThreeMillimetres(0.5 * g)), 1e-9);
  EXPECT_GT(highestFlightOverTheTool("return-unlimited", returnFromThreeMillimetres(0.0)), 1e-3);
}

// ---- the roller ------------------------------------------------------------------------------

// The counter-rotating roller (axis +y, translation +v x, angular velocity -v/R): its lowest
// point moves forward at 2v.
TEST(Roller, CounterRotatingLowestPointMovesAtTwiceTheSpeed) {
  const double R = 0.5e-3, v = 0.05, t = 2e-3, overlap = 1e-8;
  CylinderWall roller(Vec3(0, 0, 0.1e-3 + R), Vec3(0, 1, 0), R, -v / R);
  roller.setTranslation(Vec3(v, 0, 0), 0.0);
  roller.moveTo(t);
  ParticleStore p;
  p.add(Vec3(v * t, 3e-4, 0.1e-3 - radius + overlap), Vec3::Zero(), radius, 4430, 0);
  std::vector<WallContactCandidate> found;
  roller.findContacts(p, 0.0, found);
  ASSERT_EQ(found.size(), 1u);
  expectRelative(found[0].overlap, overlap, 1e-6);
  expectVec(found[0].normal, Vec3(0, 0, -1), 1e-12);
  // contact point at R - overlap/2 from the axis
  expectVec(found[0].wallVelocity, Vec3(v + v / R * (R - 0.5 * overlap), 0, 0), 1e-12);
  expectRelative(found[0].wallVelocity.x(), 2 * v, 1e-5);
  expectVec(found[0].wallSpin, Vec3(0, -v / R, 0), 0.0);
}

struct RollerRun {
  double stickTime = -1.0;        // first time the contact point moves with the surface (1%)
  double worstAfterStick = 0.0;   // largest slip speed / surface speed from stickTime + 0.2 ms
  double slip = 0.0, speed = 0.0; // at the end: slip speed and the particle's speed
  double contactSpeed = 0.0;      // at the end: speed of the particle's contact point
  EnergyBudget start, end;
};

// A particle at rest on top of a roller (axis y, radius 0.5 mm) turning at w = 20 rad/s
// (surface speed U = 1 cm/s), gravity -z.
RollerRun particleOnRoller(const std::string& name, double muS, double timeMax) {
  const double R = 0.5e-3, w = 20.0, U = w * R;
  WallScene scene;
  CylinderWall* roller = nullptr;
  SpeciesParameters s;
  s.slidingFriction = muS;
  RollerRun run;
  scene.setup = [&](WallScene& sim) {
    sim.species().add(s);
    roller = &sim.addWall<CylinderWall>(Vec3::Zero(), Vec3(0, 1, 0), R, w);
    const double sag = sphereMass(radius, s.density) * g / s.normalStiffness;
    sim.particles().add(Vec3(0, 0, R + radius - sag), Vec3::Zero(), radius, s.density, 0);
  };
  scene.afterStep = [&](WallScene& sim) {
    const ParticleStore& p = sim.particles();
    const Vec3 x = p.position[0];
    const double overlap = -roller->distance(x) + radius;
    const Vec3 n = Vec3(x.x(), 0, x.z()).normalized();
    const Vec3 arm = -(radius - 0.5 * overlap) * n, contact = x + arm;
    const Vec3 particleSide = p.velocity[0] + p.angularVelocity[0].cross(arm);
    Vec3 slip = particleSide - roller->surfaceVelocity(contact);
    slip -= n * n.dot(slip);
    run.slip = slip.norm() / U;
    run.speed = p.velocity[0].norm();
    run.contactSpeed = (particleSide - n * n.dot(particleSide)).norm();
    if (run.stickTime < 0.0 && run.slip < 0.01) run.stickTime = sim.time();
    if (run.stickTime >= 0.0 && sim.time() > run.stickTime + 2e-4) run.worstAfterStick = std::max(run.worstAfterStick, run.slip);
  };
  scene.runFor(name, timeMax);
  run.start = scene.start;
  run.end = scene.energy();
  return run;
}

void expectBalanced(const RollerRun& r) {
  EXPECT_GT(r.end.wallWork, 0.0);
  EXPECT_LT(std::abs(r.end.balance() - r.start.balance()), 0.01 * r.end.wallWork);
}

TEST(Roller, LargeFrictionDragsTheParticleUntilItSticks) {
  const RollerRun r = particleOnRoller("roller-stick", 1.0, 2e-3);
  // sliding phase: the contact point reaches U = 1 cm/s at 3.5 mu g t, i.e. after ~0.29 ms
  EXPECT_GT(r.stickTime, 0.2e-3);
  EXPECT_LT(r.stickTime, 0.5e-3);
  EXPECT_LT(r.worstAfterStick, 0.01);
  EXPECT_LT(r.slip, 0.01);
  expectRelative(r.speed, 2.0 / 7.0 * 0.01, 0.05);  // rolls on the surface: v = 2U/7 on a flat belt
  expectBalanced(r);
}

TEST(Roller, SmallFrictionSlides) {
  const double muS = 0.01, t = 2e-3;
  const RollerRun r = particleOnRoller("roller-slide", muS, t);
  EXPECT_LT(r.stickTime, 0.0);
  EXPECT_LT(r.contactSpeed, 0.1 * 0.01);                // well below U = 1 cm/s
  expectRelative(r.speed, muS * g * t, 0.02);           // accelerated by mu_s m g
  expectRelative(r.contactSpeed, 3.5 * muS * g * t, 0.02);  // and spun up by mu_s m g R
  expectBalanced(r);
}

// ---- work of a moving wall -------------------------------------------------------------------

// A plane moving at v = 1 cm/s along +x hits a particle at rest (no gravity): the particle leaves
// at (1 + e) v, the wall's work is what the particle took plus what was dissipated.
TEST(WallWork, MovingPlanePushesAParticle) {
  const double v = 0.01;
  WallScene scene;
  const SpeciesParameters s;
  scene.setup = [&](WallScene& sim) {
    sim.species().add(s);
    sim.setGravity(Vec3::Zero());
    sim.addWall<PlaneWall>(Vec3(1, 0, 0), Vec3::Zero(), Vec3(v, 0, 0));
    sim.particles().add(Vec3(radius + 10e-6, 0, 0), Vec3::Zero(), radius, s.density, 0);
  };
  scene.runFor("plane-work", 1.5e-3);
  const EnergyBudget e = scene.energy();
  const double restitution = normalCollision(s, radius, 0.0).restitution;
  expectRelative(scene.particles().velocity[0].x(), (1.0 + restitution) * v, 0.01);
  EXPECT_GT(e.wallWork, 0.0);
  expectRelative(e.wallWork, e.translational + e.dissipated, 0.01);
  EXPECT_LT(std::abs(e.balance() - scene.start.balance()), 0.01 * e.wallWork);
}

}  // namespace
