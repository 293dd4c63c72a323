#pragma once
// Follows one collision step by step and reports what the verification drivers write:
// restitution (normal and tangential), contact duration, rebound angle and spin, largest overlap,
// the largest normal contact force, and the signed normal and tangential velocities before and after.
#include <cmath>

#include "IO/JsonWriter.h"
#include "Base/Vec3.h"

namespace dpm {

class CollisionRecorder {
 public:
  // normal: fixed direction of the collision (pointing away from the target); tangent: along the
  // tangential motion; range: overlap (negative) beyond which the pair no longer interacts.
  CollisionRecorder(const Vec3& normal, const Vec3& tangent, const Vec3& spinAxis, double range)
      : normal_(normal), tangent_(tangent), spinAxis_(spinAxis), range_(range) {}

  // contactForce: the contact force on the moving particle at time t (without gravity)
  void observe(double t, double overlap, const Vec3& relativeVelocity, const Vec3& spin, const Vec3& contactForce) {
    if (!started_) {
      if (overlap > 0.0 && havePrevious_) {
        started_ = true;
        start_ = crossing(previousTime_, previousOverlap_, t, overlap);
        before_ = previousVelocity_;
      }
    } else if (!left_) {
      maxOverlap_ = std::max(maxOverlap_, overlap);
      if (overlap <= 0.0) {
        left_ = true;
        end_ = crossing(previousTime_, previousOverlap_, t, overlap);
      }
    }
    if (left_ && !free_ && overlap < -range_) {
      free_ = true;
      after_ = relativeVelocity;
      spinAfter_ = spin.dot(spinAxis_);
    }
    if (started_ && !left_) {
      maxOverlap_ = std::max(maxOverlap_, overlap);
      maxNormalForce_ = std::max(maxNormalForce_, contactForce.dot(normal_));
    }
    previousTime_ = t;
    previousOverlap_ = overlap;
    previousVelocity_ = relativeVelocity;
    lastVelocity_ = relativeVelocity;
    lastSpin_ = spin.dot(spinAxis_);
    lastTime_ = t;
    havePrevious_ = true;
  }

  bool finished() const { return free_; }

  void write(JsonObject& j) const {
    const Vec3 after = free_ ? after_ : lastVelocity_;  // still in contact: captured (e.g. by adhesion)
    const double vnBefore = before_.dot(normal_), vtBefore = before_.dot(tangent_);
    const double vnAfter = after.dot(normal_), vtAfter = after.dot(tangent_);
    j.set("collided", started_);
    j.set("captured", started_ && !free_);
    j.set("restitution_normal", started_ ? -vnAfter / vnBefore : NAN);
    j.set("restitution_tangential", started_ && vtBefore != 0.0 ? vtAfter / vtBefore : NAN);
    j.set("contact_duration", left_ ? end_ - start_ : (started_ ? lastTime_ - start_ : NAN));
    j.set("rebound_angle_deg", started_ ? std::atan2(std::abs(vtAfter), vnAfter) * 180.0 / M_PI : NAN);
    j.set("rebound_spin", free_ ? spinAfter_ : lastSpin_);
    j.set("max_overlap", maxOverlap_);
    j.set("max_normal_force", maxNormalForce_);
    // the relative centre velocity along the normal and the tangent, signed (the ratios above lose
    // the sign when there is no tangential velocity before)
    j.set("velocity_normal_before", started_ ? vnBefore : NAN);
    j.set("velocity_tangential_before", started_ ? vtBefore : NAN);
    j.set("velocity_normal_after", started_ ? vnAfter : NAN);
    j.set("velocity_tangential_after", started_ ? vtAfter : NAN);
  }

 private:
  static double crossing(double t0, double o0, double t1, double o1) {
    return o1 == o0 ? t1 : t0 + (t1 - t0) * (-o0) / (o1 - o0);
  }
  Vec3 normal_, tangent_, spinAxis_;
  double range_;
  bool havePrevious_ = false, started_ = false, left_ = false, free_ = false;
  double previousTime_ = 0, previousOverlap_ = 0, start_ = 0, end_ = 0, maxOverlap_ = 0, lastTime_ = 0;
  double maxNormalForce_ = 0;
  Vec3 previousVelocity_ = Vec3::Zero(), before_ = Vec3::Zero(), after_ = Vec3::Zero(), lastVelocity_ = Vec3::Zero();
  double spinAfter_ = 0, lastSpin_ = 0;
};

}  // namespace dpm
