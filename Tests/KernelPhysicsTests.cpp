// The Kernel's physics against closed forms, in-process with small scenes: restitution and contact
// duration of the linear spring-dashpot, sliding onset on an incline, the 5/7 rule, rolling
// resistance, adhesive pull-off and static overlap. Each test states its tolerance and why.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "Species/HertzCollision.h"
#include "Species/PairParameters.h"
#include "Tests/TestScene.h"

namespace dpm {
namespace {

using test::Scene;
using test::gravity;
using test::mass;
using test::makeSpecies;

struct Collision {
  double restitution, duration;  // relative to the closed forms' e and t_c: measured / expected
  double mapRestitution;         // e of the same collision through the scheme written out in 1D
};

// Restitution of a head-on collision at speed v through the Kernel's scheme written out for the
// overlap d of a pair of effective mass m: kick-drift-kick, the force -(k d + eta u) evaluated
// after the drift with the half-step rate u (--dashpot-velocity predicted: u + dt/2 f_old/m), and
// acting while d > 0.
double kickDriftKickRestitution(double k, double eta, double m, double v, double dt, double gap,
                                bool predicted = false) {
  double d = -gap, u = v, f = 0.0;
  bool touched = false;
  for (int n = 0; n < 1000000; ++n) {
    u += 0.5 * dt * f / m;
    d += dt * u;
    const double seen = predicted ? u + 0.5 * dt * f / m : u;
    f = d > 0.0 ? -(k * d + eta * seen) : 0.0;
    u += 0.5 * dt * f / m;
    if (d > 0.0) touched = true;
    else if (touched) break;
  }
  return -u / v;
}

// Head-on collision at 0.1 m/s of a sphere of radius 20 um with a sphere of 14 um at rest (or with
// the wall z = 0), no gravity; the species gives the pair collision time tc and restitution e, and
// the time step is `ratio` tc. `phase` (0..1) sets where in a step the contact begins.
Collision collide(bool wall, double e, double ratio, double phase, const std::string& name,
                  const std::string& dashpots = "half-step") {
  const double r1 = 20e-6, r2 = 14e-6, speed = 0.1, tc = 2e-5;
  const double mEff = wall ? mass(r1) : mass(r1) * mass(r2) / (mass(r1) + mass(r2));
  const double dt = ratio * tc, gap = (10.0 + phase) * speed * dt;  // the gap closes in 10 + phase steps
  const SpeciesParameters sp = makeSpecies(tc, e, mEff);
  Scene s;
  test::ContactWatch watch;
  s.setup = [&](Scene& sc) {
    sc.species().add(sp);
    sc.setGravity(Vec3::Zero());
    if (wall) {
      sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
      sc.particles().add(Vec3(0, 0, r1 + gap), Vec3(0, 0, -speed), r1, test::density, 0);
    } else {
      sc.particles().add(Vec3::Zero(), Vec3::Zero(), r2, test::density, 0);
      sc.particles().add(Vec3(0, 0, r1 + r2 + gap), Vec3(0, 0, -speed), r1, test::density, 0);
    }
  };
  auto relative = [wall](Scene& sc) {
    const ParticleStore& p = sc.particles();
    return wall ? p.velocity[0].z() : p.velocity[1].z() - p.velocity[0].z();
  };
  auto overlap = [wall](Scene& sc) {
    const ParticleStore& p = sc.particles();
    return wall ? p.radius[0] - p.position[0].z() : p.radius[0] + p.radius[1] - (p.position[1] - p.position[0]).norm();
  };
  s.after = [&](Scene& sc) { watch.observe(sc.time(), overlap(sc)); };
  s.proceed = [&](Scene&) { return !watch.over(); };  // no force acts once the overlap is <= 0
  s.run(name, 10 * tc, {"--time-step", test::number(dt), "--dashpot-velocity", dashpots});
  return {relative(s) / speed / e, watch.duration() / tc,
          kickDriftKickRestitution(sp.normalStiffness, sp.normalDamping, mEff, speed, dt, gap,
                                   dashpots == "predicted")};
}

TEST(KernelPhysics, CollisionFollowsTheKickDriftKickSchemeExactly) {
  // The Kernel reproduces its documented scheme (written out in 1D above) to rounding, for a pair
  // and for the wall, including the contact's start and end inside a step, with either dashpot
  // velocity: tolerance 1e-9.
  for (const std::string dashpots : {"half-step", "predicted"}) {
    double worst = 0.0;
    for (bool wall : {false, true})
      for (double e : {0.2, 0.5, 0.9})
        for (double phase : {0.1, 0.8}) {
          const Collision c = collide(wall, e, 0.02, phase, "scheme", dashpots);
          worst = std::max(worst, std::abs(c.restitution * e / c.mapRestitution - 1.0));
          EXPECT_NEAR(c.restitution * e, c.mapRestitution, 1e-9 * e)
              << (wall ? "wall" : "pair") << " e = " << e << ", " << dashpots;
        }
    std::cout << "Kernel against the 1D scheme (" << dashpots << "): largest relative difference of e " << worst
              << "\n";
  }
}

// The mean over `phases` phases of the contact's start within a step of e_sim/e - 1.
double meanRestitutionError(bool wall, double e, double ratio, const std::string& dashpots, int phases = 16) {
  double sum = 0.0;
  for (int k = 0; k < phases; ++k) sum += collide(wall, e, ratio, (k + 0.5) / phases, "order", dashpots).restitution - 1.0;
  return sum / phases;
}

TEST(KernelPhysics, PredictedDashpotsMakeTheRestitutionSecondOrder) {
  // The restitution error averaged over 16 phases of the contact's start within a step (a single
  // collision keeps an error of first order from the dashpot force's jump to 0 at the end of the
  // contact, of either sign with the phase: see the test below). From t_c/50 to t_c/200 the mean
  // error must fall at least 9-fold with --dashpot-velocity predicted (second order: 16; measured
  // 54 for e = 0.2, 16 for e = 0.9), while the default half-step dashpots fall about 4-fold (first
  // order; measured 4.1 and 4.7): below 6-fold, so that the test tells the two apart. From t_c/20
  // to t_c/50 (second order: 6.25, first: 2.5) at least 4-fold with predicted dashpots (measured
  // 5.4 and 6.1).
  for (bool wall : {false, true})
    for (double e : {0.2, 0.9}) {
      const std::string label = std::string(wall ? "wall" : "pair") + " e = " + test::number(e);
      double predicted[3], halfStep[3];
      const double ratios[3] = {0.05, 0.02, 0.005};
      for (int k = 0; k < 3; ++k) {
        predicted[k] = meanRestitutionError(wall, e, ratios[k], "predicted");
        halfStep[k] = meanRestitutionError(wall, e, ratios[k], "half-step");
      }
      std::cout << label << ": mean relative error of e at t_c/20, /50, /200: predicted " << predicted[0] << ", "
                << predicted[1] << ", " << predicted[2] << " (ratios " << predicted[0] / predicted[1] << ", "
                << predicted[1] / predicted[2] << "); half-step " << halfStep[0] << ", " << halfStep[1] << ", "
                << halfStep[2] << " (ratios " << halfStep[0] / halfStep[1] << ", " << halfStep[1] / halfStep[2]
                << ")\n";
      EXPECT_GT(std::abs(predicted[1] / predicted[2]), 9.0) << label;
      EXPECT_GT(std::abs(predicted[0] / predicted[1]), 4.0) << label;
      EXPECT_LT(std::abs(halfStep[1] / halfStep[2]), 6.0) << label;
    }
}

TEST(KernelPhysics, RestitutionAndContactDurationMatchClosedForm) {
  // e = exp(-g t_c) and t_c = pi / sqrt(w0^2 - g^2), measured over 8 phases of the contact's start
  // within a step. The scheme is of first order here: the dashpot force jumps from -eta u to 0
  // when the overlap returns to zero, and the last step applies it for a whole step; this costs
  // up to 2 g dt = 2 |ln e| dt/t_c of e. Tolerances: |e_sim/e - 1| <= 2.5 |ln e| dt/t_c (measured
  // coefficient up to 2.3), which is within the expected 0.5% only for e = 0.9 at t_c/50 (0.4%);
  // |t_c,sim - t_c| <= 0.8 dt (measured up to 0.62 dt). From t_c/50 to t_c/200 the worst errors
  // must fall at least 3-fold (measured: 4-fold for e <= 0.5, 4 to 45-fold for e = 0.9).
  for (bool wall : {false, true})
    for (double e : {0.2, 0.5, 0.9}) {
      const std::string label = std::string(wall ? "wall" : "pair") + " e = " + test::number(e);
      double worstE[2] = {0, 0}, worstT[2] = {0, 0};
      const double ratios[2] = {0.02, 0.005};
      for (int k = 0; k < 2; ++k)
        for (int phase = 0; phase < 8; ++phase) {
          const Collision c = collide(wall, e, ratios[k], phase / 8.0, "restitution");
          worstE[k] = std::max(worstE[k], std::abs(c.restitution - 1.0));
          worstT[k] = std::max(worstT[k], std::abs(c.duration - 1.0));
        }
      std::cout << label << ": worst relative error of e " << worstE[0] << " (dt = t_c/50), " << worstE[1]
                << " (t_c/200); of t_c " << worstT[0] << ", " << worstT[1] << "\n";
      for (int k = 0; k < 2; ++k) {
        EXPECT_LT(worstE[k], 2.5 * std::abs(std::log(e)) * ratios[k]) << label << " dt/t_c = " << ratios[k];
        EXPECT_LT(worstT[k], 0.8 * ratios[k]) << label << " dt/t_c = " << ratios[k];
      }
      EXPECT_LT(worstE[1], worstE[0] / 3.0) << label;
      EXPECT_LT(worstT[1], worstT[0] / 3.0) << label;
      if (e >= 0.9) {
        EXPECT_LT(worstE[0], 5e-3) << label;
      }
    }
}

// Head-on Hertz collision of two equal spheres (R = 20 um, E = 1e7 Pa, nu = 0.3) at 0.1 m/s, the
// dashpot made for restitution e: e_sim / e_Hertz - 1, with e_Hertz the damped Hertz contact's
// restitution (hertzRestitution), at dt = ratio t_c (t_c: the undamped Hertz contact time) and
// with the contact's start at `phase` within a step.
double hertzRestitutionError(double e, double ratio, double phase, const std::string& dashpots) {
  const double r = 20e-6, speed = 0.1;
  SpeciesParameters sp;
  sp.density = test::density;
  sp.youngsModulus = 1e7;
  sp.poissonRatio = 0.3;
  sp.restitution = e;
  const PairParameters pair = PairParameters::from(sp);
  const double tc = hertzContactTime(pair.effectiveModulus, 0.5 * r, 0.5 * mass(r), speed), dt = ratio * tc;
  const double gap = (10.0 + phase) * speed * dt;
  Scene s;
  test::ContactWatch watch;
  s.setup = [&](Scene& sc) {
    sc.species().add(sp);
    sc.setGravity(Vec3::Zero());
    sc.particles().add(Vec3::Zero(), Vec3::Zero(), r, test::density, 0);
    sc.particles().add(Vec3(0, 0, 2 * r + gap), Vec3(0, 0, -speed), r, test::density, 0);
  };
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    watch.observe(sc.time(), 2 * r - (p.position[1] - p.position[0]).norm());
  };
  s.proceed = [&](Scene&) { return !watch.over(); };
  s.run("hertz_order", 10 * tc,
        {"--normal", "hertz", "--impact-speed", "0.1", "--time-step", test::number(dt), "--dashpot-velocity", dashpots});
  const ParticleStore& p = s.particles();
  return (p.velocity[1].z() - p.velocity[0].z()) / speed / hertzRestitution(pair.hertzDampingFactor) - 1.0;
}

TEST(KernelPhysics, PredictedDashpotsShrinkTheHertzRestitutionBias) {
  // The Hertz dashpot (Tsuji's form) with either dashpot velocity, e = 0.2, the error of e averaged
  // over 16 starts at t_c/50 and t_c/200 (measured: half-step -2.2e-2 and -5.4e-3, first order;
  // predicted -2.0e-3 and -2.5e-4, an order of about 1.5, not 2: the Tsuji dashpot grows as
  // delta^1/4 d(delta)/dt, which is not smooth where the contact begins and ends). With predicted
  // dashpots the mean error must be below a sixth of the default's at t_c/50 and a tenth at
  // t_c/200, and fall more than 4-fold (first order) between them.
  double predicted[2] = {0, 0}, halfStep[2] = {0, 0};
  const double ratios[2] = {0.02, 0.005};
  for (int k = 0; k < 2; ++k)
    for (int phase = 0; phase < 16; ++phase) {
      predicted[k] += hertzRestitutionError(0.2, ratios[k], (phase + 0.5) / 16, "predicted") / 16;
      halfStep[k] += hertzRestitutionError(0.2, ratios[k], (phase + 0.5) / 16, "half-step") / 16;
    }
  std::cout << "Hertz e = 0.2: mean relative error of e at t_c/50, /200: predicted " << predicted[0] << ", "
            << predicted[1] << " (ratio " << predicted[0] / predicted[1] << "); half-step " << halfStep[0] << ", "
            << halfStep[1] << " (ratio " << halfStep[0] / halfStep[1] << ")\n";
  EXPECT_LT(std::abs(predicted[0]), std::abs(halfStep[0]) / 6.0);
  EXPECT_LT(std::abs(predicted[1]), std::abs(halfStep[1]) / 10.0);
  EXPECT_GT(std::abs(predicted[0] / predicted[1]), 5.0);
}

// A sphere (R = 20 um) at rest on a plane inclined by theta, mu_s = 0.2 (tan theta_c = 3.5 mu_s =
// 0.7, theta_c = 35 deg), no rolling friction. The acceleration is measured between 0.2 ms (after
// the sliding spring has settled) and 2.2 ms.
struct InclineResult {
  double acceleration, angularAcceleration;
};
InclineResult incline(double thetaDeg, const std::string& name) {
  const double r = 20e-6, tc = 2e-5, mu = 0.2, t1 = 2e-4, t2 = 2.2e-3, theta = thetaDeg * M_PI / 180.0;
  Scene s;
  double v1 = NAN, w1 = NAN, v2 = NAN, w2 = NAN, time1 = 0, time2 = 0;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(tc, 0.5, mass(r), mu);
    sc.species().add(sp);
    sc.setGravity(gravity * Vec3(std::sin(theta), 0, -std::cos(theta)));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    const double overlap = mass(r) * gravity * std::cos(theta) / sp.normalStiffness;
    sc.particles().add(Vec3(0, 0, r - overlap), Vec3::Zero(), r, test::density, 0);
  };
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    if (std::isnan(v1) && sc.time() >= t1) v1 = p.velocity[0].x(), w1 = p.angularVelocity[0].y(), time1 = sc.time();
    if (std::isnan(v2) && sc.time() >= t2) v2 = p.velocity[0].x(), w2 = p.angularVelocity[0].y(), time2 = sc.time();
  };
  s.run(name, t2 + 1e-6);
  return {(v2 - v1) / (time2 - time1), (w2 - w1) / (time2 - time1)};
}

