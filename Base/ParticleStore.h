#pragma once
// Particle state as a structure of arrays: one contiguous array per quantity, indexed by the
// particle's current slot. Slots change only when the neighbour list is rebuilt (deletion,
// reordering); the stable id identifies a particle for the whole run. No I/O here: the restart
// form is in IO/ParticleStoreRestart.h.
#include <cstdint>
#include <vector>

#include "Base/Vec3.h"

namespace dpm {

class ParticleStore {
 public:
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angularVelocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<Vec3> nonConservativeForce;  // dashpot and friction part of `force` (energy bookkeeping)
  std::vector<Vec3> dampingForce;          // its normal-dashpot part
  std::vector<Vec3> rollingTorque;         // the rolling-friction part of `torque`
  // The full-step velocities the dashpots see with --dashpot-velocity predicted, set by the first
  // half-kick of each step (the angular ones only when the law has torques); empty otherwise.
  std::vector<Vec3> predictedVelocity;
  std::vector<Vec3> predictedAngularVelocity;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inverseMass;
  std::vector<double> inverseInertia;
  std::vector<std::uint32_t> species;
  std::vector<std::uint64_t> id;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  // Adds a solid sphere; mass and moment of inertia follow from the density. Returns its slot.
  std::size_t add(const Vec3& x, const Vec3& v, double r, double density, std::uint32_t speciesIndex,
                  const Vec3& w = Vec3::Zero());

  // Keeps the slots listed in newToOld (in that order) and drops the rest.
  void permute(const std::vector<std::uint32_t>& newToOld);

  double volume(std::size_t i) const;
  // sqrt(sum m v^2 / sum m): the mass-weighted rms speed (0 without particles)
  double rmsSpeed() const;
  double inertia(std::size_t i) const { return 1.0 / inverseInertia[i]; }
  std::uint64_t nextId() const { return nextId_; }
  void setNextId(std::uint64_t next) { nextId_ = next; }
  void clear();
  std::size_t memoryBytes() const;  // held by the arrays (their capacity)
  void shrinkToFit();               // gives back what the arrays hold beyond their size

 private:
  std::uint64_t nextId_ = 0;
};

}  // namespace dpm
