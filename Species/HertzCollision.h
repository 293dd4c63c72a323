#pragma once
// Closed forms of a Hertz collision (Johnson 1985) at impact speed v, for a pair of effective
// modulus E*, radius R* and mass m*, and the restitution that the LIGGGHTS/EDEM dashpot gives.
#include "Species/PairParameters.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), without damping
double hertzMaximumOverlap(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed);
// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5), without damping
double hertzContactTime(double effectiveModulus, double effectiveRadius, double effectiveMass, double speed);
// Restitution of the damped Hertz contact f = 4/3 E* sqrt(R*) d^1.5 + factor sqrt(2 E* sqrt(R* d) m*) dd/dt;
// it depends on the factor only (not on speed, mass or size), so it is integrated once per value.
double hertzRestitution(double dampingFactor);

// What the time step of a Hertz-Mindlin pair (radiusJ = 0: a wall) must respect at impact speed v:
// the collision time and restitution, and the stability limit of the stiffest mode at the largest
// overlap (the normal tangent stiffness 2 E* sqrt(R* d) and Mindlin's 8 G* sqrt(R* d)).
OscillatorProperties hertzCollision(const PairParameters& p, double density, double radiusI, double radiusJ,
                                    double speed, DashpotVelocity dashpots = DashpotVelocity::halfStep);

}  // namespace dpm
