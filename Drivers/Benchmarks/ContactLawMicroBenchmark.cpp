// Google Benchmark: one contact's response for each composition of effects, i.e. what each
// effect costs in the innermost loop (a composition without an effect has none of its code).
#include <benchmark/benchmark.h>

#include "Species/ContactLaw.h"

using namespace dpm;

namespace {
template <class Law>
void respond(benchmark::State& state) {
  SpeciesParameters s;
  s.slidingFriction = 0.5;
  s.rollingFriction = 0.1;
  s.surfaceEnergy = 1e-4;
  const PairParameters p = PairParameters::from(s);
  ContactGeometry g;
  g.normal = Vec3(0.6, 0.0, 0.8);
  g.overlap = 1e-7;
  g.overlapRate = 1e-3;
  g.contactVelocity = Vec3(1e-3, 2e-4, -3e-4);
  g.relativeSpin = Vec3(10.0, -5.0, 2.0);
  g.armI = g.armJ = 18.5e-6;
  g.effectiveRadius = 9.25e-6;
  Vec3 sliding = Vec3::Zero(), rolling = Vec3::Zero();
  for (auto _ : state) {
    ContactResponse r;
    Law::respond(p, g, 2.4e-7, &sliding, &rolling, r);
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
using LV = LinearViscoelastic;
using SF = SlidingFriction;
using RF = RollingFriction;
using RA = ReversibleAdhesion;
}  // namespace

BENCHMARK(respond<ContactLaw<LV>>)->Name("normal");
BENCHMARK(respond<ContactLaw<LV, RA>>)->Name("normal+adhesion");
BENCHMARK(respond<ContactLaw<LV, SF>>)->Name("normal+sliding");
BENCHMARK(respond<ContactLaw<LV, SF, RF>>)->Name("normal+sliding+rolling");
BENCHMARK(respond<ContactLaw<LV, SF, RF, RA>>)->Name("full");
BENCHMARK_MAIN();