TEST(KernelPhysics, InclineRollsBelowAndSlidesAboveTanThetaOf3p5MuS) {
  // Tolerance 1e-4 relative on both accelerations (measured: below 1e-5).
  const double r = 20e-6, mu = 0.2;
  for (double deg : {25.0, 32.0}) {  // tan = 0.47, 0.62 < 0.7: rolls without slip, a = 5/7 g sin
    const InclineResult res = incline(deg, "incline_roll");
    const double th = deg * M_PI / 180.0, a = 5.0 / 7.0 * gravity * std::sin(th);
    std::cout << deg << " deg (rolls): relative error of a " << res.acceleration / a - 1 << "\n";
    EXPECT_NEAR(res.acceleration, a, 1e-4 * a) << deg;
    EXPECT_NEAR(res.angularAcceleration * r, a, 1e-4 * a) << deg;  // no slip
  }
  for (double deg : {38.0, 45.0}) {  // tan = 0.78, 1 > 0.7: slides, a = g (sin - mu cos)
    const InclineResult res = incline(deg, "incline_slide");
    const double th = deg * M_PI / 180.0, a = gravity * (std::sin(th) - mu * std::cos(th));
    const double alpha = 2.5 * mu * gravity * std::cos(th) / r;  // friction torque mu m g cos R / (2/5 m R^2)
    std::cout << deg << " deg (slides): relative error of a " << res.acceleration / a - 1 << ", of alpha "
              << res.angularAcceleration / alpha - 1 << "\n";
    EXPECT_NEAR(res.acceleration, a, 1e-4 * a) << deg;
    EXPECT_NEAR(res.angularAcceleration, alpha, 1e-4 * alpha) << deg;
  }
}

