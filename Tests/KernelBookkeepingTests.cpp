// The Kernel's bookkeeping: energy conservation and the energy budget, contacts and their history
// across periodic boundaries, the neighbour list's rebuild rule and history carry-over, and the
// removal of particles.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "Kernel/ContactForceEngine.h"
#include "Kernel/NeighbourList.h"
#include "Species/ContactModels.h"
#include "Tests/TestScene.h"

namespace dpm {
namespace {

using test::Scene;
using test::gravity;
using test::mass;
using test::makeSpecies;

// --- energy ------------------------------------------------------------------------------------

struct EnergyTrace {
  double reference = 0.0;  // initial kinetic energy plus potential energy above rest on the floor
  double largestDeviation = 0.0, drift = 0.0;  // |B - B0| and least-squares trend over the run
  double largestFreeDeviation = 0.0;           // |B - B0| when no contact is active
  double dissipated = 0.0, wallWork = 0.0;
  int contacts = 0;  // contacts begun (pairs and floor)
};

// Six spheres (R = 12 to 25 um) in a box periodic in x and y (0.15 mm) between the floor z = 0
// and a ceiling at 0.15 mm, under gravity, launched at about 0.1 m/s; the balance
// B = mechanical + dissipated - wall work is sampled every 100 steps over `steps` steps.
EnergyTrace bouncingSpheres(const SpeciesParameters& sp, const Vec3& floorVelocity, int steps, double ratio,
                            const std::string& name, const std::string& dashpots = "half-step") {
  const double L = 150e-6;
  const double radii[6] = {12e-6, 25e-6, 15e-6, 22e-6, 18e-6, 20e-6};
  const Vec3 velocities[6] = {{0.08, 0.03, -0.05}, {-0.06, 0.07, 0.02}, {0.02, -0.09, 0.04},
                              {-0.07, -0.02, -0.06}, {0.05, 0.06, 0.07}, {-0.03, 0.04, -0.08}};
  Scene s;
  std::vector<double> t, b;
  EnergyTrace trace;
  s.setup = [&](Scene& sc) {
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.periodicBox().setPeriodic(0, 0.0, L);
    sc.periodicBox().setPeriodic(1, 0.0, L);
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero(), floorVelocity);
    sc.addWall<PlaneWall>(-Vec3::UnitZ(), Vec3(0, 0, L));
    for (int k = 0; k < 6; ++k) {
      const Vec3 x((k % 3 + 0.5) * L / 3, (k / 3 + 0.5) * L / 2, 45e-6 + 15e-6 * k);
      sc.particles().add(x, velocities[k], radii[k], test::density, 0);
      trace.reference += mass(radii[k]) * (0.5 * velocities[k].squaredNorm() + gravity * (x.z() - radii[k]));
    }
  };
  std::vector<bool> touching(21, false);
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    for (int i = 0, c = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j, ++c) {
        Vec3 d = p.position[j] - p.position[i];
        for (int a = 0; a < 2; ++a) d[a] -= L * std::round(d[a] / L);
        const double z = p.position[i].z();  // j == i: the floor or the ceiling
        const bool now = j == i ? std::min(z, L - z) < p.radius[i] : d.norm() < p.radius[i] + p.radius[j];
        if (now && !touching[c]) ++trace.contacts;
        touching[c] = now;
      }
    if (sc.steps() % 100 != 0) return;
    const EnergyBudget e = sc.energy();
    t.push_back(sc.time());
    b.push_back(e.balance());
    if (e.elastic == 0.0) trace.largestFreeDeviation = std::max(trace.largestFreeDeviation, std::abs(b.back() - b[0]));
  };
  s.proceed = [&](Scene& sc) { return sc.steps() < std::uint64_t(steps); };
  s.run(name, 1.0, {"--time-step-ratio", test::number(ratio), "--dashpot-velocity", dashpots});
  const EnergyBudget end = s.energy();
  trace.dissipated = end.dissipated;
  trace.wallWork = end.wallWork;
  double tm = 0, bm = 0;
  for (std::size_t k = 0; k < t.size(); ++k) tm += t[k] / t.size(), bm += b[k] / t.size();
  double stt = 0, stb = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    stb += (t[k] - tm) * (b[k] - bm);
    trace.largestDeviation = std::max(trace.largestDeviation, std::abs(b[k] - b[0]));
  }
  trace.drift = stb / stt * (t.back() - t.front());
  return trace;
}

