// Unit tests of the Hertz family of contact models against closed forms: Hertz's force, energy and
// collision (Johnson 1985), the LIGGGHTS/EDEM damping's restitution, the simplified JKR's pull-off,
// Mindlin's tangential stiffness and Coulomb cap, the constant directional torque, and the E*, G*
// mixing rules. Each model is called directly with a hand-made ContactGeometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Tests/ContactFixture.h"
#include "Species/ContactModels.h"
#include "Species/HertzCollision.h"
#include "Species/PairParameters.h"
#include "Species/SpeciesParameters.h"

namespace dpm {
namespace {

using Hertz = HertzViscoelastic;

// The Al alloy of Chung & Ooi's tests 4 and 6-8 against a rigid wall: E* = E/(1 - nu^2), G* = G/(2 - nu).
PairParameters hertzPair(double e, double muS = 0.0, double muR = 0.0, double cohesion = 0.0) {
  SpeciesParameters s, wall;
  s.youngsModulus = 7e10;
  s.poissonRatio = 0.33;
  s.restitution = e;
  s.slidingFriction = muS;
  s.rollingFriction = muR;
  s.cohesionEnergyDensity = cohesion;
  wall = s;
  wall.youngsModulus = std::numeric_limits<double>::infinity();
  return PairParameters::from(s, s, wall);
}

// against a wall (arm R* - delta/2 on i)
ContactGeometry contact(const Vec3& normal, double overlap, double overlapRate, double reff, double mass) {
  return test::contactAt(normal, overlap, overlapRate, reff, reff - 0.5 * overlap, 0.0, mass);
}

double hertzForce(const PairParameters& p, double overlap, double reff) {
  double damping = 0.0;
  Hertz::History h;
  return Hertz::repulsiveForce(p, contact(Vec3::UnitZ(), overlap, 0.0, reff, 1.0), h, damping);
}

const double kEStar = 7e10 / (1 - 0.33 * 0.33), kGStar = 7e10 / (2 * 1.33) / (2 - 0.33);

TEST(HertzViscoelastic, ForceIsFourThirdsEStarSqrtRDeltaToTheThreeHalvesAndEnergyItsIntegral) {
  const PairParameters p = hertzPair(1.0);
  ASSERT_NEAR(p.effectiveModulus, kEStar, 1e-6 * kEStar);
  const double reff = 2.5e-3;
  for (double d : {1e-9, 3e-7, 8e-6, 2e-5}) {
    const double f = 4.0 / 3.0 * kEStar * std::sqrt(reff) * std::pow(d, 1.5);
    EXPECT_NEAR(hertzForce(p, d, reff), f, 1e-12 * f) << d;
    // the stored energy's derivative is the elastic force (central difference, O(h^2))
    const double h = 1e-4 * d;
    const double dE = (Hertz::elasticEnergy(p, d + h, reff, {}) - Hertz::elasticEnergy(p, d - h, reff, {})) / (2 * h);
    EXPECT_NEAR(dE, f, 1e-6 * f) << d;
    EXPECT_NEAR(Hertz::elasticEnergy(p, d, reff, {}), 0.4 * f * d, 1e-12 * f * d);  // 8/15 E* sqrt(R) d^2.5
  }
  EXPECT_EQ(hertzForce(p, 0.0, reff), 0.0);
  EXPECT_EQ(hertzForce(p, -1e-6, reff), 0.0);
  EXPECT_EQ(Hertz::elasticEnergy(p, -1e-6, reff, {}), 0.0);
}

TEST(HertzViscoelastic, DashpotIsTsujiFormWithoutTensionCutOff) {
  const PairParameters p = hertzPair(0.5);
  const double l = std::log(0.5), beta = l / std::sqrt(l * l + M_PI * M_PI);
  EXPECT_NEAR(p.hertzDampingFactor, -2.0 * std::sqrt(5.0 / 6.0) * beta, 1e-14);
  const double reff = 0.1, mass = 11.3, d = 2e-5;
  const double sn = 2.0 * kEStar * std::sqrt(reff * d), elastic = 2.0 / 3.0 * sn * d;
  for (double rate : {0.2, -0.05, -5.0}) {  // -5 m/s: leaving fast, the dashpot outpulls the spring
    double damping = 0.0;
    Hertz::History h;
    const double f = Hertz::repulsiveForce(p, contact(Vec3::UnitZ(), d, rate, reff, mass), h, damping);
    const double expected = p.hertzDampingFactor * std::sqrt(sn * mass) * rate;
    EXPECT_NEAR(damping, expected, 1e-12 * std::abs(expected)) << rate;
    EXPECT_NEAR(f, elastic + expected, 1e-12 * (elastic + std::abs(expected))) << rate;
  }
  double damping = 0.0;
  Hertz::History h;
  EXPECT_LT(Hertz::repulsiveForce(p, contact(Vec3::UnitZ(), d, -5.0, reff, mass), h, damping), 0.0);  // tension
}

TEST(HertzCollision, MaximumOverlapAndContactTimeAreJohnsonsClosedForms) {
  const double es = 2.5e10, rs = 5e-3, ms = 0.5 * 4.0 / 3.0 * M_PI * 1e-6 * 2800.0, v = 20.0;  // test 1, glass
  const double dmax = hertzMaximumOverlap(es, rs, ms, v);
  // all the kinetic energy stored: m v^2 / 2 = 8/15 E* sqrt(R*) delta_max^2.5
  EXPECT_NEAR(8.0 / 15.0 * es * std::sqrt(rs) * std::pow(dmax, 2.5), 0.5 * ms * v * v, 1e-12 * ms * v * v);
  EXPECT_NEAR(dmax, 274.11e-6, 0.01e-6);  // the note's 274.1 um
  // t_c = 2 (delta_max / v) int_0^1 (1 - x^2.5)^-1/2 dx = 0.8 B(0.4, 0.5) delta_max / v
  const double tc = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * dmax / v;
  EXPECT_NEAR(hertzContactTime(es, rs, ms, v), tc, 1e-7 * tc);
  EXPECT_NEAR(hertzContactTime(es, rs, ms, v), 40.34e-6, 0.01e-6);  // the note's 40.34 us
}

TEST(HertzCollision, RestitutionEqualsTheEGivenWithoutTensionCutOff) {
  // the LIGGGHTS/EDEM factor 2 sqrt(5/6) (-beta) gives back e exactly only when the dashpot may pull
  // at the end of the contact (the Chung & Ooi note, section 3.3), as this law does
  for (double e : {0.2, 0.5, 0.9}) EXPECT_NEAR(hertzRestitution(hertzDampingFactorFor(e)), e, 1e-3) << e;
  EXPECT_NEAR(hertzRestitution(0.0), 1.0, 1e-6);
  // a dashpot too strong for the 1e-3 to be luck: e = 0.5's factor doubled gives far less than 0.5
  EXPECT_LT(hertzRestitution(2.0 * hertzDampingFactorFor(0.5)), 0.3);
}

TEST(SimplifiedJkr, PullOffIsTheLeastOfHertzPlusCohesionAtItsOverlap) {
  const double kc = 2e5, reff = 1e-4;  // J/m^3, m
  const PairParameters p = hertzPair(1.0, 0.0, 0.0, kc);
  auto total = [&](double d) { return hertzForce(p, d, reff) + SimplifiedJkr::force(p, d, reff); };
  const double d0 = SimplifiedJkr::pullOffOverlap(p, reff), f0 = SimplifiedJkr::pullOffForce(p, reff);
  ASSERT_GT(d0, 0.0);
  // the least of the sum by golden-section search over (0, 10 d0), independent of the closed forms' algebra
  double a = 0.0, b = 10.0 * d0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 200; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (total(c) < total(d)) b = d;
    else a = c;
  }
  const double dmin = 0.5 * (a + b);
  EXPECT_NEAR(dmin, d0, 1e-6 * d0);
  EXPECT_NEAR(total(dmin), -f0, 1e-9 * f0);
  EXPECT_NEAR(SimplifiedJkr::force(p, d0, reff), -M_PI * kc * reff * d0, 1e-12 * f0);  // k_c times pi R* delta
  EXPECT_EQ(SimplifiedJkr::force(p, -1e-9, reff), 0.0);  // contact only
  // its energy's derivative is its force
  const double h = 1e-4 * d0;
  EXPECT_NEAR((SimplifiedJkr::energy(p, d0 + h, reff) - SimplifiedJkr::energy(p, d0 - h, reff)) / (2 * h),
              SimplifiedJkr::force(p, d0, reff), 1e-6 * f0);
}

// One Mindlin step from the given spring; returns the tangential force.
Vec3 mindlinStep(const PairParameters& p, const ContactGeometry& g, double repulsive, double dt,
                 MindlinSliding::History& h, ContactResponse& r) {
  MindlinSliding::apply(p, g, repulsive, dt, h, r);
  return r.force - g.normal * g.normal.dot(r.force);
}

TEST(MindlinSliding, StiffnessIsEightGStarSqrtRDeltaBelowTheCap) {
  const PairParameters p = hertzPair(1.0, 0.4);  // e = 1: no tangential dashpot
  ASSERT_NEAR(p.effectiveShearModulus, kGStar, 1e-6 * kGStar);
  const double reff = 0.1, d = 2e-5, dt = 1e-6, v = 1e-4;
  ContactGeometry g = contact(Vec3::UnitZ(), d, 0.0, reff, 11.3);
  test::setSlip(g, Vec3(v, 0.0, 3.0));  // the normal part must be ignored
  MindlinSliding::History h;
  ContactResponse r;
  const Vec3 f = mindlinStep(p, g, hertzForce(p, d, reff), dt, h, r);
  const double st = 8.0 * kGStar * std::sqrt(reff * d);
  EXPECT_NEAR(f.x(), -st * v * dt, 1e-9 * st * v * dt);
  EXPECT_NEAR(f.y(), 0.0, 1e-20);
  EXPECT_NEAR(h.spring.x(), v * dt, 1e-15 * v * dt);
  EXPECT_NEAR(MindlinSliding::energy(p, h), 0.5 * st * v * dt * v * dt, 1e-9 * st * v * dt * v * dt);
  // a torque -arm n x f on the particle
  EXPECT_NEAR((r.torqueI + g.armI * g.normal.cross(f)).norm(), 0.0, 1e-12 * g.armI * f.norm());
}

TEST(MindlinSliding, SpringStepsWithContactVelocityDashpotSeesItsOwn) {
  // --dashpot-velocity predicted: the displacement advances by dt contactVelocity, the dashpot
  // sees dashpotContactVelocity; below the cap f = -S_t v dt - eta_t v_d.
  const PairParameters p = hertzPair(0.5, 0.4);
  const double reff = 0.1, d = 2e-5, dt = 1e-6, mass = 11.3, v = 1e-5;
  ContactGeometry g = contact(Vec3::UnitZ(), d, 0.0, reff, mass);
  g.contactVelocity = Vec3(v, 0, 0);
  g.dashpotContactVelocity = Vec3(0.5 * v, 2.0 * v, 1.0);  // its normal part must be ignored
  MindlinSliding::History h;
  ContactResponse r;
  const Vec3 f = mindlinStep(p, g, hertzForce(p, d, reff), dt, h, r);
  const double st = 8.0 * kGStar * std::sqrt(reff * d), eta = p.hertzDampingFactor * std::sqrt(st * mass);
  const Vec3 expected = -st * Vec3(v * dt, 0, 0) - eta * Vec3(0.5 * v, 2.0 * v, 0);
  ASSERT_LT(expected.norm(), 0.4 * hertzForce(p, d, reff));  // below the cap
  EXPECT_NEAR((f - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_NEAR((h.spring - Vec3(v * dt, 0, 0)).norm(), 0.0, 1e-15 * v * dt);
}

TEST(MindlinSliding, CoulombCapAtMuFnAndSpringAloneAtTheLimit) {
  const PairParameters p = hertzPair(0.5, 0.4);  // e = 0.5: a strong tangential dashpot
  const double reff = 0.1, d = 2e-5, dt = 1e-6, mass = 11.3;
  const double fn = hertzForce(p, d, reff), st = 8.0 * kGStar * std::sqrt(reff * d);
  ContactGeometry g = contact(Vec3(0, 1, 1), d, 0.0, reff, mass);
  const Vec3 t = Vec3(1, 0, 0);
  test::setSlip(g, 0.7 * t);  // eta_t v = 1.2e4 N, far above the limit mu f_n = 1.2 kN
  MindlinSliding::History h;
  for (int k = 0; k < 3; ++k) {
    ContactResponse r;
    const Vec3 f = mindlinStep(p, g, fn, dt, h, r);
    EXPECT_NEAR(f.norm(), 0.4 * fn, 1e-12 * fn) << k;             // at the cap
    EXPECT_NEAR(f.normalized().dot(-t), 1.0, 1e-12) << k;           // against the slip
    EXPECT_NEAR((-st * h.spring - f).norm(), 0.0, 1e-9 * fn) << k;  // the spring alone gives the limit
  }
  // a slip that slows but goes on stays at the cap against it (Luding's rule, which keeps the dashpot
  // in the spring, leaves the spring pointing against the slip: here it would push with the slip)
  test::setSlip(g, 0.35 * t);
  ContactResponse r;
  const Vec3 slowed = mindlinStep(p, g, fn, dt, h, r);
  EXPECT_NEAR(slowed.norm(), 0.4 * fn, 1e-12 * fn);
  EXPECT_NEAR(slowed.normalized().dot(-t), 1.0, 1e-12);
  // no friction while the normal dashpot pulls (f_n < 0): the spring is released
  ContactResponse pulled;
  EXPECT_EQ(mindlinStep(p, g, -0.1 * fn, dt, h, pulled).norm(), 0.0);
  EXPECT_EQ(h.spring.norm(), 0.0);
  EXPECT_GT(pulled.dissipated, 0.0);  // its energy counted as dissipated
}

TEST(MindlinSliding, ElasticForceFallsToZeroWithTheOverlap) {
  // a given tangential displacement s: -S_t s with S_t ~ sqrt(delta) (not a force left over from a
  // larger contact), until the cap mu f_n ~ delta^1.5 takes over
  const PairParameters p = hertzPair(1.0, 10.0);
  const double reff = 0.1, s = 1e-8;
  double previous = std::numeric_limits<double>::infinity();
  int belowCap = 0;
  for (double d : {2e-5, 2e-7, 2e-9, 2e-11, 2e-13}) {
    MindlinSliding::History h;
    h.spring = Vec3(s, 0, 0);
    ContactResponse r;
    const Vec3 f = mindlinStep(p, contact(Vec3::UnitZ(), d, 0.0, reff, 11.3), hertzForce(p, d, reff), 1e-6, h, r);
    const double st = 8.0 * kGStar * std::sqrt(reff * d);
    if (st * s < 10.0 * hertzForce(p, d, reff)) {
      ++belowCap;
      EXPECT_NEAR(f.norm(), st * s, 1e-9 * st * s) << d;
      EXPECT_NEAR(MindlinSliding::energy(p, h), 0.5 * st * s * s, 1e-9 * st * s * s) << d;
    }
    EXPECT_LT(f.norm(), previous) << d;
    previous = f.norm();
  }
  EXPECT_EQ(belowCap, 3);
  EXPECT_LT(previous, 1e-7 * 8.0 * kGStar * std::sqrt(reff * 2e-5) * s);  // 3e-8 N of 1.8 N
}

TEST(RollingConstantTorque, TorqueIsMuRFnRStarAgainstTheRollingSpin) {
  const PairParameters p = hertzPair(1.0, 0.0, 0.05);
  const double reff = 0.05, d = 1e-5;
  const Vec3 n = Vec3(1, 2, 3).normalized();
  ContactGeometry g = contact(n, d, 0.0, reff, 1.0);
  const Vec3 rolling = Vec3(3, -1, 2) - n * n.dot(Vec3(3, -1, 2));
  test::setSpin(g, rolling + 40.0 * n);  // plus a twist about n, which must not count
  ContactLaw<Hertz, NoSliding, RollingConstantTorque>::History h;
  ContactResponse r;
  ContactLaw<Hertz, NoSliding, RollingConstantTorque>::respond(p, g, 1e-7, h, r);
  const double fn = hertzForce(p, d, reff), m = 0.05 * fn * reff;
  EXPECT_NEAR(r.torqueI.norm(), m, 1e-12 * m);
  EXPECT_NEAR(r.torqueI.normalized().dot(-rolling.normalized()), 1.0, 1e-12);
  EXPECT_NEAR((r.torqueI + r.torqueJ).norm(), 0.0, 1e-14 * m);
  EXPECT_NEAR((r.rollingTorque - r.torqueI).norm(), 0.0, 1e-14 * m);
  EXPECT_NEAR((r.force - fn * n).norm(), 0.0, 1e-12 * fn);  // a torque only
  // pure twist: no torque
  test::setSpin(g, 40.0 * n);
  ContactResponse twist;
  ContactLaw<Hertz, NoSliding, RollingConstantTorque>::respond(p, g, 1e-7, h, twist);
  EXPECT_NEAR(twist.torqueI.norm(), 0.0, 1e-12 * m);
  // a velocity-dependent torque: its direction comes from the spin the dashpots see
  g.relativeSpin = rolling;
  g.dashpotSpin = -rolling;
  ContactResponse reversed;
  ContactLaw<Hertz, NoSliding, RollingConstantTorque>::respond(p, g, 1e-7, h, reversed);
  EXPECT_NEAR(reversed.torqueI.normalized().dot(rolling.normalized()), 1.0, 1e-12);
}

TEST(PairParameters, EStarAndGStarMixTheTwoMaterialsAndARigidWallAddsNoCompliance) {
  SpeciesParameters al, nylon, wall;
  al.youngsModulus = 7e10, al.poissonRatio = 0.33;
  nylon.youngsModulus = 2.5e9, nylon.poissonRatio = 0.4;
  wall.youngsModulus = std::numeric_limits<double>::infinity(), wall.poissonRatio = 0.1;
  const double gAl = 7e10 / 2.66, gNylon = 2.5e9 / 2.8;
  const PairParameters p = PairParameters::from(al, al, nylon);
  const double es = 1.0 / ((1 - 0.33 * 0.33) / 7e10 + (1 - 0.4 * 0.4) / 2.5e9);
  const double gs = 1.0 / ((2 - 0.33) / gAl + (2 - 0.4) / gNylon);
  EXPECT_NEAR(p.effectiveModulus, es, 1e-12 * es);
  EXPECT_NEAR(p.effectiveShearModulus, gs, 1e-12 * gs);
  const PairParameters q = PairParameters::from(al, nylon, al);  // symmetric
  EXPECT_NEAR(q.effectiveModulus, es, 1e-12 * es);
  EXPECT_NEAR(q.effectiveShearModulus, gs, 1e-12 * gs);
  const PairParameters w = PairParameters::from(al, al, wall);  // E = inf: only the sphere deforms
  EXPECT_NEAR(w.effectiveModulus, 7e10 / (1 - 0.33 * 0.33), 1e-3);
  EXPECT_NEAR(w.effectiveShearModulus, gAl / (2 - 0.33), 1e-3);
  const PairParameters same = PairParameters::from(al);  // two equal spheres: half of that
  EXPECT_NEAR(same.effectiveModulus, 0.5 * 7e10 / (1 - 0.33 * 0.33), 1e-3);
  EXPECT_NEAR(same.effectiveShearModulus, 0.5 * gAl / (2 - 0.33), 1e-3);
}

}  // namespace
}  // namespace dpm
