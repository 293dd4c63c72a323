#pragma once
// The velocity-Verlet sweeps over the particles, on raw arrays: the half-kicks with the energy they
// book by cause, the drift and the reset of the forces, and the crossing pairs' shares. Each
// particle's arithmetic is written out in the order Eigen's Vec3 expressions would do it (a dot
// product is (x x' + y y') + z z'), so that the sweeps give the same bits as the per-particle
// code they replace, whatever path (scalar or vector) runs them.
#include <cstddef>

#include "Base/ParticleStore.h"
#include "Kernel/EnergyBudget.h"
#include "Kernel/ForceLoop.h"

namespace dpm {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the sweeps read Vec3 arrays as 3 doubles per slot");

// One sweep's view of the particle and dissipation arrays (3 doubles per slot for the vectors).
// The predicted velocities are null unless the store has them (--dashpot-velocity predicted).
struct KickArrays {
  double *position, *velocity, *angularVelocity, *force, *torque;
  double *nonConservativeForce, *dampingForce, *rollingTorque;
  double *predictedVelocity, *predictedAngularVelocity;
  const double *mass, *inverseMass, *inverseInertia;
  double *total, *normal, *rolling;  // Dissipation

  static double* flat(std::vector<Vec3>& v) { return reinterpret_cast<double*>(v.data()); }
  static double* flatOrNull(std::vector<Vec3>& v) { return v.empty() ? nullptr : flat(v); }
  KickArrays(ParticleStore& p, Dissipation& d)
      : position(flat(p.position)), velocity(flat(p.velocity)),
        angularVelocity(flat(p.angularVelocity)), force(flat(p.force)),
        torque(flat(p.torque)), nonConservativeForce(flat(p.nonConservativeForce)),
        dampingForce(flat(p.dampingForce)), rollingTorque(flat(p.rollingTorque)),
        predictedVelocity(flatOrNull(p.predictedVelocity)),
        predictedAngularVelocity(flatOrNull(p.predictedAngularVelocity)),
        mass(p.mass.data()), inverseMass(p.inverseMass.data()), inverseInertia(p.inverseInertia.data()),
        total(d.total.data()), normal(d.normal.data()), rolling(d.rolling.data()) {}
};

namespace kick {
using Map3 = Eigen::Map<Vec3>;
using ConstMap3 = Eigen::Map<const Vec3>;

// v += F/m h, w += T/I h for slot i, and the work of the non-conservative forces and torques
// booked as dissipation: -(h/2) F_nc . (v_before + v_after), and so on (the per-particle code
// the sweeps replace, word for word).
inline void one(const KickArrays& a, std::size_t i, double halfStep) {
  const std::size_t k = 3 * i;
  Map3 v(a.velocity + k), w(a.angularVelocity + k);
  const ConstMap3 torque(a.torque + k);
  const Vec3 v0 = v, w0 = w;
  v += (halfStep * a.inverseMass[i]) * ConstMap3(a.force + k);
  w += (halfStep * a.inverseInertia[i]) * torque;
  const Vec3 vSum = v0 + v, wSum = w0 + w;
  a.total[i] -= 0.5 * halfStep * (ConstMap3(a.nonConservativeForce + k).dot(vSum) + torque.dot(wSum));
  a.normal[i] -= 0.5 * halfStep * ConstMap3(a.dampingForce + k).dot(vSum);
  a.rolling[i] -= 0.5 * halfStep * ConstMap3(a.rollingTorque + k).dot(wSum);
}

// After the first half-kick, before the forces are reset: the full-step velocity the dashpots see,
// predicted from the last step's forces, v(t + dt/2) + dt/2 F(t)/m (written as the kick writes
// v += dt/2 F/m), and the angular one likewise when there is room for it.
inline void predict(const KickArrays& a, std::size_t i, double halfStep) {
  const std::size_t k = 3 * i;
  Map3(a.predictedVelocity + k) = ConstMap3(a.velocity + k) + (halfStep * a.inverseMass[i]) * ConstMap3(a.force + k);
  if (a.predictedAngularVelocity)
    Map3(a.predictedAngularVelocity + k) =
        ConstMap3(a.angularVelocity + k) + (halfStep * a.inverseInertia[i]) * ConstMap3(a.torque + k);
}

// The forces start again from the weight, without torque.
inline void resetForces(const KickArrays& a, std::size_t i, const Vec3& gravity) {
  const std::size_t k = 3 * i;
  Map3(a.force + k) = a.mass[i] * gravity;
  Map3(a.nonConservativeForce + k).setZero();
  Map3(a.dampingForce + k).setZero();
  Map3(a.torque + k).setZero();
  Map3(a.rollingTorque + k).setZero();
}

// x += v dt, then the forces start again from the weight.
inline void driftAndReset(const KickArrays& a, std::size_t i, double dt, const Vec3& gravity) {
  Map3(a.position + 3 * i) += dt * ConstMap3(a.velocity + 3 * i);
  resetForces(a, i, gravity);
}
}  // namespace kick

// The sweeps of slots [first, last) of a step without external forces, on the path vectorPath()
// gives (Kernel/VectorPath.h).
// First: half-kick with the old forces, the predicted velocities (when `a` has them), drift, reset
// of the forces.
void firstHalfSweep(const KickArrays& a, std::size_t first, std::size_t last, double dt, const Vec3& gravity);
// Second: the crossing pairs' shares (ascending, see addCrossingShares), then the half-kick.
void secondHalfSweep(const KickArrays& a, ParticleStore& p, const NeighbourList& nl, const PairPassScratch& scratch,
                     bool torques, std::size_t first, std::size_t last, double dt);

}  // namespace dpm