TEST(KernelEnergy, NoDriftWithoutDissipation) {
  // e = 1 (eta = 0), no friction: 1e5 steps at t_c/50 with about 120 contacts. Mid-contact the
  // energy is off by O((w dt)^2); after a contact it is changed by up to +-3e-5 of its normal
  // kinetic energy (third order in dt, zero on average over the phase of its start within a step),
  // so the balance random-walks. Tolerances: largest |B - B0| and least-squares trend below 1e-3
  // E0 (measured 2.5e-4 and 3.6e-4); at t_c/100 over the same time the largest deviation between
  // contacts must be at least 3x smaller (measured 4.8x; a first-order drift would give 2x).
  SpeciesParameters sp;
  sp.setNormal(2.2, 0.0);
  const EnergyTrace tr = bouncingSpheres(sp, Vec3::Zero(), 100000, 0.02, "energy_conservation");
  const EnergyTrace fine = bouncingSpheres(sp, Vec3::Zero(), 200000, 0.01, "energy_conservation_fine");
  std::cout << "no dissipation, t_c/50: largest |B - B0| / E0 = " << tr.largestDeviation / tr.reference
            << " (between contacts " << tr.largestFreeDeviation / tr.reference << "), trend / E0 = "
            << tr.drift / tr.reference << ", " << tr.contacts << " contacts; t_c/100: "
            << fine.largestDeviation / fine.reference << " (" << fine.largestFreeDeviation / fine.reference << "), "
            << fine.drift / fine.reference << ", " << fine.contacts << " contacts\n";
  EXPECT_GT(tr.contacts, 50);
  EXPECT_EQ(tr.dissipated, 0.0);
  EXPECT_LT(tr.largestDeviation, 1e-3 * tr.reference);
  EXPECT_LT(std::abs(tr.drift), 1e-3 * tr.reference);
  EXPECT_LT(fine.largestFreeDeviation, tr.largestFreeDeviation / 3.0);
}

TEST(KernelEnergy, DissipatedEnergyOfOneCollisionIsTheKineticEnergyLost) {
  // One sphere (R = 20 um) hits the wall at 0.1 m/s, e = 0.5, no gravity and no friction, dt =
  // t_c/50, 8 phases of the contact's start within a step: after the contact, the dissipated energy
  // must equal the kinetic energy lost. Kick-drift-kick applies the dashpot force F_k = -eta u_k
  // (u_k: half-step velocity) with the work F_k . v_k dt (v_k: full-step velocity, the mean of the
  // half-step velocities around it); booking eta u_k^2 dt instead is wrong by O(g dt), up to 1.5%
  // here. With the work booked at v_k the scheme's own error is 1.3e-3 (second order in dt).
  // Tolerance 2e-3.
  const double r = 20e-6, speed = 0.1, tc = 2e-5, dt = 0.02 * tc;
  double worst = 0.0;
  for (int phase = 0; phase < 8; ++phase) {
    Scene s;
    s.setup = [&](Scene& sc) {
      sc.species().add(makeSpecies(tc, 0.5, mass(r)));
      sc.setGravity(Vec3::Zero());
      sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
      sc.particles().add(Vec3(0, 0, r + (10 + phase / 8.0) * speed * dt), Vec3(0, 0, -speed), r, test::density, 0);
    };
    s.run("one_collision", 3 * tc, {"--time-step", test::number(dt)});
    const EnergyBudget e = s.energy();
    ASSERT_GT(s.particles().velocity[0].z(), 0.0);
    ASSERT_EQ(e.elastic, 0.0);
    const double lost = 0.5 * mass(r) * speed * speed - e.translational;
    worst = std::max(worst, std::abs(e.dissipated / lost - 1.0));
  }
  std::cout << "one collision, e = 0.5, t_c/50: worst |dissipated / kinetic energy lost - 1| = " << worst << "\n";
  EXPECT_LT(worst, 2e-3);
}

