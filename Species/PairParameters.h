#pragma once
// The contact constants of one interacting pair of species, in the form the force loop reads.
// Each slot model reads its own fields; the mixing rules that make them from two species are in
// SpeciesTable.
#include "Species/SpeciesParameters.h"

namespace dpm {

struct PairParameters {
  // linear spring-dashpot laws
  double normalStiffness = 0, normalDamping = 0;
  double slidingStiffness = 0, slidingDamping = 0;
  double rollingStiffness = 0, rollingDamping = 0;
  double adhesionForcePerRadius = 0;  // f_max / R_eff
  double adhesionForceMax = 0;        // f_max of --adhesion-force-max species (SpeciesTable sets it)
  double adhesionStiffness = 0;
  // Coulomb limits (every tangential and rolling model)
  double slidingFriction = 0, rollingFriction = 0;
  // Hertz-Mindlin laws: E*, G*, the damping factor 2 sqrt(5/6) (-beta) of the restitution, and the
  // simplified JKR's cohesion energy density
  double effectiveModulus = 0, effectiveShearModulus = 0, hertzDampingFactor = 0;
  double cohesionEnergyDensity = 0;

  // The pair of species a and b: the moduli E*, G* from both species' E and nu, everything else
  // from `mixed` (SpeciesTable's mean of a and b, or an explicit per-pair entry).
  static PairParameters from(const SpeciesParameters& mixed, const SpeciesParameters& a, const SpeciesParameters& b);
  static PairParameters from(const SpeciesParameters& s) { return from(s, s, s); }
};

// 2 sqrt(5/6) (-beta) of the Hertz dashpot for the restitution coefficient e (LIGGGHTS, EDEM).
double hertzDampingFactorFor(double restitution);

}  // namespace dpm
