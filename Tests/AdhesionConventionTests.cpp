// The two conventions where the paper's code (MercuryDPM) and the paper's text differ
// (docs/contact-laws.md): the springs of a contact in the adhesion range without overlap
// (--adhesion-range-springs drop|freeze) against a wall and in a cohesive scene with its energy
// budget, and the Kernel's per-species f_max of the linear adhesion (--adhesion-force-max species).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "Kernel/ForceLoop.h"
#include "Tests/TestScene.h"

namespace dpm {
namespace {

using test::Scene;
using test::gravity;
using test::mass;
using test::makeSpecies;
using Law = ContactLaw<LinearViscoelastic, SlidingFriction, RollingFriction, ReversibleAdhesion>;

// One sphere against the plane z = 0 (sliding and spinning), at the overlaps given in multiples of
// its adhesion range, through addWallForces: what the wall contact keeps and what it gives.
struct WallStep {
  bool listed;              // the wall still holds the contact
  Law::History history;     // its springs after the step (zero when not listed)
  Vec3 force, torque;
  double dissipated;        // this step's
};
std::vector<WallStep> slideLiftAndTouch(AdhesionRangeSprings springs, const std::vector<double>& overlaps,
                                        double& range) {
  const double r = 20e-6;
  SpeciesTable table;
  table.add(makeSpecies(2e-5, 0.5, mass(r), 0.5, 0.1, 1e-4));
  ParticleStore p;
  p.add(Vec3(0, 0, r), Vec3(0.01, -0.004, 0.0), r, test::density, 0, Vec3(300, 200, -50));
  const PlaneWall wall(Vec3::UnitZ(), Vec3::Zero());
  WallContacts<Law::History> wc;
  Dissipation d;
  d.resize(1);
  ThreadPool pool(1);
  range = Law::range(table.pair(0, 0), r);
  std::vector<WallStep> out;
  for (double s : overlaps) {
    p.position[0].z() = r - s * range;
    p.force[0].setZero();
    p.torque[0].setZero();
    const double before = d.total[0];
    ForceTally tally;
    addWallForces<Law>(p, wall, 0, wc, table, 1e-8, r, springs, d, tally, pool);
    WallStep w{!wc.particle.empty(), Law::History(), p.force[0], p.torque[0], d.total[0] - before};
    if (w.listed) w.history = wc.history[0];
    out.push_back(w);
  }
  return out;
}

TEST(AdhesionRangeSprings, WallContactKeepsItsSpringsInTheRangeAndReleasesThemBeyond) {
  // touching 5 steps, in the range 4, touching 1, out of reach 1
  const std::vector<double> overlaps = {0.1, 0.2, 0.3, 0.3, 0.3, -0.2, -0.5, -0.9, -0.4, 0.3, -1.5};
  double range = 0.0;
  const auto frozen = slideLiftAndTouch(AdhesionRangeSprings::freeze, overlaps, range);
  const auto dropped = slideLiftAndTouch(AdhesionRangeSprings::drop, overlaps, range);
  const PairParameters pp = [] {
    SpeciesTable t;
    t.add(makeSpecies(2e-5, 0.5, mass(20e-6), 0.5, 0.1, 1e-4));
    return t.pair(0, 0);
  }();
  auto springEnergy = [&](const Law::History& h) {
    return SlidingFriction::energy(pp, h.tangential) + RollingFriction::energy(pp, h.rolling);
  };
  const Law::History& touched = frozen[4].history;
  const double stored = springEnergy(touched);
  ASSERT_GT(touched.tangential.spring.norm(), 0.0);
  ASSERT_GT(touched.rolling.spring.norm(), 0.0);
  for (std::size_t k = 5; k <= 8; ++k) {  // in the range: attraction only, along the normal
    for (const auto* run : {&frozen, &dropped}) {
      const WallStep& w = (*run)[k];
      EXPECT_TRUE(w.listed);
      EXPECT_EQ(w.force.x(), 0.0);
      EXPECT_EQ(w.force.y(), 0.0);
      EXPECT_LT(w.force.z(), 0.0);
      EXPECT_EQ(w.torque.norm(), 0.0);
    }
    // freeze: the springs of the last contact, bit for bit, nothing dissipated
    EXPECT_EQ(std::memcmp(&frozen[k].history, &touched, sizeof touched), 0) << k;
    EXPECT_EQ(frozen[k].dissipated, 0.0);
    // drop: released on entering the range, their energy dissipated then
    EXPECT_TRUE(dropped[k].history.isZero());
    EXPECT_EQ(dropped[k].dissipated, k == 5 ? dropped[k].dissipated : 0.0);
  }
  EXPECT_NEAR(dropped[5].dissipated, springEnergy(dropped[4].history), 1e-14 * stored);
  // touching again: the kept springs act (another friction force and torque than from zero springs)
  EXPECT_GT(std::hypot(frozen[9].force.x(), frozen[9].force.y()), 0.0);
  EXPECT_GT(std::abs(frozen[9].force.x() - dropped[9].force.x()), 1e-3 * std::abs(dropped[9].force.x()));
  EXPECT_FALSE((frozen[9].torque.array() == dropped[9].torque.array()).all());
  // beyond the range the contact ends and its springs' energy is dissipated
  EXPECT_FALSE(frozen[10].listed);
  EXPECT_FALSE(dropped[10].listed);
  EXPECT_NEAR(frozen[10].dissipated, springEnergy(frozen[9].history), 1e-14 * stored);
  EXPECT_GT(frozen[10].dissipated, 0.0);
}

// Six cohesive spheres (gamma = 2e-3 J/m^2: an adhesion range of about 5 steps of their motion)
// bouncing in a box periodic in x and y between a floor and a ceiling, with friction: counts the
// steps at which a pair in the adhesion range without overlap holds springs, and the largest
// deviation of the energy budget's balance over the energy that went through its channels.
struct CohesiveBox {
  int frozenPairSteps = 0;
  double budgetError = 0.0, dissipated = 0.0, reference = 0.0;
};
CohesiveBox cohesiveBox(const std::string& springs, const std::string& name) {
  const double L = 150e-6;
  const double radii[6] = {12e-6, 25e-6, 15e-6, 22e-6, 18e-6, 20e-6};
  const SpeciesParameters sp = makeSpecies(1e-5, 0.5, 0.5 * mass(12e-6), 0.5, 0.05, 2e-3);
  Scene s;
  CohesiveBox box;
  double b0 = NAN;
  s.setup = [&](Scene& sc) {
    sc.species().add(sp);
    sc.setGravity(Vec3(0, 0, -gravity));
    sc.periodicBox().setPeriodic(0, 0.0, L);
    sc.periodicBox().setPeriodic(1, 0.0, L);
    sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
    sc.addWall<PlaneWall>(-Vec3::UnitZ(), Vec3(0, 0, L));
    for (int k = 0; k < 6; ++k) {
      const Vec3 x((k % 3 + 0.5) * L / 3, (k / 3 + 0.5) * L / 2, 45e-6 + 15e-6 * k);
      const Vec3 v(0.1 * std::cos(k), 0.1 * std::sin(2 * k), 0.08 * std::cos(3 * k));
      sc.particles().add(x, v, radii[k], test::density, 0);
      box.reference += 0.5 * mass(radii[k]) * v.squaredNorm();
    }
  };
  s.after = [&](Scene& sc) {
    const ParticleStore& p = sc.particles();
    const NeighbourList& nl = sc.neighbourList();
    for (std::size_t i = 0; i < std::min(p.size(), nl.listedSlots()); ++i)
      for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        const double sumR = p.radius[i] + p.radius[j];
        const double overlap = sumR - (p.position[i] - p.position[j] - sc.periodicBox().shift(nl.image[k])).norm();
        const double range = Law::range(sc.species().pair(0, 0), p.radius[i] * p.radius[j] / sumR);
        if (overlap <= 0.0 && overlap > -range && sc.forceEngine().pairHistoryNorm(k) > 0.0) ++box.frozenPairSteps;
      }
    const EnergyBudget e = sc.energy();
    if (std::isnan(b0)) b0 = e.balance();
    box.budgetError = std::max(box.budgetError, std::abs(e.balance() - b0));
  };
  s.proceed = [&](Scene& sc) { return sc.steps() < 40000; };
  s.run(name, 1.0, {"--time-step-ratio", "0.02", "--adhesion-range-springs", springs});
  const EnergyBudget end = s.energy();
  box.dissipated = end.dissipated;
  box.budgetError /= end.dissipated + std::abs(end.wallWork);
  return box;
}

TEST(AdhesionRangeSprings, FrozenSpringsKeepTheEnergyBudgetClosed) {
  // The frozen springs' energy stays in the stored (elastic) energy until they act again or are
  // released on leaving the range (booked as dissipated then): the balance closes as well as with
  // drop, to the integration error of the conservative forces (3e-4 of the energy through the
  // dissipative channels, the bound of KernelEnergy.BudgetClosesWithDampingFrictionAdhesionAndMovingFloor).
  const CohesiveBox frozen = cohesiveBox("freeze", "freeze_budget");
  const CohesiveBox dropped = cohesiveBox("drop", "drop_budget");
  std::cout << "cohesive box: steps with springs held in the adhesion range " << frozen.frozenPairSteps
            << " (freeze), " << dropped.frozenPairSteps << " (drop); budget error " << frozen.budgetError
            << " (freeze), " << dropped.budgetError << " (drop); dissipated / E0 " << frozen.dissipated / frozen.reference
            << "\n";
  EXPECT_GT(frozen.frozenPairSteps, 50);
  EXPECT_EQ(dropped.frozenPairSteps, 0);
  EXPECT_GT(frozen.dissipated, 0.3 * frozen.reference);
  EXPECT_LT(frozen.budgetError, 3e-4);
  EXPECT_LT(dropped.budgetError, 3e-4);
}

TEST(AdhesionForceMax, KernelTakesTheSpeciesForceFromTheMedianPair) {
  // --adhesion-force-max species: f_max of every pair of species is that of two particles of the
  // median radius the run's time step refers to (the PSD's D50/2 in the powder drivers).
  for (const char* rule : {"pair", "species"}) {
    Scene s;
    const double gamma = 1e-4, medianRadius = 9e-6;
    s.setup = [&](Scene& sc) {
      sc.species().add(makeSpecies(2e-5, 0.5, mass(20e-6), 0.0, 0.0, gamma));
      sc.setRadiiForTimeStep(5e-6, medianRadius, 20e-6);
      sc.addWall<PlaneWall>(Vec3::UnitZ(), Vec3::Zero());
      sc.particles().add(Vec3(0, 0, 20e-6), Vec3::Zero(), 20e-6, test::density, 0);
    };
    s.run(std::string("force_max_") + rule, 1e-6, {"--adhesion-force-max", rule});
    const bool perSpecies = std::string(rule) == "species";
    EXPECT_EQ(s.species().adhesionReferenceRadius(), perSpecies ? 0.5 * medianRadius : 0.0);
    EXPECT_NEAR(s.species().pair(0, 0).adhesionForceMax, perSpecies ? 1.5 * M_PI * gamma * 0.5 * medianRadius : 0.0,
                1e-25);
    EXPECT_EQ(s.forceEngine().describe(), "normal linear, tangential none, rolling none, cohesion linear");
    std::string recorded;
    for (const auto& [key, text] : s.summary().entries())
      if (key == "adhesion_force_max") recorded = text;
    EXPECT_EQ(recorded, rule);
  }
}

}  // namespace
}  // namespace dpm