TEST(KernelEnergy, BudgetClosesWithDampingFrictionAdhesionAndMovingFloor) {
  // e = 0.5 for the smallest pair, mu_s = 0.5, mu_r = 0.05, gamma = 5e-5 J/m^2, and the floor moves
  // along x at 1 cm/s (it does work through friction); 6e4 steps at t_c/50 dissipate 90% of E0.
  // Tolerance: the balance stays within 3e-4 of the energy that went through the dissipative
  // channels (dissipated + wall work). Booking each contact's dashpot and friction work with the
  // velocities of the kicks that apply it gives 9e-5 here (2e-6 at t_c/200); booking it with the
  // half-step velocity alone, eta u^2 dt and -f.u dt, gives an O(g dt) error (see the test above):
  // 1.3e-2 (2.8e-3 at t_c/200).
  const SpeciesParameters sp = makeSpecies(1e-5, 0.5, 0.5 * mass(12e-6), 0.5, 0.05, 5e-5);
  const EnergyTrace coarse = bouncingSpheres(sp, Vec3(0.01, 0, 0), 60000, 0.02, "energy_budget");
  const EnergyTrace fine = bouncingSpheres(sp, Vec3(0.01, 0, 0), 240000, 0.005, "energy_budget_fine");
  const double coarseError = coarse.largestDeviation / (coarse.dissipated + std::abs(coarse.wallWork));
  const double fineError = fine.largestDeviation / (fine.dissipated + std::abs(fine.wallWork));
  std::cout << "with dissipation: dissipated / E0 = " << coarse.dissipated / coarse.reference
            << ", wall work / E0 = " << coarse.wallWork / coarse.reference << "; largest |B - B0| / (dissipated + "
            << "wall work) = " << coarseError << " (t_c/50), " << fineError << " (t_c/200)\n";
  EXPECT_GT(coarse.dissipated, 0.3 * coarse.reference);
  EXPECT_GT(coarse.wallWork, 0.0);
  // the work of the non-conservative forces is booked at the kicks, so the residual is the
  // integration error of the conservative forces: small, and second order in the time step
  EXPECT_LT(coarseError, 3e-4);
  EXPECT_LT(fineError, coarseError / 10.0);
}

TEST(KernelEnergy, BudgetClosesWithPredictedDashpots) {
  // The scene above with --dashpot-velocity predicted: the dashpots and friction see another
  // velocity, but their work is still booked at the kicks that apply them, so the budget closes
  // as well as with the default (the same tolerances; measured 8.9e-5 at t_c/50 and 4.1e-6 at
  // t_c/200, against 9.2e-5 and 2.0e-6 with the default).
  const SpeciesParameters sp = makeSpecies(1e-5, 0.5, 0.5 * mass(12e-6), 0.5, 0.05, 5e-5);
  const EnergyTrace coarse = bouncingSpheres(sp, Vec3(0.01, 0, 0), 60000, 0.02, "energy_budget_predicted", "predicted");
  const EnergyTrace fine =
      bouncingSpheres(sp, Vec3(0.01, 0, 0), 240000, 0.005, "energy_budget_predicted_fine", "predicted");
  const double coarseError = coarse.largestDeviation / (coarse.dissipated + std::abs(coarse.wallWork));
  const double fineError = fine.largestDeviation / (fine.dissipated + std::abs(fine.wallWork));
  std::cout << "predicted dashpots: dissipated / E0 = " << coarse.dissipated / coarse.reference
            << "; largest |B - B0| / (dissipated + wall work) = " << coarseError << " (t_c/50), " << fineError
            << " (t_c/200)\n";
  EXPECT_GT(coarse.dissipated, 0.3 * coarse.reference);
  EXPECT_GT(coarse.wallWork, 0.0);
  EXPECT_LT(coarseError, 3e-4);
  EXPECT_LT(fineError, coarseError / 10.0);
}

