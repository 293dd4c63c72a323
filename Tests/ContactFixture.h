#pragma once
// A hand-made contact for the contact-law unit tests: at rest but for the overlap rate, with the
// given arms (armJ = 0: against a wall) and effective mass. The springs and the dashpots see the
// same velocities (the Kernel's default, --dashpot-velocity half-step): setSlip and setSpin set both.
#include "Species/ContactGeometry.h"

namespace dpm::test {

inline ContactGeometry contactAt(const Vec3& normal, double overlap, double overlapRate, double reff, double armI,
                                 double armJ, double mass = 0.0) {
  ContactGeometry g;
  g.normal = normal.normalized();
  g.overlap = overlap;
  g.overlapRate = overlapRate;
  g.contactVelocity = g.dashpotContactVelocity = Vec3::Zero();
  g.relativeSpin = g.dashpotSpin = Vec3::Zero();
  g.effectiveRadius = reff;
  g.effectiveMass = mass;
  g.armI = armI;
  g.armJ = armJ;
  return g;
}

inline void setSlip(ContactGeometry& g, const Vec3& v) { g.contactVelocity = g.dashpotContactVelocity = v; }
inline void setSpin(ContactGeometry& g, const Vec3& w) { g.relativeSpin = g.dashpotSpin = w; }

}  // namespace dpm::test