TEST(KernelPhysics, SlidingSphereEndsRollingAtFiveSeventhsAfterTwoV0Over7MuG) {
  // A sphere launched at v0 = 1 cm/s without spin on a flat plane, mu_s = 0.3: slip stops at
  // t = 2 v0 / (7 mu g) = 0.97 ms, then it rolls at 5/7 v0. Tolerance: 1e-3 on the time (the
  // crossing is interpolated between steps; measured 1e-4), 1e-4 on the final speed (angular
  // momentum about the contact point is conserved up to the arm R - delta/2; measured 5e-6).
  const double r = 20e-6, v0 = 0.01, mu = 0.3, tRoll = 2 * v0 / (7 * mu * gravity);
  Scene s;
  test::ZeroCrossing slip;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(2e-5, 0.5, mass(r), mu);
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    sc.particles().add(Vec3(0, 0, r - mass(r) * gravity / sp.normalStiffness), Vec3(v0, 0, 0), r, test::density, 0);
  };
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    slip.observe(sc.time(), p.velocity[0].x() - p.angularVelocity[0].y() * r);
  };
  s.run("five_sevenths", 2.5 * tRoll);
  const ParticleStore& p = s.particles();
  std::cout << "5/7 rule: relative error of the time to roll " << slip.time / tRoll - 1 << ", of the final speed "
            << p.velocity[0].x() / (5.0 / 7.0 * v0) - 1 << "\n";
  ASSERT_TRUE(slip.found());
  EXPECT_NEAR(slip.time, tRoll, 1e-3 * tRoll);
  EXPECT_NEAR(p.velocity[0].x(), 5.0 / 7.0 * v0, 1e-4 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(p.angularVelocity[0].y() * r, 5.0 / 7.0 * v0, 1e-4 * 5.0 / 7.0 * v0);
}

