#pragma once
// A hand-made contact for the contact-law unit tests: at rest but for the overlap rate, with the
// given arms (armJ = 0: against a wall) and effective mass.
#include "Species/ContactGeometry.h"

namespace dpm::test {

inline ContactGeometry contactAt(const Vec3& normal, double overlap, double overlapRate, double reff, double armI,
                                 double armJ, double mass = 0.0) {
  ContactGeometry g;
  g.normal = normal.normalized();
  g.overlap = overlap;
  g.overlapRate = overlapRate;
  g.contactVelocity = Vec3::Zero();
  g.relativeSpin = Vec3::Zero();
  g.effectiveRadius = reff;
  g.effectiveMass = mass;
  g.armI = armI;
  g.armJ = armJ;
  return g;
}

}  // namespace dpm::test
