#include "Species/HertzCollision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dpm {

double hertzMaximumOverlap(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed) {
  return std::pow(15.0 * effectiveMass * speed * speed / (16.0 * effectiveModulus * std::sqrt(effectiveRadius)), 0.4);
}

double hertzContactTime(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed) {
  // 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^2.5) = 2.9432752 delta_max / v
  return 2.9432752 * hertzMaximumOverlap(effectiveModulus, effectiveRadius, effectiveMass, speed) / speed;
}

double hertzRestitution(double dampingFactor) {
  // units m* = 1, 4/3 E* sqrt(R*) = 1, v = 1: x'' = -x^1.5 - c sqrt(1.5) x^0.25 x'  (RK4)
  const double c = dampingFactor * std::sqrt(1.5);
  auto acceleration = [c](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  double x = 0.0, v = 1.0;
  const double h = 2e-4;  // the undamped contact lasts about 3.3 time units
  for (int k = 0; k < 1000000; ++k) {
    const double a1 = acceleration(x, v);
    const double a2 = acceleration(x + 0.5 * h * v, v + 0.5 * h * a1);
    const double a3 = acceleration(x + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2);
    const double a4 = acceleration(x + h * (v + 0.5 * h * a2), v + h * a3);
    const double xn = x + h * (v + h * (a1 + a2 + a3) / 6.0);
    const double vn = v + h * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0;
    if (xn < 0.0) {  // the contact ends within the step: interpolate the exit speed
      const double f = x / (x - xn);
      return -(v + f * (vn - v));
    }
    x = xn, v = vn;
  }
  return 0.0;  // overdamped: it never leaves
}

OscillatorProperties hertzCollision(const PairParameters& p, double density, double radiusI, double radiusJ,
                                    double speed, DashpotVelocity dashpots) {
  const bool wall = radiusJ <= 0.0;
  const double mi = sphereMass(radiusI, density), mj = wall ? 0.0 : sphereMass(radiusJ, density);
  const double mass = wall ? mi : mi * mj / (mi + mj);
  const double reff = wall ? radiusI : radiusI * radiusJ / (radiusI + radiusJ);
  OscillatorProperties o{};
  const double e = hertzRestitution(p.hertzDampingFactor);
  o.restitution = e;
  o.overdamped = !(e > 0.0);
  o.undampedHalfPeriod = hertzContactTime(p.effectiveModulus, reff, mass, speed);
  o.collisionTime = o.overdamped ? std::numeric_limits<double>::infinity() : o.undampedHalfPeriod;
  // the stiffest moment of the contact: its largest overlap
  const double a = std::sqrt(reff * hertzMaximumOverlap(p.effectiveModulus, reff, mass, speed));
  const double normalStiffness = 2.0 * p.effectiveModulus * a;
  o.stableTimeStep =
      oscillator(normalStiffness, p.hertzDampingFactor * std::sqrt(normalStiffness * mass), mass, dashpots)
          .stableTimeStep;
  if (p.slidingFriction > 0.0) {  // Mindlin's spring moves the contact point of both partners
    const double invInertiaI = 1.0 / (0.4 * mi * radiusI * radiusI);
    const double invInertiaJ = wall ? 0.0 : 1.0 / (0.4 * mj * radiusJ * radiusJ);
    const double slidingMass =
        1.0 / (1.0 / mass + radiusI * radiusI * invInertiaI + (wall ? 0.0 : radiusJ * radiusJ * invInertiaJ));
    const double tangentialStiffness = 8.0 * p.effectiveShearModulus * a;
    o.stableTimeStep = std::min(
        o.stableTimeStep, oscillator(tangentialStiffness, p.hertzDampingFactor * std::sqrt(tangentialStiffness * mass),
                                     slidingMass, dashpots).stableTimeStep);
  }
  return o;
}

}  // namespace dpm
