#pragma once
// The inside of an infinite rotating cylinder (a rotating drum): particles live inside it, at
// distance < radius from the axis. It spins about its axis at angularVelocity (right-handed about
// axisDirection); its axis follows the prescribed translation like any wall's. The roller
// (CylinderWall) is the same surface seen from outside.
#include "Walls/Wall.h"

namespace dpm {

class DrumWall : public Wall {
 public:
  DrumWall(const Vec3& axisPoint, const Vec3& axisDirection, double radius, double angularVelocity);
  using Wall::findContacts;
  void findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                    std::vector<WallContactCandidate>& out) const override;
  std::string name() const override { return "DrumWall"; }

  Vec3 axisPoint() const { return axisOrigin_ + displacement_; }
  const Vec3& axis() const { return axis_; }
  double radius() const { return radius_; }
  double angularVelocity() const { return angularVelocity_; }
  void setAngularVelocity(double w) { angularVelocity_ = w; }
  Vec3 spin() const { return angularVelocity_ * axis_; }
  // Velocity of the drum's material at x (translation + rotation).
  Vec3 surfaceVelocity(const Vec3& x) const { return velocity_ + spin().cross(x - axisPoint()); }
  // Signed distance of x from the surface (positive inside, where the particles are).
  double distance(const Vec3& x) const;

 private:
  Vec3 axisOrigin_, axis_;
  double radius_, angularVelocity_;
};

}  // namespace dpm