// --- periodic boundaries ------------------------------------------------------------------------

constexpr double boxLength = 400e-6;  // periodic along x

Vec3 minimumImage(Vec3 d) {
  d.x() -= boxLength * std::round(d.x() / boxLength);
  return d;
}

// Head-on collision along x of spheres of 20 and 14 um closing at 0.1 m/s, e = 0.5; the contact
// point is at x = `contactX`. Returns the restitution and the contact duration.
std::pair<double, double> periodicCollision(double contactX, const std::string& name) {
  const double r1 = 20e-6, r2 = 14e-6, speed = 0.1, tc = 2e-5, dt = 0.02 * tc;
  const double mEff = mass(r1) * mass(r2) / (mass(r1) + mass(r2)), gap = 10.3 * speed * dt;
  Scene s;
  test::ContactWatch watch;
  s.setup = [&](Scene& sc) {
    sc.species().add(makeSpecies(tc, 0.5, mEff));
    sc.setGravity(Vec3::Zero());
    sc.periodicBox().setPeriodic(0, 0.0, boxLength);
    auto wrapped = [](double x) { return x < 0 ? x + boxLength : x; };
    sc.particles().add(Vec3(wrapped(contactX - r1 - 0.5 * gap), 0, 0), Vec3(0.5 * speed, 0, 0), r1, test::density, 0);
    sc.particles().add(Vec3(contactX + r2 + 0.5 * gap, 0, 0), Vec3(-0.5 * speed, 0, 0), r2, test::density, 0);
  };
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    watch.observe(sc.time(), p.radius[0] + p.radius[1] - minimumImage(p.position[1] - p.position[0]).norm());
  };
  s.proceed = [&](Scene&) { return !watch.over(); };
  s.run(name, 10 * tc, {"--time-step", test::number(dt)});
  const ParticleStore& p = s.particles();
  return {(p.velocity[1].x() - p.velocity[0].x()) / speed, watch.duration()};
}

TEST(KernelPeriodic, CollisionAcrossTheBoundaryEqualsOneInTheMiddle) {
  // Tolerance 1e-9 relative (the positions differ by L/2, i.e. in rounding only).
  const auto across = periodicCollision(0.0, "periodic_across");
  const auto middle = periodicCollision(0.5 * boxLength, "periodic_middle");
  std::cout << "periodic collision: e across " << across.first << ", in the middle " << middle.first
            << ", relative difference " << across.first / middle.first - 1 << "\n";
  EXPECT_NEAR(across.first, middle.first, 1e-9 * middle.first);
  EXPECT_NEAR(across.second, middle.second, 1e-9 * middle.second);
  EXPECT_NEAR(middle.first, 0.5, 2.5 * std::log(2.0) * 0.02 * 0.5);  // the closed form, as in KernelPhysics
}

struct PairState {
  Vec3 separation, velocity[2], spin[2];
  double overlap;
  bool wrapped;
  double springNorm;
};

