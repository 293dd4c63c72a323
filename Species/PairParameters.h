#pragma once
// The contact constants of one interacting pair of species, in the form the force loop reads.
#include <vector>

#include "Species/SpeciesParameters.h"

namespace dpm {

struct PairParameters {
  double normalStiffness = 0, normalDamping = 0;
  double slidingStiffness = 0, slidingDamping = 0, slidingFriction = 0;
  double rollingStiffness = 0, rollingDamping = 0, rollingFriction = 0;
  double adhesionForcePerRadius = 0;  // f_max / R_eff
  double adhesionStiffness = 0;

  static PairParameters from(const SpeciesParameters& s) {
    PairParameters p;
    p.normalStiffness = s.normalStiffness;
    p.normalDamping = s.normalDamping;
    p.slidingStiffness = s.slidingStiffness;
    p.slidingDamping = s.slidingDamping;
    p.slidingFriction = s.slidingFriction;
    p.rollingStiffness = s.rollingStiffness;
    p.rollingDamping = s.rollingDamping;
    p.rollingFriction = s.rollingFriction;
    p.adhesionForcePerRadius = s.adhesionForcePerRadius();
    p.adhesionStiffness = s.adhesionStiffness;
    return p;
  }
};

}  // namespace dpm