TEST(KernelPhysics, RollingResistanceDeceleratesAtTenSeventhsMuRG) {
  // A sphere rolling without slip at v0 = 5 mm/s, mu_r = 0.1, mu_s = 0.5: the rolling torque
  // 2 R mu_r m g gives a = 10/7 mu_r g and a distance to rest v0^2 / (2 a). Tolerance 1e-3 on the
  // distance and the time (measured: below 1e-5).
  const double r = 20e-6, v0 = 5e-3, muR = 0.1, a = 10.0 / 7.0 * muR * gravity;
  Scene s;
  test::ZeroCrossing rest;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(2e-5, 0.5, mass(r), 0.5, muR);
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    sc.particles().add(Vec3(0, 0, r - mass(r) * gravity / sp.normalStiffness), Vec3(v0, 0, 0), r, test::density, 0,
                       Vec3(0, v0 / r, 0));
  };
  s.after = [&](Scene& sc) { rest.observe(sc.time(), sc.particles().velocity[0].x(), sc.particles().position[0].x()); };
  s.proceed = [&](Scene&) { return !rest.found(); };
  s.run("rolling_resistance", 2.0 * v0 / a);
  ASSERT_TRUE(rest.found());
  const double distance = v0 * v0 / (2 * a), time = v0 / a;
  std::cout << "rolling resistance: relative error of the distance to rest " << rest.companion / distance - 1
            << ", of the time " << rest.time / time - 1 << "\n";
  EXPECT_NEAR(rest.companion, distance, 1e-3 * distance);
  EXPECT_NEAR(rest.time, time, 1e-3 * time);
}