// Two adhesive frictional spheres (20 and 16 um) in contact along x at their static overlap,
// moving together at 0.2 m/s along x for 0.5 ms (100 um) with spins that load the sliding and
// rolling springs; the pair starts at x = `start`.
PairState stuckPair(double start, const std::string& name) {
  const double r1 = 20e-6, r2 = 16e-6, tc = 2e-5, gamma = 1e-4, speed = 0.2;
  const double mEff = mass(r1) * mass(r2) / (mass(r1) + mass(r2)), reff = r1 * r2 / (r1 + r2);
  Scene s;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(tc, 0.5, mEff, 0.3, 0.05, gamma);
    sc.species().add(sp);
    sc.setGravity(Vec3::Zero());
    sc.periodicBox().setPeriodic(0, 0.0, boxLength);
    const double overlap = 1.5 * M_PI * gamma * reff / sp.normalStiffness;
    sc.particles().add(Vec3(start, 0, 0), Vec3(speed, 0.01, 0), r1, test::density, 0, Vec3(0, 300, 800));
    sc.particles().add(Vec3(start + r1 + r2 - overlap, 0, 0), Vec3(speed, 0.01, 0), r2, test::density, 0,
                       Vec3(0, -200, 0));
  };
  s.run(name, 5e-4);
  const ParticleStore& p = s.particles();
  PairState st;
  st.separation = minimumImage(p.position[1] - p.position[0]);
  st.overlap = r1 + r2 - st.separation.norm();
  for (int k = 0; k < 2; ++k) st.velocity[k] = p.velocity[k], st.spin[k] = p.angularVelocity[k];
  st.wrapped = p.position[0].x() < start && p.position[1].x() < start;
  st.springNorm = s.neighbourList().pairs() == 0 ? 0.0 : s.forceEngine().pairHistoryNorm(0);
  return st;
}

TEST(KernelPeriodic, ContactHistoryIsKeptWhenAPairWrapsAround) {
  // Same relative motion whether or not the pair crosses x = L: tolerance 1e-9 relative.
  const PairState crossing = stuckPair(boxLength - 60e-6, "wrap_crossing");
  const PairState inside = stuckPair(100e-6, "wrap_inside");
  ASSERT_TRUE(crossing.wrapped);
  ASSERT_FALSE(inside.wrapped);
  EXPECT_GT(crossing.overlap, 0.0);    // still stuck together
  EXPECT_GT(crossing.springNorm, 0.0);  // and the sliding spring is loaded
  const double d = (crossing.separation - inside.separation).norm() / inside.separation.norm();
  double dv = 0, dw = 0;
  for (int k = 0; k < 2; ++k) {
    dv = std::max(dv, (crossing.velocity[k] - inside.velocity[k]).norm() / 0.2);
    dw = std::max(dw, (crossing.spin[k] - inside.spin[k]).norm() / inside.spin[0].norm());
  }
  std::cout << "pair wrapping around: relative differences of separation " << d << ", velocities " << dv
            << ", spins " << dw << "\n";
  EXPECT_LT(d, 1e-9);
  EXPECT_LT(dv, 1e-9);
  EXPECT_LT(dw, 1e-9);
}

// --- neighbour list ---------------------------------------------------------------------------

int pairIndex(const NeighbourList& nl, std::uint32_t i, std::uint32_t j) {
  for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k)
    if (nl.partner[k] == j) return int(k);
  return -1;
}

