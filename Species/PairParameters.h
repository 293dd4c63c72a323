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

// Species and their pairwise constants. Pair (a, b) defaults to species a's constants when a == b
// and to the mean of both species' constants otherwise; set() overrides any pair.
class SpeciesTable {
 public:
  std::size_t add(const SpeciesParameters& s);
  void set(std::size_t a, std::size_t b, const SpeciesParameters& mixed);
  std::size_t size() const { return species_.size(); }
  const SpeciesParameters& operator[](std::size_t a) const { return species_[a]; }
  const SpeciesParameters& mixed(std::size_t a, std::size_t b) const { return mixed_[a * size() + b]; }
  const PairParameters& pair(std::size_t a, std::size_t b) const { return pairs_[a * size() + b]; }
  const PairParameters* pairData() const { return pairs_.data(); }
  bool usesSliding() const;
  bool usesRolling() const;
  bool usesAdhesion() const;

 private:
  std::vector<SpeciesParameters> species_;
  std::vector<SpeciesParameters> mixed_;
  std::vector<PairParameters> pairs_;
};

}  // namespace dpm
