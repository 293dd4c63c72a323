#pragma once
// The species of a scene and the contact constants of every pair of them.
#include <cstddef>
#include <vector>

#include "Species/PairParameters.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

// Species and their pairwise constants. Pair (a, b) defaults to species a's constants when a == b
// and to the mean of both species' constants otherwise (friction, stiffness, damping, surface
// energy, restitution, cohesion energy density); set() overrides any pair. The Hertz moduli are
// never averaged: E* and G* of a pair always follow from both species' E and nu. With a reference
// radius set, each pair's constant f_max of the linear adhesion follows from its surface energy.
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
  // --adhesion-force-max species: every pair's adhesionForceMax becomes that of two particles of
  // effective radius r (D50/4 for the D50 pair), whatever the sizes of the partners, for walls too
  // (now and for pairs added or set later).
  void setAdhesionReferenceRadius(double r);
  double adhesionReferenceRadius() const { return adhesionReferenceRadius_; }

 private:
  PairParameters makePair(std::size_t a, std::size_t b) const;
  std::vector<SpeciesParameters> species_;
  std::vector<SpeciesParameters> mixed_;
  std::vector<PairParameters> pairs_;
  double adhesionReferenceRadius_ = 0.0;
};

}  // namespace dpm
