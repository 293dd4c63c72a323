#include "Species/SpeciesParameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dpm {

void SpeciesParameters::setNormal(double stiffness, double damping) {
  normalStiffness = stiffness;
  normalDamping = damping;
  slidingStiffness = stiffness * 2.0 / 7.0;
  slidingDamping = damping * 2.0 / 7.0;
  rollingStiffness = stiffness * 2.0 / 5.0;
  rollingDamping = damping * 2.0 / 5.0;
  adhesionStiffness = 0.5 * stiffness;
}

void SpeciesParameters::setCollisionTimeAndRestitution(double tc, double e, double effectiveMass) {
  if (!(tc > 0.0) || !(e > 0.0) || e > 1.0 || !(effectiveMass > 0.0))
    throw std::invalid_argument("collision time and mass must be positive and 0 < restitution <= 1");
  const double logE = std::log(e);
  setNormal(effectiveMass * (M_PI * M_PI + logE * logE) / (tc * tc), -2.0 * effectiveMass * logE / tc);
}

double SpeciesParameters::adhesionForcePerRadius() const { return 1.5 * M_PI * surfaceEnergy; }

OscillatorProperties oscillator(double stiffness, double damping, double mass, DashpotVelocity dashpots) {
  OscillatorProperties p{};
  const double w0 = std::sqrt(stiffness / mass);
  const double g = damping / (2.0 * mass);
  p.undampedHalfPeriod = M_PI / w0;
  p.overdamped = g >= w0;
  if (p.overdamped) {
    p.collisionTime = std::numeric_limits<double>::infinity();
    p.restitution = 0.0;
  } else {
    p.collisionTime = M_PI / std::sqrt(w0 * w0 - g * g);
    p.restitution = std::exp(-g * p.collisionTime);
  }
  // Kick-drift-kick with the dashpot evaluated at the half-step velocity: the amplification matrix
  // has trace 2 - w0^2 dt^2 - 2 g dt and determinant 1 - 2 g dt; Jury's criterion gives
  // dt <= 2 (sqrt(g^2 + w0^2) - g) / w0^2.
  // With the predicted velocity v(t + dt/2) + dt/2 a(t) the last step's force is a third state:
  // z^3 + (w0^2 dt^2 + 3 g dt - 2) z^2 + (1 - 4 g dt) z + g dt, for which Jury's criterion gives
  // w0^2 dt^2 < 4 - 8 g dt (its other conditions hold there): the same form with 2 g for g.
  const double lag = dashpots == DashpotVelocity::predicted ? 2.0 * g : g;
  p.stableTimeStep = 2.0 * (std::sqrt(lag * lag + w0 * w0) - lag) / (w0 * w0);
  return p;
}

double sphereMass(double radius, double density) { return density * 4.0 / 3.0 * M_PI * radius * radius * radius; }

namespace {
double effectiveMass(double mi, double mj) { return mj > 0.0 ? mi * mj / (mi + mj) : mi; }
}  // namespace

OscillatorProperties normalCollision(const SpeciesParameters& s, double radiusI, double radiusJ) {
  const double mi = sphereMass(radiusI, s.density);
  const double mj = radiusJ > 0.0 ? sphereMass(radiusJ, s.density) : 0.0;
  return oscillator(s.normalStiffness, s.normalDamping, effectiveMass(mi, mj));
}

double stableTimeStep(const SpeciesParameters& s, double radiusI, double radiusJ, DashpotVelocity dashpots) {
  const double mi = sphereMass(radiusI, s.density);
  const bool wall = radiusJ <= 0.0;
  const double mj = wall ? 0.0 : sphereMass(radiusJ, s.density);
  const double invMass = 1.0 / mi + (wall ? 0.0 : 1.0 / mj);
  const double invInertiaI = 1.0 / (0.4 * mi * radiusI * radiusI);
  const double invInertiaJ = wall ? 0.0 : 1.0 / (0.4 * mj * radiusJ * radiusJ);
  double dt = oscillator(s.normalStiffness, s.normalDamping, 1.0 / invMass, dashpots).stableTimeStep;
  // Sliding spring: moves the contact point through translation and rotation of both partners.
  const double slidingInv = invMass + radiusI * radiusI * invInertiaI + radiusJ * radiusJ * invInertiaJ;
  dt = std::min(dt, oscillator(s.slidingStiffness, s.slidingDamping, 1.0 / slidingInv, dashpots).stableTimeStep);
  // Rolling spring: torque arm and drive are the effective diameter 2 R_eff.
  const double reff = wall ? radiusI : radiusI * radiusJ / (radiusI + radiusJ);
  const double arm = 2.0 * reff;
  const double rollingInv = arm * arm * (invInertiaI + invInertiaJ);
  dt = std::min(dt, oscillator(s.rollingStiffness, s.rollingDamping, 1.0 / rollingInv, dashpots).stableTimeStep);
  return dt;
}

}  // namespace dpm
