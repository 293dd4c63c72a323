// Google Benchmark: one contact's response for each composition of effects, i.e. what each
// effect costs in the innermost loop (a composition without an effect has none of its code).
#include <benchmark/benchmark.h>

#include <string>

#include "Species/ContactModels.h"

using namespace dpm;

namespace {
template <class Law>
void respond(benchmark::State& state) {
  SpeciesParameters s;
  s.slidingFriction = 0.5;
  s.rollingFriction = 0.1;
  if constexpr (Law::adhesion) {
    if (std::string(Law::CohesionModel::name) == "sjkr") s.cohesionEnergyDensity = 3e4;
    else s.surfaceEnergy = 1e-4;
  }
  s.youngsModulus = 5e6;  // a soft powder modulus of about the paper's stiffness
  s.poissonRatio = 0.3;
  s.restitution = 0.5;
  const PairParameters p = PairParameters::from(s);
  ContactGeometry g;
  g.normal = Vec3(0.6, 0.0, 0.8);
  g.overlap = 1e-7;
  g.overlapRate = 1e-3;
  g.contactVelocity = g.dashpotContactVelocity = Vec3(1e-3, 2e-4, -3e-4);
  g.relativeSpin = g.dashpotSpin = Vec3(10.0, -5.0, 2.0);
  g.armI = g.armJ = 18.5e-6;
  g.effectiveRadius = 9.25e-6;
  g.effectiveMass = 0.5 * sphereMass(18.5e-6, s.density);
  typename Law::History h;
  for (auto _ : state) {
    ContactResponse r;
    Law::respond(p, g, 2.4e-7, h, r);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
using LV = LinearViscoelastic;
using SF = SlidingFriction;
using RF = RollingFriction;
using RA = ReversibleAdhesion;
using HZ = HertzViscoelastic;
using MS = MindlinSliding;
using CDT = RollingConstantTorque;
using JKR = SimplifiedJkr;
}  // namespace

BENCHMARK(respond<ContactLaw<LV>>)->Name("normal");
BENCHMARK(respond<ContactLaw<LV, NoSliding, NoRolling, RA>>)->Name("normal+adhesion");
BENCHMARK(respond<ContactLaw<LV, SF>>)->Name("normal+sliding");
BENCHMARK(respond<ContactLaw<LV, SF, RF>>)->Name("normal+sliding+rolling");
BENCHMARK(respond<ContactLaw<LV, SF, RF, RA>>)->Name("full");
BENCHMARK(respond<ContactLaw<HZ>>)->Name("hertz");
BENCHMARK(respond<ContactLaw<HZ, MS>>)->Name("hertz+mindlin");
BENCHMARK(respond<ContactLaw<HZ, MS, CDT>>)->Name("hertz+mindlin+cdt");
BENCHMARK(respond<ContactLaw<HZ, MS, CDT, JKR>>)->Name("hertz full (sjkr)");
BENCHMARK_MAIN();
