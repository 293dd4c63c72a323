#pragma once
// An infinite rotating cylinder: particles live outside it (the roller) or inside it (a rotating
// drum). It spins about its axis at angularVelocity (right-handed about axisDirection) and its
// axis follows the prescribed translation. With the axis along +y, translation +v x and angular
// velocity -v/r, its lowest point moves forward at 2v (the paper's counter-rotating roller).
#include "Walls/Wall.h"

namespace dpm {

class CylinderWall : public Wall {
 public:
  enum class Side { outside, inside };  // where the particles are
  CylinderWall(const Vec3& axisPoint, const Vec3& axisDirection, double radius, double angularVelocity,
               Side side = Side::outside);
  using Wall::findContacts;
  void findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                    std::vector<WallContactCandidate>& out) const override;
  std::string name() const override { return side_ == Side::outside ? "CylinderWall" : "CylinderWall (inside)"; }
  Side side() const { return side_; }

  Vec3 axisPoint() const { return axisOrigin_ + displacement_; }
  const Vec3& axis() const { return axis_; }
  double radius() const { return radius_; }
  double angularVelocity() const { return angularVelocity_; }
  void setAngularVelocity(double w) { angularVelocity_ = w; }
  Vec3 spin() const { return angularVelocity_ * axis_; }
  // Velocity of the cylinder's material at x (translation + rotation).
  Vec3 surfaceVelocity(const Vec3& x) const { return velocity_ + spin().cross(x - axisPoint()); }
  // Signed distance of x from the surface (positive on the particles' side).
  double distance(const Vec3& x) const;

 private:
  void findContactsInside(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                          std::vector<WallContactCandidate>& out) const;
  Vec3 axisOrigin_, axis_;
  double radius_, angularVelocity_;
  Side side_;
};

}  // namespace dpm
