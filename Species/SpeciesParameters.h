#pragma once
// Material and contact parameters of one species, with the closed forms that tell what they mean
// (collision time, restitution, stable time step) for a given pair of radii.
#include <limits>
#include <string>

#include "Species/DashpotVelocity.h"

namespace dpm {

struct SpeciesParameters {
  // Table 1 of the paper (Ti-6Al-4V, MercuryDPM units: SI).
  double density = 4430.0;           // kg/m^3
  double normalStiffness = 2.2;      // k_n, kg/s^2
  double normalDamping = 3.3e-6;     // eta_n, kg/s
  double slidingStiffness = 2.2 * 2.0 / 7.0;   // k_s = 2/7 k_n
  double slidingDamping = 3.3e-6 * 2.0 / 7.0;  // eta_s = 2/7 eta_n
  double rollingStiffness = 2.2 * 2.0 / 5.0;   // k_r = 2/5 k_n
  double rollingDamping = 3.3e-6 * 2.0 / 5.0;  // eta_r = 2/5 eta_n
  double slidingFriction = 0.0;      // mu_s
  double rollingFriction = 0.0;      // mu_r
  double surfaceEnergy = 0.0;        // gamma, J/m^2
  double adhesionStiffness = 1.1;    // k_adh = 0.5 k_n, kg/s^2
  // Hertz-Mindlin materials (used by --normal hertz, --tangential mindlin, --cohesion sjkr)
  double youngsModulus = 0.0;        // E, Pa (+inf: a rigid body, e.g. a wall)
  double poissonRatio = 0.25;        // nu
  double restitution = 0.5;          // e of the Hertz dashpot (LIGGGHTS/EDEM form)
  double cohesionEnergyDensity = 0.0;  // k_c of the simplified JKR, J/m^3

  // Sets k_n and eta_n; tangential and rolling constants follow the paper's 2/7 and 2/5 ratios,
  // k_adh follows 0.5 k_n.
  void setNormal(double stiffness, double damping);
  // Sets k_n and eta_n so that a pair of effective mass `effectiveMass` has collision time tc and
  // restitution e (0 < e <= 1), then applies the same ratios as setNormal.
  void setCollisionTimeAndRestitution(double tc, double e, double effectiveMass);

  bool usesSliding() const { return slidingFriction > 0.0; }
  bool usesRolling() const { return rollingFriction > 0.0; }
  bool usesAdhesion() const { return surfaceEnergy > 0.0 || cohesionEnergyDensity > 0.0; }
  double shearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonRatio)); }
  // f_max = 3/2 pi gamma R_eff (JKR pull-off force), as a prefactor of R_eff.
  double adhesionForcePerRadius() const;
};

// Damped harmonic oscillator of stiffness k, damping eta and (effective) mass m.
struct OscillatorProperties {
  double collisionTime;    // pi / sqrt(w0^2 - g^2); +inf when overdamped
  double restitution;      // exp(-g tc); 0 when overdamped
  double undampedHalfPeriod;  // pi / w0
  double stableTimeStep;   // largest stable step of the kick-drift-kick scheme used by the Kernel
  bool overdamped;
};
// `dashpots`: the velocity the Kernel's dashpots see, on which the stable step depends.
OscillatorProperties oscillator(double stiffness, double damping, double mass,
                                DashpotVelocity dashpots = DashpotVelocity::halfStep);

double sphereMass(double radius, double density);

// Normal collision of two spheres (radiusJ = 0 means a flat wall, i.e. infinite mass).
OscillatorProperties normalCollision(const SpeciesParameters& s, double radiusI, double radiusJ);

// Largest stable time step over the normal, sliding and rolling modes of a pair
// (radiusJ = 0: particle against a wall).
double stableTimeStep(const SpeciesParameters& s, double radiusI, double radiusJ,
                      DashpotVelocity dashpots = DashpotVelocity::halfStep);

}  // namespace dpm