TEST(NeighbourList, RebuildIsNeededOnlyAfterHalfTheSkin) {
  const double r = 10e-6, skin = 2e-6;
  ParticleStore p;
  p.add(Vec3(0, 0, 0), Vec3::Zero(), r, test::density, 0);
  p.add(Vec3(2 * r + 0.9 * skin, 0, 0), Vec3::Zero(), r, test::density, 0);  // within the skin
  p.add(Vec3(0, 2 * r + 1.1 * skin, 0), Vec3::Zero(), r, test::density, 0);  // beyond it
  PeriodicBox box;
  NeighbourList nl;
  nl.configure(false);
  nl.setSkin(skin);
  EXPECT_TRUE(nl.needsRebuild(p));  // never built
  nl.build(p, box, 0.5 * skin);    // an adhesion range widens the list
  EXPECT_EQ(nl.pairs(), 2u);
  EXPECT_NEAR(nl.cutoffMargin(), 1.5 * skin, 1e-18);
  nl.build(p, box, 0.0);
  EXPECT_EQ(nl.pairs(), 1u);
  EXPECT_GE(pairIndex(nl, 0, 1), 0);
  EXPECT_FALSE(nl.needsRebuild(p));
  // two particles each moving 0.45 skin towards each other close the 0.9 skin gap without a rebuild
  p.position[0].x() += 0.45 * skin;
  p.position[1].x() -= 0.45 * skin;
  EXPECT_FALSE(nl.needsRebuild(p));
  EXPECT_LE((p.position[1] - p.position[0]).norm(), 2 * r);
  p.position[2] += Vec3(0.3, -0.3, 0.2) * skin;  // |d| = 0.47 skin
  EXPECT_FALSE(nl.needsRebuild(p));
  p.position[0].x() += 0.06 * skin;  // 0.51 skin since the build
  EXPECT_TRUE(nl.needsRebuild(p));
  nl.build(p, box, 0.0);
  EXPECT_FALSE(nl.needsRebuild(p));
}

TEST(NeighbourList, SpringsSurvivePermutationAndRemovalWithSlidingSignFlip) {
  const double r = 10e-6;
  ParticleStore p;  // three touching spheres in a triangle
  p.add(Vec3(0, 0, 0), Vec3::Zero(), r, test::density, 0);
  p.add(Vec3(2 * r, 0, 0), Vec3::Zero(), r, test::density, 0);
  p.add(Vec3(r, std::sqrt(3.0) * r, 0), Vec3::Zero(), r, test::density, 0);
  PeriodicBox box;
  NeighbourList nl;
  nl.configure(true);
  nl.setSkin(2e-6);
  ContactForceEngine<ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction>> engine(0, AdhesionRangeSprings::drop);
  auto build = [&](const std::vector<std::uint32_t>* newToOld) {
    nl.build(p, box, 0.0, newToOld, nullptr, [&](std::uint32_t k) { return engine.pairHasHistory(k); });
    engine.carryPairHistory(nl, nullptr);
  };
  auto sliding = [&](int k) -> Vec3& { return engine.pairHistory()[std::size_t(k)].tangential.spring; };
  auto rolling = [&](int k) -> Vec3& { return engine.pairHistory()[std::size_t(k)].rolling.spring; };
  build(nullptr);
  ASSERT_EQ(nl.pairs(), 3u);
  const Vec3 s01(1, 2, 3), s02(4, 5, 6), s12(7, 8, 9), r01(-1, 0, 1), r02(-2, 0, 2), r12(-3, 0, 3);
  sliding(pairIndex(nl, 0, 1)) = s01, rolling(pairIndex(nl, 0, 1)) = r01;
  sliding(pairIndex(nl, 0, 2)) = s02, rolling(pairIndex(nl, 0, 2)) = r02;
  sliding(pairIndex(nl, 1, 2)) = s12, rolling(pairIndex(nl, 1, 2)) = r12;
  build(nullptr);  // a plain rebuild keeps everything
  EXPECT_EQ(sliding(pairIndex(nl, 1, 2)), s12);
  EXPECT_EQ(rolling(pairIndex(nl, 0, 2)), r02);
  // new slots 0, 1, 2 hold old 2, 0, 1: old (0,1) -> (1,2) kept; old (0,2) -> (0,1) and old (1,2)
  // -> (0,2) swap i and j, so their sliding springs change sign and their rolling springs do not
  const std::vector<std::uint32_t> order{2, 0, 1};
  p.permute(order);
  build(&order);
  ASSERT_EQ(nl.pairs(), 3u);
  EXPECT_EQ(sliding(pairIndex(nl, 1, 2)), s01);
  EXPECT_EQ(rolling(pairIndex(nl, 1, 2)), r01);
  EXPECT_EQ(sliding(pairIndex(nl, 0, 1)), Vec3(-s02));
  EXPECT_EQ(rolling(pairIndex(nl, 0, 1)), r02);
  EXPECT_EQ(sliding(pairIndex(nl, 0, 2)), Vec3(-s12));
  EXPECT_EQ(rolling(pairIndex(nl, 0, 2)), r12);
  // removing the particle in slot 1 (old 0) keeps the pair of old 2 and old 1, now (0, 1)
  const std::vector<std::uint32_t> kept{0, 2};
  p.permute(kept);
  build(&kept);
  ASSERT_EQ(nl.pairs(), 1u);
  EXPECT_EQ(sliding(0), Vec3(-s12));
  EXPECT_EQ(rolling(0), r12);
  // a pair that leaves the list loses its history
  p.position[1].x() += 10 * r;
  build(nullptr);
  p.position[1].x() -= 10 * r;
  build(nullptr);
  ASSERT_EQ(nl.pairs(), 1u);
  EXPECT_EQ(sliding(0), Vec3::Zero());
  EXPECT_EQ(rolling(0), Vec3::Zero());
}

