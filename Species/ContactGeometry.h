#pragma once
// What a contact law needs to know about one contact, and what it gives back.
#include "Kernel/Vec3.h"

namespace dpm {

struct ContactGeometry {
  Vec3 normal;            // unit vector from partner j (or the wall) to particle i
  double overlap;         // R_i + R_j - distance (> 0 when touching)
  double overlapRate;     // d(overlap)/dt = -(v_i - v_j) . normal
  Vec3 contactVelocity;   // velocity of i's surface at the contact point relative to j's surface
  Vec3 relativeSpin;      // w_i - w_j
  double armI, armJ;      // centre to contact point (armJ = 0 against a wall)
  double effectiveRadius; // R_i R_j / (R_i + R_j), or R_i against a wall
};

struct ContactResponse {
  Vec3 force = Vec3::Zero();    // on i; j receives -force
  Vec3 torqueI = Vec3::Zero();
  Vec3 torqueJ = Vec3::Zero();
  double dissipated = 0.0;      // energy dissipated by this contact during the step
};

}  // namespace dpm
