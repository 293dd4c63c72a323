#pragma once
// The pair pass of the linear spring-dashpot laws (the paper's models: linear normal law with any
// of sliding friction, the rolling spring and reversible adhesion), 4 pairs at a time with AVX2.
// Each lane does the arithmetic of ContactLaw::respond and detail::pairResponse in the same order,
// branches become selects, and the responses are summed pair by pair in the order of
// addPairForces, so that the results are the same bits as the scalar pass.
#include <cstddef>

#include "Kernel/Avx2.h"

namespace dpm {

class ParticleStore;
class NeighbourList;
class SpeciesTable;
class PeriodicBox;
struct Dissipation;
struct ForceTally;
struct PairPassScratch;
class ThreadPool;

// Where the springs of each listed pair lie: pair k's sliding spring at history + k stride +
// slidingOffset (3 doubles), its rolling spring at ... + rollingOffset.
struct PairSprings {
  double* history = nullptr;
  std::size_t stride = 0, slidingOffset = 0, rollingOffset = 0;
};

// AdhesionPerSpecies: f_max is PairParameters::adhesionForceMax (else adhesionForcePerRadius R_eff);
// freezeRangeSprings: the springs of pairs in the adhesion range without overlap are kept (else
// released), as AdhesionRangeSprings says; predictedDashpots: the dashpots see the particles'
// predicted velocities (DashpotVelocity::predicted).
#if DPM_HAS_AVX2
template <bool Sliding, bool Rolling, bool Adhesion, bool AdhesionPerSpecies>
void addLinearPairForcesAvx2(ParticleStore& p, const NeighbourList& nl, const PairSprings& springs,
                             const SpeciesTable& table, const PeriodicBox& box, double dt, bool freezeRangeSprings,
                             bool predictedDashpots, Dissipation& dissipation, ForceTally& tally,
                             PairPassScratch& scratch, ThreadPool& pool);
#endif

}  // namespace dpm