TEST(NeighbourList, RemovalAfterAnInsertionKeepsTheSurvivorsHistory) {
  const double r = 10e-6, skin = 2e-6;
  ParticleStore p;
  p.add(Vec3(0, 0, 0), Vec3::Zero(), r, test::density, 0);
  p.add(Vec3(1.99 * r, 0, 0), Vec3::Zero(), r, test::density, 0);
  PeriodicBox box;
  NeighbourList nl;
  nl.configure(true);
  nl.setSkin(skin);
  ContactForceEngine<ContactLaw<LinearViscoelastic, SlidingFriction>> engine(0, AdhesionRangeSprings::drop);
  auto build = [&](const std::vector<std::uint32_t>* newToOld) {
    nl.build(p, box, 0.0, newToOld, nullptr, [&](std::uint32_t k) { return engine.pairHasHistory(k); });
    engine.carryPairHistory(nl, nullptr);
  };
  auto sliding = [&](int k) -> Vec3& { return engine.pairHistory()[std::size_t(k)].tangential.spring; };
  build(nullptr);
  ASSERT_EQ(nl.pairs(), 1u);
  sliding(0) = Vec3(1, 2, 3);
  // two particles added since that build; the first of them is removed before the next build
  p.add(Vec3(0, 0, 50 * r), Vec3::Zero(), r, test::density, 0);
  p.add(Vec3(0, 1.99 * r, 0), Vec3::Zero(), r, test::density, 0);  // touches slot 0
  const std::vector<std::uint32_t> kept{0, 1, 3};
  p.permute(kept);
  build(&kept);
  ASSERT_EQ(nl.pairs(), 2u);
  EXPECT_EQ(sliding(pairIndex(nl, 0, 1)), Vec3(1, 2, 3));
  EXPECT_EQ(sliding(pairIndex(nl, 0, 2)), Vec3::Zero());
  EXPECT_EQ(nl.listedSlots(), 3u);
}

// --- removal ----------------------------------------------------------------------------------

struct RemovalRun {
  std::vector<Vec3> x, v, w;  // of A and B at the end
  double dissipatedBefore = 0, dissipatedAfter = 0, balanceBefore = 0, balanceAfter = 0;
  double springBefore = 0, overlapAB = 0;  // A-B springs at the removal, A-B overlap at the end
};

