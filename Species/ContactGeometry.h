#pragma once
// What a contact law needs to know about one contact, and what it gives back.
#include "Base/Vec3.h"

namespace dpm {

// The history of a model that keeps none, one type per slot (0 normal, 1 tangential, 2 rolling,
// 3 cohesion) so that the empty histories of a composed law take no room.
template <int Slot>
struct NoHistory {
  void swapPartners() {}
  bool isZero() const { return true; }
};

// The velocities come twice where a spring and a dashpot both use them: the springs' increments
// take the half-step velocities (the mean over the step), the dashpots those of the Kernel's
// --dashpot-velocity (Species/DashpotVelocity.h); with its default the two are the same.
struct ContactGeometry {
  Vec3 normal;            // unit vector from partner j (or the wall) to particle i
  double overlap;         // R_i + R_j - distance (> 0 when touching)
  double overlapRate;     // d(overlap)/dt = -(v_i - v_j) . normal, as the normal dashpot sees it
  Vec3 contactVelocity;   // velocity of i's surface at the contact point relative to j's surface (the springs')
  Vec3 relativeSpin;      // w_i - w_j (the rolling spring's)
  Vec3 dashpotContactVelocity;  // contactVelocity as the tangential dashpot sees it
  Vec3 dashpotSpin;             // relativeSpin as the rolling dashpot (or torque) sees it
  double armI, armJ;      // centre to contact point (armJ = 0 against a wall)
  double effectiveRadius; // R_i R_j / (R_i + R_j), or R_i against a wall
  double effectiveMass;   // m_i m_j / (m_i + m_j), or m_i against a wall (set when the law needs it)
};

// Energy bookkeeping: the work of the non-conservative part of the force (dashpots, friction) and
// of the torques (all from friction) is booked as dissipated by the Kernel at its kicks, where it
// changes the kinetic energy; `dissipated` adds what the contact's springs released this step
// (minus the change of their stored energy), so that the budget closes to the integration error of
// the conservative forces alone.
struct ContactResponse {
  Vec3 force = Vec3::Zero();                 // on i; j receives -force
  Vec3 nonConservativeForce = Vec3::Zero();  // the dashpot and friction part of `force`
  Vec3 dampingForce = Vec3::Zero();          // its normal-dashpot part (the rest is sliding friction)
  Vec3 torqueI = Vec3::Zero();
  Vec3 torqueJ = Vec3::Zero();
  Vec3 rollingTorque = Vec3::Zero();         // the rolling slot's part of torqueI (j receives -rollingTorque)
  double dissipated = 0.0;
  double dissipatedRolling = 0.0;            // the rolling slot's part of `dissipated`
};

}  // namespace dpm