// A sphere (R = 20 um, gamma = 1e-4 J/m^2) on the wall z = 0, pulled away by a gravity that grows
// from 0.95 f_max/m at 1% of f_max per ms, with the f_max rule `rule` (--adhesion-force-max) and
// the median radius `medianRadius` (0: that of the particle). Returns the pulls at which the overlap
// reached zero and the sphere left the adhesion range, relative to the closed form f_max.
std::pair<double, double> pullOff(const std::string& rule, double fmax, double medianRadius) {
  const double r = 20e-6, gamma = 1e-4, rate = 10.0;  // f_max per second
  Scene s;
  double range = 0.0, pullAtZero = NAN, pullAtRange = NAN;
  auto pull = [&](double t) { return fmax * (0.95 + rate * t); };
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(2e-5, 0.5, mass(r), 0.0, 0.0, gamma);
    sc.species().add(sp);
    if (medianRadius > 0.0) sc.setRadiiForTimeStep(medianRadius, medianRadius, r);
    range = fmax / sp.adhesionStiffness;
    sc.setGravity(Vec3(0, 0, pull(0.0) / mass(r)));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    sc.particles().add(Vec3(0, 0, r - (fmax - pull(0.0)) / sp.normalStiffness), Vec3::Zero(), r, test::density, 0);
  };
  s.before = [&](Scene& sc) { sc.setGravity(Vec3(0, 0, pull(sc.time()) / mass(r))); };
  s.after = [&](Scene& sc) {
    const double overlap = r - sc.particles().position[0].z();
    if (std::isnan(pullAtZero) && overlap <= 0.0) pullAtZero = pull(sc.time());
    if (std::isnan(pullAtRange) && overlap <= -range) pullAtRange = pull(sc.time());
  };
  s.proceed = [&](Scene&) { return std::isnan(pullAtRange); };
  s.run("pull_off_" + rule, 0.2 / rate, {"--adhesion-force-max", rule});
  return {pullAtZero / fmax, pullAtRange / fmax};
}