// A (20 um) and B (18 um) rest on the floor stuck together by adhesion, with spins that load the
// pair's and the floor's springs; C (15 um) bounces on the floor far away (slot between A and B)
// and is removed after 400 steps, or is absent.
RemovalRun removal(bool withC, const std::string& name) {
  const double ra = 20e-6, rb = 18e-6, rc = 15e-6, gamma = 5e-5;
  Scene s;
  RemovalRun out;
  s.setup = [&](Scene& sc) {
    const SpeciesParameters sp = makeSpecies(2e-5, 0.5, mass(ra), 0.4, 0.05, gamma);
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    const double fa = mass(ra) * gravity + 1.5 * M_PI * gamma * ra, fb = mass(rb) * gravity + 1.5 * M_PI * gamma * rb;
    const double za = ra - fa / sp.normalStiffness, zb = rb - fb / sp.normalStiffness;
    const double pairOverlap = 1.5 * M_PI * gamma * (ra * rb / (ra + rb)) / sp.normalStiffness;  // static
    const double dx = std::sqrt(std::pow(ra + rb - pairOverlap, 2) - (za - zb) * (za - zb));
    sc.particles().add(Vec3(0, 0, za), Vec3(0, 5e-4, 0), ra, test::density, 0, Vec3(0, 0, 50));
    if (withC) sc.particles().add(Vec3(600e-6, 0, rc + 2e-6), Vec3(0, 0, -0.05), rc, test::density, 0);
    sc.particles().add(Vec3(dx, 0, zb), Vec3::Zero(), rb, test::density, 0, Vec3(20, 0, 0));
  };
  s.after = [&](Scene& sc) {
    if (sc.steps() != 400) return;
    const EnergyBudget before = sc.energy();
    out.dissipatedBefore = before.dissipated;
    const NeighbourList& nl = sc.neighbourList();
    const std::uint32_t b = withC ? 2 : 1;
    const int k = pairIndex(nl, 0, b);
    out.springBefore = k < 0 ? 0.0 : sc.forceEngine().pairHistoryNorm(std::size_t(k));
    if (!withC) return;
    sc.removeParticles({1});
    const EnergyBudget after = sc.energy();
    out.dissipatedBefore = before.dissipated, out.dissipatedAfter = after.dissipated;
    out.balanceBefore = before.balance(), out.balanceAfter = after.balance();
  };
  s.proceed = [&](Scene& sc) { return sc.steps() < 800; };
  s.run(name, 1.0, {"--time-step", test::number(5e-7 * 0.5)});
  const ParticleStore& p = s.particles();
  EXPECT_EQ(p.size(), 2u);
  out.overlapAB = ra + rb - (p.position[1] - p.position[0]).norm();
  for (std::size_t i = 0; i < p.size(); ++i)
    out.x.push_back(p.position[i]), out.v.push_back(p.velocity[i]), out.w.push_back(p.angularVelocity[i]);
  return out;
}

TEST(KernelRemoval, RemovingAParticleKeepsOthersHistoryAndItsDissipation) {
  const RemovalRun removed = removal(true, "removal");
  const RemovalRun absent = removal(false, "removal_reference");
  // C hit the floor before its removal (it dissipated the difference with the reference run's
  // budget, A and B being identical in both): that energy stays in the budget
  const double dissipatedByC = removed.dissipatedBefore - absent.dissipatedBefore;
  std::cout << "removal: C had dissipated " << dissipatedByC << " J of " << removed.dissipatedBefore << " J\n";
  EXPECT_GT(dissipatedByC, 0.1 * removed.dissipatedBefore);
  EXPECT_EQ(removed.dissipatedAfter, removed.dissipatedBefore);
  EXPECT_NEAR(removed.balanceAfter, removed.balanceBefore, 1e-12 * std::abs(removed.balanceBefore));
  // A and B, in contact with loaded springs, move exactly as if C had never existed
  EXPECT_GT(removed.springBefore, 0.0);
  EXPECT_GT(removed.overlapAB, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LE((removed.x[i] - absent.x[i]).norm(), 1e-12 * absent.x[1].norm()) << i;
    EXPECT_LE((removed.v[i] - absent.v[i]).norm(), 1e-12 * 5e-4) << i;
    EXPECT_LE((removed.w[i] - absent.w[i]).norm(), 1e-12 * 50) << i;
  }
}

}  // namespace
}  // namespace dpm
