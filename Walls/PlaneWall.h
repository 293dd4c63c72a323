#pragma once
// An infinite plane (e.g. the substrate): particles live on the side its normal points to.
#include "Walls/Wall.h"

namespace dpm {

class PlaneWall : public Wall {
 public:
  // A non-zero velocity is a constant translation from t = 0 (setTranslation(velocity, 0)).
  PlaneWall(const Vec3& normal, const Vec3& point, const Vec3& velocity = Vec3::Zero());
  using Wall::findContacts;
  void findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                    std::vector<WallContactCandidate>& out) const override;
  std::string name() const override { return "PlaneWall"; }
  const Vec3& normal() const { return normal_; }
  Vec3 point() const { return origin_ + displacement_; }
  // Signed distance of x from the plane (positive on the particle side).
  double distance(const Vec3& x) const { return normal_.dot(x - point()); }

 private:
  Vec3 normal_, origin_;
};

}  // namespace dpm