TEST(KernelPhysics, AdhesivePullOffAtThreeHalvesPiGammaR) {
  // f_max = 3/2 pi gamma R = 9.4 nN = 6.5 m g against the wall (R_eff = R). Quasi-statically the
  // overlap (f_max - pull)/k_n reaches zero at pull = f_max, beyond which the adhesion weakens and
  // the sphere leaves. Tolerances: 1e-3 on the pull at zero overlap, 3e-3 on the pull at which it
  // leaves the adhesion range (it lags the ramp by the time it takes to cross the range).
  const auto [atZero, atRange] = pullOff("pair", 1.5 * M_PI * 1e-4 * 20e-6, 0.0);
  std::cout << "pull-off: relative error of the pull at zero overlap " << atZero - 1
            << ", at the end of the adhesion range " << atRange - 1 << "\n";
  ASSERT_FALSE(std::isnan(atRange)) << "the sphere never came off";
  EXPECT_NEAR(atZero, 1.0, 1e-3);
  EXPECT_NEAR(atRange, 1.0, 3e-3);
  EXPECT_GT(atRange, atZero);
}

TEST(KernelPhysics, AdhesivePullOffWithTheSpeciesForceOfTheMedianPair) {
  // --adhesion-force-max species with a median radius of 10 um (D50 = 20 um): f_max is that of the
  // D50 pair, 3/2 pi gamma D50/4 = 2.4 nN, also against the wall, a quarter of the 20 um sphere's
  // own (the pull-off of the per-pair rule, the test above). The same tolerances.
  const double fmax = 1.5 * M_PI * 1e-4 * 5e-6;
  const auto [atZero, atRange] = pullOff("species", fmax, 10e-6);
  std::cout << "pull-off (species f_max): relative error at zero overlap " << atZero - 1 << ", at the range "
            << atRange - 1 << "\n";
  ASSERT_FALSE(std::isnan(atRange)) << "the sphere never came off";
  EXPECT_NEAR(atZero, 1.0, 1e-3);
  EXPECT_NEAR(atRange, 1.0, 3e-3);
  // the same sphere and ramp (up to 1.15 times this f_max) with the per-pair f_max, 4 times larger:
  // it stays in contact
  const auto [pairAtZero, pairAtRange] = pullOff("pair", fmax, 10e-6);
  EXPECT_TRUE(std::isnan(pairAtZero));
  (void)pairAtRange;
}

TEST(KernelPhysics, RestingAdhesiveSphereHasStaticOverlapOfWeightPlusPullOff) {
  // Released at zero overlap, the damped sphere settles at (m g + f_max)/k_n. After 60 t_c (e = 0.5)
  // the oscillation has decayed by 2^-60, so the tolerance is 1e-9 relative (measured 2e-12).
  const double r = 20e-6, gamma = 1e-4, fmax = 1.5 * M_PI * gamma * r, tc = 2e-5;
  Scene s;
  double kn = 0.0;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(tc, 0.5, mass(r), 0.3, 0.05, gamma);
    kn = sp.normalStiffness;
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    sc.particles().add(Vec3(0, 0, r), Vec3::Zero(), r, test::density, 0);
  };
  s.run("static_overlap", 60 * tc);
  const double expected = (mass(r) * gravity + fmax) / kn, overlap = r - s.particles().position[0].z();
  std::cout << "static adhesive overlap: relative error " << overlap / expected - 1 << "\n";
  EXPECT_NEAR(overlap, expected, 1e-9 * expected);
}

}  // namespace
}  // namespace dpm
