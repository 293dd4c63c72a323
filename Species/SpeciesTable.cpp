#include "Species/SpeciesTable.h"

namespace dpm {

namespace {
SpeciesParameters mean(const SpeciesParameters& a, const SpeciesParameters& b) {
  SpeciesParameters m;
  auto avg = [](double x, double y) { return 0.5 * (x + y); };
  m.density = avg(a.density, b.density);
  m.normalStiffness = avg(a.normalStiffness, b.normalStiffness);
  m.normalDamping = avg(a.normalDamping, b.normalDamping);
  m.slidingStiffness = avg(a.slidingStiffness, b.slidingStiffness);
  m.slidingDamping = avg(a.slidingDamping, b.slidingDamping);
  m.rollingStiffness = avg(a.rollingStiffness, b.rollingStiffness);
  m.rollingDamping = avg(a.rollingDamping, b.rollingDamping);
  m.slidingFriction = avg(a.slidingFriction, b.slidingFriction);
  m.rollingFriction = avg(a.rollingFriction, b.rollingFriction);
  m.surfaceEnergy = avg(a.surfaceEnergy, b.surfaceEnergy);
  m.adhesionStiffness = avg(a.adhesionStiffness, b.adhesionStiffness);
  m.restitution = avg(a.restitution, b.restitution);
  m.cohesionEnergyDensity = avg(a.cohesionEnergyDensity, b.cohesionEnergyDensity);
  // the moduli are not mixed here: PairParameters takes E* and G* from both species
  m.youngsModulus = a.youngsModulus;
  m.poissonRatio = a.poissonRatio;
  return m;
}
}  // namespace

std::size_t SpeciesTable::add(const SpeciesParameters& s) {
  const std::size_t old = size();
  std::vector<SpeciesParameters> all = species_;
  all.push_back(s);
  std::vector<SpeciesParameters> mixed(all.size() * all.size());
  for (std::size_t a = 0; a < all.size(); ++a)
    for (std::size_t b = 0; b < all.size(); ++b)
      mixed[a * all.size() + b] = (a < old && b < old) ? mixed_[a * old + b] : (a == b ? all[a] : mean(all[a], all[b]));
  species_.swap(all);
  mixed_.swap(mixed);
  pairs_.resize(mixed_.size());
  for (std::size_t a = 0; a < size(); ++a)
    for (std::size_t b = 0; b < size(); ++b) pairs_[a * size() + b] = makePair(a, b);
  return old;
}

void SpeciesTable::set(std::size_t a, std::size_t b, const SpeciesParameters& m) {
  mixed_[a * size() + b] = m;
  mixed_[b * size() + a] = m;
  pairs_[a * size() + b] = makePair(a, b);
  pairs_[b * size() + a] = makePair(b, a);
}

void SpeciesTable::setAdhesionReferenceRadius(double r) {
  adhesionReferenceRadius_ = r;
  for (std::size_t a = 0; a < size(); ++a)
    for (std::size_t b = 0; b < size(); ++b) pairs_[a * size() + b] = makePair(a, b);
}

PairParameters SpeciesTable::makePair(std::size_t a, std::size_t b) const {
  PairParameters p = PairParameters::from(mixed_[a * size() + b], species_[a], species_[b]);
  p.adhesionForceMax = p.adhesionForcePerRadius * adhesionReferenceRadius_;
  return p;
}

bool SpeciesTable::usesSliding() const {
  for (const auto& m : mixed_) if (m.usesSliding()) return true;
  return false;
}
bool SpeciesTable::usesRolling() const {
  for (const auto& m : mixed_) if (m.usesRolling()) return true;
  return false;
}
bool SpeciesTable::usesAdhesion() const {
  for (const auto& m : mixed_) if (m.usesAdhesion()) return true;
  return false;
}

}  // namespace dpm
