#pragma once
// When a poured powder is at rest: its kinetic energy (translation and rotation) is below a
// fraction of M g D50, the work of lifting all of it by one median diameter. A ratio r means an
// rms speed of about sqrt(2 r g D50) (r = 1e-4: 0.27 mm/s for the paper's D50 of 37 um).
#include <cmath>

#include "Base/ParticleStore.h"

namespace dpm {

inline double kineticEnergy(const ParticleStore& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() + p.inertia(i) * p.angularVelocity[i].squaredNorm());
  return e;
}

// Kinetic energy over M g D50 (0 without particles).
inline double kineticEnergyRatio(const ParticleStore& p, double gravity, double d50) {
  double mass = 0.0;
  for (double m : p.mass) mass += m;
  return mass > 0.0 ? kineticEnergy(p) / (mass * gravity * d50) : 0.0;
}

}  // namespace dpm
