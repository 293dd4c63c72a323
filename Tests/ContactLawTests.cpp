// Unit tests of the paper's contact-law models against closed forms: each is called directly
// through ContactLaw<...>::respond with a hand-made ContactGeometry, no Simulation involved.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "Tests/ContactFixture.h"
#include "Species/ContactModels.h"
#include "Species/PairParameters.h"
#include "Species/SpeciesTable.h"
#include "Species/SpeciesParameters.h"

namespace dpm {
namespace {

using LV = LinearViscoelastic;
using SF = SlidingFriction;
using RF = RollingFriction;
using RA = ReversibleAdhesion;

// respond() with the sliding and rolling springs given apart (null: the law has none or they are 0).
template <class Law>
void respond(const PairParameters& p, const ContactGeometry& g, double dt, Vec3* sliding, Vec3* rolling,
             ContactResponse& r, AdhesionRangeSprings springs = AdhesionRangeSprings::drop) {
  typename Law::History h;
  if constexpr (Law::sliding) h.tangential.spring = sliding ? *sliding : Vec3::Zero();
  if constexpr (Law::rolling) h.rolling.spring = rolling ? *rolling : Vec3::Zero();
  if (springs == AdhesionRangeSprings::freeze) Law::template respond<AdhesionRangeSprings::freeze>(p, g, dt, h, r);
  else Law::respond(p, g, dt, h, r);
  if constexpr (Law::sliding) if (sliding) *sliding = h.tangential.spring;
  if constexpr (Law::rolling) if (rolling) *rolling = h.rolling.spring;
}
template <class Law>
double storedEnergy(const PairParameters& p, double overlap, double reff) {
  return Law::storedEnergy(p, overlap, reff, typename Law::History());
}

// Table 1 constants (k_n = 2.2, eta_n = 3.3e-6 and the 2/7, 2/5, 1/2 ratios) with the given effects.
PairParameters pairWith(double muS, double muR, double gamma) {
  SpeciesParameters s;
  s.slidingFriction = muS;
  s.rollingFriction = muR;
  s.surfaceEnergy = gamma;
  return PairParameters::from(s);
}

// an equal pair: R_i = R_j = 2 R_eff
ContactGeometry touching(const Vec3& normal, double overlap, double overlapRate, double reff) {
  return test::contactAt(normal, overlap, overlapRate, reff, 2.0 * reff - 0.5 * overlap, 2.0 * reff - 0.5 * overlap);
}

TEST(LinearViscoelastic, ForceIsSpringPlusDashpotWithoutTensionCutoff) {
  const PairParameters p = pairWith(0, 0, 0);
  const Vec3 n = Vec3(1, -2, 2) / 3.0;
  for (double rate : {0.0, 0.01, -0.01, -0.5}) {  // -0.5: the dashpot outweighs the spring (tension)
    const ContactGeometry g = touching(n, 1e-7, rate, 1e-5);
    ContactResponse r;
    respond<ContactLaw<LV>>(p, g, 1e-7, nullptr, nullptr, r);
    const double expected = 2.2 * 1e-7 + 3.3e-6 * rate;
    EXPECT_NEAR(r.force.dot(n), expected, 1e-14 * std::abs(expected) + 1e-30) << "rate " << rate;
    EXPECT_NEAR((r.force - r.force.dot(n) * n).norm(), 0.0, 1e-14 * std::abs(expected));
    // the dashpot is the non-conservative part (the Kernel books its work); no spring released energy
    EXPECT_NEAR((r.nonConservativeForce - 3.3e-6 * rate * n).norm(), 0.0, 1e-14 * 3.3e-6 * std::abs(rate) + 1e-30);
    EXPECT_EQ(r.dissipated, 0.0);
    EXPECT_EQ(r.torqueI.norm(), 0.0);
  }
  // not touching: no force at all, whatever the approach speed
  ContactResponse r;
  respond<ContactLaw<LV>>(p, touching(n, -1e-9, 0.3, 1e-5), 1e-7, nullptr, nullptr, r);
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_NEAR(LV::elasticEnergy(p, 2e-7, 1e-5, LV::History()), 0.5 * 2.2 * 4e-14, 1e-15 * 4.4e-14);
}

// Drives the sliding spring at constant tangential velocity until it yields.
TEST(SlidingFriction, SaturatesAtCoulombLimitOfRepulsiveForce) {
  const PairParameters p = pairWith(0.3, 0, 0);
  const double dt = 1e-7, v = 1e-3, fn = 2.2 * 1e-7;
  ContactGeometry g = touching(Vec3::UnitZ(), 1e-7, 0.0, 1e-5);
  test::setSlip(g, Vec3(v, 0, 5e-4));  // the normal part must be ignored
  Vec3 spring = Vec3::Zero();
  ContactResponse first;
  respond<ContactLaw<LV, SF>>(p, g, dt, &spring, nullptr, first);
  // below the yield: f_t = -(k_s v dt + eta_s v) along the motion
  const double elastic = (p.slidingStiffness * v * dt + p.slidingDamping * v);
  EXPECT_NEAR(first.force.x(), -elastic, 1e-12 * elastic);
  EXPECT_NEAR(first.force.z(), fn, 1e-14 * fn);
  EXPECT_NEAR(spring.x(), v * dt, 1e-12 * v * dt);
  EXPECT_EQ(spring.z(), 0.0);
  ContactResponse r;
  int steps = 1;
  for (; steps < 10000; ++steps) {
    r = ContactResponse();
    respond<ContactLaw<LV, SF>>(p, g, dt, &spring, nullptr, r);
    const Vec3 ft = r.force - r.force.dot(g.normal) * g.normal;
    ASSERT_LE(ft.norm(), 0.3 * fn * (1 + 1e-12));
    if (ft.norm() >= 0.3 * fn * (1 - 1e-12)) break;
  }
  // the spring needs (mu f_n - eta_s v) / (k_s v dt) ~ 1050 steps to yield
  EXPECT_NEAR(steps, (0.3 * fn - p.slidingDamping * v) / (p.slidingStiffness * v * dt), 2.0);
  EXPECT_NEAR(r.force.x(), -0.3 * fn, 1e-12 * fn);
  EXPECT_NEAR(r.force.y(), 0.0, 1e-25);
  // the truncated spring reproduces the yield force together with the dashpot
  EXPECT_NEAR((-p.slidingStiffness * spring - p.slidingDamping * Vec3(v, 0, 0)).norm(), 0.3 * fn, 1e-12 * fn);
  // torques: the force acts at the contact point, -arm n x f on each partner
  const Vec3 nxf = g.normal.cross(r.force);
  EXPECT_NEAR((r.torqueI + g.armI * nxf).norm(), 0.0, 1e-12 * g.armI * fn);
  EXPECT_NEAR((r.torqueJ + g.armJ * nxf).norm(), 0.0, 1e-12 * g.armJ * fn);
  EXPECT_GT(r.torqueI.y(), 0.0);  // friction along -x at the bottom of i spins i about +y
}

TEST(SlidingFriction, TruncatedSpringAloneGivesExactlyTheYieldForce) {
  PairParameters p = pairWith(0.5, 0, 0);
  p.slidingDamping = 0.0;
  const double dt = 1e-7, v = 2e-3, fn = 2.2 * 1e-7, yield = 0.5 * fn;
  ContactGeometry g = touching(Vec3(0, 1, 1), 1e-7, 0.0, 1e-5);
  test::setSlip(g, Vec3(v, 0, 0));
  Vec3 spring = Vec3::Zero();
  ContactResponse r;
  for (int k = 0; k < 5000; ++k) {
    r = ContactResponse();
    respond<ContactLaw<LV, SF>>(p, g, dt, &spring, nullptr, r);
  }
  // yielding: the spring energy stays, so the contact itself releases nothing; the friction force
  // is the non-conservative force whose work -f.v dt the Kernel books as dissipated
  EXPECT_NEAR(r.dissipated, 0.0, 1e-10 * yield * v * dt);
  EXPECT_NEAR((r.nonConservativeForce - (r.force - r.force.dot(g.normal) * g.normal)).norm(), 0.0, 1e-14 * yield);
  EXPECT_NEAR(-r.nonConservativeForce.dot(g.contactVelocity) * dt, yield * v * dt, 1e-12 * yield * v * dt);
  EXPECT_NEAR(p.slidingStiffness * spring.norm(), yield, 1e-12 * yield);
  // stopping: the spring alone holds exactly the yield force, and nothing is dissipated
  test::setSlip(g, Vec3::Zero());
  r = ContactResponse();
  respond<ContactLaw<LV, SF>>(p, g, dt, &spring, nullptr, r);
  const Vec3 ft = r.force - r.force.dot(g.normal) * g.normal;
  EXPECT_NEAR(ft.norm(), yield, 1e-12 * yield);
  EXPECT_NEAR(ft.normalized().dot(Vec3(-1, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(r.dissipated, 0.0, 1e-10 * yield * v * dt);
  // reversing: elastic unloading, the force drops by k_s v dt
  test::setSlip(g, Vec3(-v, 0, 0));
  r = ContactResponse();
  respond<ContactLaw<LV, SF>>(p, g, dt, &spring, nullptr, r);
  EXPECT_NEAR((r.force - r.force.dot(g.normal) * g.normal).norm(), yield - p.slidingStiffness * v * dt,
              1e-12 * yield);
}

TEST(SlidingAndRollingFriction, SpringsStepWithTheirVelocityDashpotsSeeTheirs) {
  // --dashpot-velocity predicted: the springs advance by dt times contactVelocity (relativeSpin),
  // the dashpots see dashpotContactVelocity (dashpotSpin). Below the yield, one step from zero:
  // f = -k v dt - eta v_d.
  const PairParameters p = pairWith(0.5, 0.05, 0);
  const double reff = 1e-5, dt = 1e-7;
  const Vec3 n = Vec3(0, 0, 1), v(1e-4, 0, 0), vd(3e-4, -2e-4, 5e-4), w(0, 30, 0), wd(20, -10, 7);
  ContactGeometry g = touching(n, 1e-7, 0.0, reff);
  g.contactVelocity = v, g.dashpotContactVelocity = vd;
  g.relativeSpin = w, g.dashpotSpin = wd;
  Vec3 sliding = Vec3::Zero(), rolling = Vec3::Zero();
  ContactResponse r;
  respond<ContactLaw<LV, SF, RF>>(p, g, dt, &sliding, &rolling, r);
  const Vec3 vdTangential = vd - n * n.dot(vd);
  const Vec3 fs = -p.slidingStiffness * v * dt - p.slidingDamping * vdTangential;
  EXPECT_NEAR((sliding - v * dt).norm(), 0.0, 1e-15 * v.norm() * dt);
  EXPECT_NEAR((r.force - r.force.dot(n) * n - fs).norm(), 0.0, 1e-12 * fs.norm());
  const double arm = 2.0 * reff;
  const Vec3 fr = -p.rollingStiffness * arm * w.cross(n) * dt - p.rollingDamping * arm * wd.cross(n);
  EXPECT_NEAR((rolling - arm * w.cross(n) * dt).norm(), 0.0, 1e-15 * arm * w.norm() * dt);
  EXPECT_NEAR((r.rollingTorque - arm * n.cross(fr)).norm(), 0.0, 1e-12 * arm * fr.norm());
  // at the yield Luding's rule keeps the force that of spring and dashpot: s = -(f + eta v_d)/k
  PairParameters weak = p;
  weak.slidingFriction = 1e-3;
  sliding.setZero();
  r = ContactResponse();
  respond<ContactLaw<LV, SF>>(weak, g, dt, &sliding, nullptr, r);
  const Vec3 ft = r.force - r.force.dot(n) * n;
  EXPECT_NEAR(ft.norm(), 1e-3 * 2.2 * 1e-7, 1e-12 * 2.2e-10);
  EXPECT_NEAR((-p.slidingStiffness * sliding - p.slidingDamping * vdTangential - ft).norm(), 0.0, 1e-12 * ft.norm());
}

TEST(RollingFriction, TorqueOpposesRelativeSpinAndSaturatesAtEffectiveDiameterArm) {
  const PairParameters p = pairWith(0, 0.05, 0);
  const double reff = 1e-5, dt = 1e-7, fn = 2.2 * 1e-7;
  const Vec3 n = Vec3(1, 2, 3).normalized();
  ContactGeometry g = touching(n, 1e-7, 0.0, reff);
  test::setSpin(g, Vec3(30, -10, 20) + 500.0 * n);  // the twist about n must give no rolling torque
  const Vec3 rollingSpin = g.relativeSpin - g.relativeSpin.dot(n) * n;
  Vec3 spring = Vec3::Zero();
  ContactResponse r;
  respond<ContactLaw<LV, NoSliding, RF>>(p, g, dt, nullptr, &spring, r);
  // first step, below the yield: f_r = -(k_r + eta_r / dt) 2 R_eff (w x n) dt
  const Vec3 vr = 2.0 * reff * g.relativeSpin.cross(n);
  const Vec3 fr = -(p.rollingStiffness * dt + p.rollingDamping) * vr;
  EXPECT_NEAR((r.torqueI - 2.0 * reff * n.cross(fr)).norm(), 0.0, 1e-12 * (2 * reff * fr.norm()));
  double maxTorque = 0.0;
  for (int k = 0; k < 20000; ++k) {
    r = ContactResponse();
    respond<ContactLaw<LV, NoSliding, RF>>(p, g, dt, nullptr, &spring, r);
    maxTorque = std::max(maxTorque, r.torqueI.norm());
  }
  const double limit = 2.0 * reff * 0.05 * fn;
  EXPECT_NEAR(r.torqueI.norm(), limit, 1e-12 * limit);
  EXPECT_LE(maxTorque, limit * (1 + 1e-12));
  EXPECT_NEAR(r.torqueI.normalized().dot(-rollingSpin.normalized()), 1.0, 1e-12);  // opposes the spin
  EXPECT_NEAR((r.torqueI + r.torqueJ).norm(), 0.0, 1e-14 * limit);
  EXPECT_NEAR((r.force - fn * n).norm(), 0.0, 1e-14 * fn);  // no force, only a torque
}

TEST(ReversibleAdhesion, ConstantPullInContactLinearToZeroAtRange) {
  const PairParameters p = pairWith(0, 0, 1e-4);
  const double reff = 1e-5, fmax = 1.5 * M_PI * 1e-4 * reff, range = fmax / p.adhesionStiffness;
  EXPECT_NEAR(RA::maximumForce(p, reff), fmax, 1e-15 * fmax);
  EXPECT_NEAR(RA::range(p, reff), range, 1e-15 * range);
  EXPECT_NEAR(p.adhesionStiffness, 0.5 * 2.2, 1e-15);
  for (double overlap : {1e-6, 1e-9, 0.0}) EXPECT_NEAR(RA::force(p, overlap, reff), -fmax, 1e-15 * fmax) << overlap;
  for (double s : {0.1, 0.25, 0.5, 0.9, 0.999})
    EXPECT_NEAR(RA::force(p, -s * range, reff), -fmax * (1.0 - s), 1e-12 * fmax) << s;
  EXPECT_NEAR(RA::force(p, -range, reff), 0.0, 1e-12 * fmax);
  EXPECT_EQ(RA::force(p, -1.001 * range, reff), 0.0);
  EXPECT_EQ(RA::force(p, -5.0 * range, reff), 0.0);
  // energy: continuous, zero at the range, -f_max range / 2 at touch
  EXPECT_EQ(RA::energy(p, -1.5 * range, reff), 0.0);
  EXPECT_NEAR(RA::energy(p, -range, reff), 0.0, 1e-12 * fmax * range);
  EXPECT_NEAR(RA::energy(p, 0.0, reff), -0.5 * fmax * range, 1e-12 * fmax * range);
  EXPECT_NEAR(RA::energy(p, -1e-12 * range, reff), RA::energy(p, 1e-12 * range, reff), 1e-10 * fmax * range);
}

TEST(ReversibleAdhesion, EnergyDerivativeIsTheForce) {
  const PairParameters p = pairWith(0, 0, 3e-4);
  const double reff = 7e-6, range = RA::range(p, reff), fmax = RA::maximumForce(p, reff);
  for (double s : {-0.95, -0.7, -0.3, -0.05, 0.05, 0.5, 3.0, 100.0}) {
    const double x = s * range, h = 1e-4 * range;
    const double derivative = (RA::energy(p, x + h, reff) - RA::energy(p, x - h, reff)) / (2 * h);
    EXPECT_NEAR(derivative, RA::force(p, x, reff), 1e-7 * fmax) << "overlap / range = " << s;
  }
  // the normal spring too, through the composed law's stored energy
  using Law = ContactLaw<LV, NoSliding, NoRolling, RA>;
  for (double x : {-0.5 * range, 0.3 * range, 20.0 * range}) {
    const double h = 1e-4 * range;
    const double derivative =
        (storedEnergy<Law>(p, x + h, reff) - storedEnergy<Law>(p, x - h, reff)) / (2 * h);
    ContactResponse r;
    respond<Law>(p, touching(Vec3::UnitX(), x, 0.0, reff), 1e-7, nullptr, nullptr, r);
    EXPECT_NEAR(derivative, r.force.x(), 1e-7 * std::max(fmax, std::abs(r.force.x()))) << x / range;
  }
}

TEST(ReversibleAdhesion, FrictionYieldUsesRepulsivePartAndRangeReleasesSprings) {
  const PairParameters p = pairWith(0.4, 0.1, 1e-4);
  const double reff = 1e-5, dt = 1e-7, fmax = RA::maximumForce(p, reff), range = RA::range(p, reff);
  using Law = ContactLaw<LV, SF, RF, RA>;
  ContactGeometry g = touching(Vec3::UnitZ(), 1e-8, 1e-3, reff);
  test::setSlip(g, Vec3(0, 0.01, 0));
  test::setSpin(g, Vec3(100, 0, 0));
  Vec3 sliding = Vec3::Zero(), rolling = Vec3::Zero();
  ContactResponse r;
  for (int k = 0; k < 20000; ++k) {
    r = ContactResponse();
    respond<Law>(p, g, dt, &sliding, &rolling, r);
  }
  const double repulsive = 2.2 * 1e-8 + 3.3e-6 * 1e-3;
  EXPECT_NEAR(r.force.z(), repulsive - fmax, 1e-12 * fmax);
  EXPECT_NEAR(std::hypot(r.force.x(), r.force.y()), 0.4 * repulsive, 1e-12 * repulsive);
  const Vec3 slidingTorque = -g.armI * g.normal.cross(Vec3(r.force.x(), r.force.y(), 0));
  EXPECT_NEAR((r.torqueI - slidingTorque).norm(), 2 * reff * 0.1 * repulsive, 1e-12 * reff * repulsive);
  // within the adhesion range: adhesion only, and the springs are released into dissipation
  const double stored = SF::energy(p, SF::History{sliding}) + RF::energy(p, RF::History{rolling});
  ASSERT_GT(stored, 0.0);
  g.overlap = -0.5 * range;
  r = ContactResponse();
  respond<Law>(p, g, dt, &sliding, &rolling, r);
  EXPECT_NEAR((r.force - Vec3(0, 0, -0.5 * fmax)).norm(), 0.0, 1e-12 * fmax);
  EXPECT_EQ(r.torqueI.norm(), 0.0);
  EXPECT_EQ(sliding.norm() + rolling.norm(), 0.0);
  EXPECT_NEAR(r.dissipated, stored, 1e-14 * stored);
}

TEST(ReversibleAdhesion, FrozenSpringsWaitInTheRangeAndActAgainOnContact) {
  // --adhesion-range-springs freeze (MercuryDPM): in the range without overlap the springs are kept
  // bit for bit, give no force or torque and release nothing, however the pair moves there; on
  // contact again they act from where they were. drop releases them on entering the range.
  const PairParameters p = pairWith(0.4, 0.1, 1e-4);
  const double reff = 1e-5, dt = 1e-7, range = RA::range(p, reff);
  using Law = ContactLaw<LV, SF, RF, RA>;
  ContactGeometry g = touching(Vec3::UnitZ(), 1e-8, 0.0, reff);
  test::setSlip(g, Vec3(0, 0.01, 0));
  test::setSpin(g, Vec3(100, 0, 0));
  Vec3 sliding = Vec3::Zero(), rolling = Vec3::Zero();
  for (int k = 0; k < 30; ++k) {  // below the yield: both springs stretched
    ContactResponse r;
    respond<Law>(p, g, dt, &sliding, &rolling, r, AdhesionRangeSprings::freeze);
  }
  ASSERT_GT(sliding.norm(), 0.0);
  ASSERT_GT(rolling.norm(), 0.0);
  const Vec3 slidingBefore = sliding, rollingBefore = rolling;
  const double stored = SF::energy(p, SF::History{sliding}) + RF::energy(p, RF::History{rolling});
  ContactGeometry away = g;
  for (double s : {0.1, 0.5, 0.9, 0.3}) {
    away.overlap = -s * range;
    test::setSlip(away, Vec3(0.02, -0.03, 0.01) * s);
    test::setSpin(away, Vec3(-300, 50, 20));
    ContactResponse r;
    respond<Law>(p, away, dt, &sliding, &rolling, r, AdhesionRangeSprings::freeze);
    EXPECT_TRUE((sliding.array() == slidingBefore.array()).all() && (rolling.array() == rollingBefore.array()).all());
    EXPECT_EQ(r.force.x(), 0.0);
    EXPECT_EQ(r.force.y(), 0.0);
    EXPECT_NEAR(r.force.z(), RA::force(p, away.overlap, reff), 1e-15 * RA::maximumForce(p, reff));
    EXPECT_EQ(r.torqueI.norm() + r.torqueJ.norm() + r.rollingTorque.norm(), 0.0);
    EXPECT_EQ(r.dissipated, 0.0);
    EXPECT_EQ(r.dissipatedRolling, 0.0);
  }
  // stored energy still counted (the Kernel's budget) and, on contact, the response of the kept springs
  Law::History h;
  h.tangential.spring = sliding;
  h.rolling.spring = rolling;
  EXPECT_NEAR(Law::storedEnergy(p, -0.5 * range, reff, h) - RA::energy(p, -0.5 * range, reff), stored, 1e-15 * stored);
  ContactResponse again, expected;
  Vec3 s2 = slidingBefore, r2 = rollingBefore;
  respond<Law>(p, g, dt, &sliding, &rolling, again, AdhesionRangeSprings::freeze);
  respond<Law>(p, g, dt, &s2, &r2, expected, AdhesionRangeSprings::drop);
  EXPECT_TRUE((again.force.array() == expected.force.array()).all());
  EXPECT_TRUE((again.torqueI.array() == expected.torqueI.array()).all());
  EXPECT_GT(std::hypot(again.force.x(), again.force.y()), 0.0);
  // drop: the same step into the range releases both springs
  ContactResponse dropped;
  away.overlap = -0.5 * range;
  Vec3 s3 = slidingBefore, r3 = rollingBefore;
  respond<Law>(p, away, dt, &s3, &r3, dropped, AdhesionRangeSprings::drop);
  EXPECT_EQ(s3.norm() + r3.norm(), 0.0);
  EXPECT_NEAR(dropped.dissipated, stored, 1e-14 * stored);
  // a law without cohesion range has no such pairs: the option changes nothing (released at overlap 0)
  using Frictional = ContactLaw<LV, SF, RF>;
  ContactResponse edge;
  Vec3 s4 = slidingBefore, r4 = rollingBefore;
  respond<Frictional>(p, touching(Vec3::UnitZ(), 0.0, 0.0, reff), dt, &s4, &r4, edge, AdhesionRangeSprings::freeze);
  EXPECT_EQ(s4.norm() + r4.norm(), 0.0);
}

TEST(ReversibleAdhesion, ForceMaxPerPairOrOneConstantPerSpecies) {
  // --adhesion-force-max: pair, f_max = 3/2 pi gamma R_eff of each pair (the paper's text); species,
  // one constant per pair of species, that of the D50 pair, f_max = 3/2 pi gamma D50/4 (MercuryDPM),
  // for walls too. The PSD of the paper: D_min 12 um, D50 37 um, D_max 79 um.
  const double gamma = 2e-4, dMin = 12e-6, d50 = 37e-6, dMax = 79e-6;
  SpeciesTable table;
  SpeciesParameters s;
  s.surfaceEnergy = gamma;
  table.add(s);
  EXPECT_EQ(table.pair(0, 0).adhesionForceMax, 0.0);  // no reference radius: no per-species f_max
  table.setAdhesionReferenceRadius(0.25 * d50);
  const PairParameters& p = table.pair(0, 0);
  using PerSpecies = ReversibleAdhesionPerSpecies;
  const double fmax50 = 1.5 * M_PI * gamma * 0.25 * d50;
  for (double d : {dMin, d50, dMax}) {
    const double reff = 0.25 * d;  // two particles of diameter d
    EXPECT_NEAR(RA::maximumForce(p, reff), 1.5 * M_PI * gamma * reff, 1e-15 * fmax50) << d;
    EXPECT_NEAR(PerSpecies::maximumForce(p, reff), fmax50, 1e-15 * fmax50) << d;
    EXPECT_NEAR(PerSpecies::range(p, reff), fmax50 / p.adhesionStiffness, 1e-15 * fmax50 / p.adhesionStiffness);
    EXPECT_NEAR(PerSpecies::force(p, 0.0, reff), -fmax50, 1e-15 * fmax50);
    EXPECT_NEAR(PerSpecies::force(p, -0.5 * PerSpecies::range(p, reff), reff), -0.5 * fmax50, 1e-15 * fmax50);
  }
  EXPECT_NEAR(RA::maximumForce(p, 0.25 * dMin) / fmax50, dMin / d50, 1e-14);  // 0.32 of the D50 pair's
  EXPECT_NEAR(RA::maximumForce(p, 0.25 * dMax) / fmax50, dMax / d50, 1e-14);  // 2.1 times
  EXPECT_EQ(RA::maximumForce(p, 0.25 * d50), PerSpecies::maximumForce(p, 0.25 * d50));  // the modes agree at D50
  // a D50 particle against a wall (R_eff = D50/2): twice the D50 pair's f_max per pair, the same per species
  EXPECT_NEAR(RA::maximumForce(p, 0.5 * d50), 2.0 * fmax50, 1e-15 * fmax50);
  EXPECT_NEAR(PerSpecies::maximumForce(p, 0.5 * d50), fmax50, 1e-15 * fmax50);
  // a second species (a wall of half the surface energy): the pairs' mean gamma, the same reference
  SpeciesParameters w = s;
  w.surfaceEnergy = 0.5 * gamma;
  table.add(w);
  EXPECT_NEAR(PerSpecies::maximumForce(table.pair(0, 1), 1.0), 0.75 * fmax50, 1e-15 * fmax50);
  EXPECT_NEAR(PerSpecies::maximumForce(table.pair(1, 1), 1.0), 0.5 * fmax50, 1e-15 * fmax50);
  table.set(0, 1, s);
  EXPECT_NEAR(PerSpecies::maximumForce(table.pair(1, 0), 1.0), fmax50, 1e-15 * fmax50);
}

TEST(SpeciesParameters, CollisionTimeAndRestitutionRoundTrip) {
  const double tc = 2.3e-5, m = 1.4e-10;
  for (double e : {0.1, 0.4, 0.63, 0.9, 0.99, 1.0}) {
    SpeciesParameters s;
    s.setCollisionTimeAndRestitution(tc, e, m);
    const OscillatorProperties o = oscillator(s.normalStiffness, s.normalDamping, m);
    EXPECT_FALSE(o.overdamped);
    EXPECT_NEAR(o.collisionTime, tc, 1e-13 * tc) << e;
    EXPECT_NEAR(o.restitution, e, 1e-13) << e;
    EXPECT_NEAR(o.undampedHalfPeriod, M_PI * std::sqrt(m / s.normalStiffness), 1e-13 * tc);
    EXPECT_NEAR(s.slidingStiffness, 2.0 / 7.0 * s.normalStiffness, 1e-15 * s.normalStiffness);
    EXPECT_NEAR(s.slidingDamping, 2.0 / 7.0 * s.normalDamping, 1e-15 * s.normalDamping + 1e-300);
    EXPECT_NEAR(s.rollingStiffness, 2.0 / 5.0 * s.normalStiffness, 1e-15 * s.normalStiffness);
    EXPECT_NEAR(s.rollingDamping, 2.0 / 5.0 * s.normalDamping, 1e-15 * s.normalDamping + 1e-300);
    EXPECT_NEAR(s.adhesionStiffness, 0.5 * s.normalStiffness, 1e-15 * s.normalStiffness);
  }
  // through normalCollision: a sphere on a wall has effective mass m, an equal pair m/2
  SpeciesParameters s;
  const double r = 2e-5, ms = sphereMass(r, s.density);
  s.setCollisionTimeAndRestitution(tc, 0.4, 0.5 * ms);
  EXPECT_NEAR(normalCollision(s, r, r).collisionTime, tc, 1e-12 * tc);
  EXPECT_NEAR(normalCollision(s, r, r).restitution, 0.4, 1e-12);
  const double wallHalfPeriod = M_PI * std::sqrt(ms / s.normalStiffness);  // effective mass m against a wall
  EXPECT_NEAR(normalCollision(s, r, 0.0).undampedHalfPeriod, wallHalfPeriod, 1e-12 * tc);
  EXPECT_THROW(s.setCollisionTimeAndRestitution(tc, 0.0, m), std::invalid_argument);
  EXPECT_THROW(s.setCollisionTimeAndRestitution(tc, 1.1, m), std::invalid_argument);
  EXPECT_THROW(s.setCollisionTimeAndRestitution(0.0, 0.5, m), std::invalid_argument);
}

TEST(SpeciesParameters, OverdampedOscillatorHasNoRebound) {
  const double k = 2.2, m = 1e-10, critical = 2.0 * std::sqrt(k * m);
  const OscillatorProperties over = oscillator(k, 3.0 * critical, m);
  EXPECT_TRUE(over.overdamped);
  EXPECT_EQ(over.restitution, 0.0);
  EXPECT_TRUE(std::isinf(over.collisionTime));
  EXPECT_NEAR(over.undampedHalfPeriod, M_PI * std::sqrt(m / k), 1e-14);
  const OscillatorProperties under = oscillator(k, 0.99 * critical, m);
  EXPECT_FALSE(under.overdamped);
  EXPECT_GT(under.restitution, 0.0);
  EXPECT_LT(under.restitution, 1e-8);  // e = exp(-pi 0.99/sqrt(1 - 0.99^2)) = 2.8e-10
}

// Amplitude of a damped oscillator (w0, g) after `steps` of the Kernel's kick-drift-kick map: the
// force is evaluated after the drift with the half-step velocity,
//   u' = u + dt (-w0^2 x - 2 g u),   x' = x + dt u'.
double kickDriftKickAmplitude(double w0, double g, double dt, int steps) {
  double x = 1.0, u = 0.0, largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    u += dt * (-w0 * w0 * x - 2.0 * g * u);
    x += dt * u;
    if (k >= steps / 2) largest = std::max(largest, std::hypot(x, u / w0));
  }
  return largest;
}

TEST(SpeciesParameters, StableTimeStepMatchesIteratedKickDriftKick) {
  const double k = 2.2, m = 1.5e-10, w0 = std::sqrt(k / m);
  for (double ratio : {0.0, 0.05, 0.2, 0.5, 1.0, 3.0}) {  // g / w0; e = 1, 0.85, 0.53, 0.16, 0, 0
    const double g = ratio * w0;
    const double limit = oscillator(k, 2.0 * m * g, m).stableTimeStep;
    EXPECT_NEAR(limit, 2.0 * (std::sqrt(g * g + w0 * w0) - g) / (w0 * w0), 1e-15 * limit);
    EXPECT_LT(kickDriftKickAmplitude(w0, g, 0.99 * limit, 4000), 20.0) << "g/w0 = " << ratio;
    EXPECT_GT(kickDriftKickAmplitude(w0, g, 1.01 * limit, 4000), 1e6) << "g/w0 = " << ratio;
  }
}

// The same with --dashpot-velocity predicted: the force sees u' + dt/2 a, a the last step's force
// per mass (kick-drift-kick written out: u_h = u + dt/2 a, x += dt u_h, a = -w0^2 x - 2 g (u_h +
// dt/2 a), u = u_h + dt/2 a).
double predictedKickDriftKickAmplitude(double w0, double g, double dt, int steps) {
  double x = 1.0, u = 0.0, a = -w0 * w0 * x, largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double half = u + 0.5 * dt * a;
    x += dt * half;
    a = -w0 * w0 * x - 2.0 * g * (half + 0.5 * dt * a);
    u = half + 0.5 * dt * a;
    if (k >= steps / 2) largest = std::max(largest, std::hypot(x, u / w0));
  }
  return largest;
}

TEST(SpeciesParameters, PredictedDashpotsStableTimeStepMatchesTheIteratedScheme) {
  const double k = 2.2, m = 1.5e-10, w0 = std::sqrt(k / m);
  for (double ratio : {0.0, 0.05, 0.2, 0.5, 1.0, 3.0}) {
    const double g = ratio * w0;
    const double limit = oscillator(k, 2.0 * m * g, m, DashpotVelocity::predicted).stableTimeStep;
    EXPECT_NEAR(limit, 2.0 * (std::sqrt(4.0 * g * g + w0 * w0) - 2.0 * g) / (w0 * w0), 1e-15 * limit);
    EXPECT_LE(limit, oscillator(k, 2.0 * m * g, m).stableTimeStep);
    EXPECT_LT(predictedKickDriftKickAmplitude(w0, g, 0.99 * limit, 4000), 20.0) << "g/w0 = " << ratio;
    EXPECT_GT(predictedKickDriftKickAmplitude(w0, g, 1.01 * limit, 4000), 1e6) << "g/w0 = " << ratio;
  }
}

TEST(SpeciesParameters, PairStableTimeStepIsTheStiffestMode) {
  SpeciesParameters s;
  s.setCollisionTimeAndRestitution(2e-5, 0.5, 1e-10);
  const double r = 2e-5, m = sphereMass(r, s.density);
  // equal pair: the 2/7 and 2/5 ratios give the normal, sliding and rolling modes one frequency
  const double pairNormal = oscillator(s.normalStiffness, s.normalDamping, 0.5 * m).stableTimeStep;
  EXPECT_NEAR(stableTimeStep(s, r, r), pairNormal, 1e-12 * pairNormal);
  // against a wall the rolling mode (arm 2R, I / (2R)^2 = m / 10) is twice as fast as the normal one
  const double rolling = oscillator(s.rollingStiffness, s.rollingDamping, 0.1 * m).stableTimeStep;
  EXPECT_LT(rolling, oscillator(s.normalStiffness, s.normalDamping, m).stableTimeStep);
  EXPECT_NEAR(stableTimeStep(s, r, 0.0), rolling, 1e-12 * rolling);
}

}  // namespace
}  // namespace dpm
