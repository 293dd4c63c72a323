#include "Walls/CylinderWall.h"

#include <cmath>
#include <stdexcept>

namespace dpm {

CylinderWall::CylinderWall(const Vec3& axisPoint, const Vec3& axisDirection, double radius, double angularVelocity,
                           Side side)
    : axisOrigin_(axisPoint), axis_(axisDirection.normalized()), radius_(radius), angularVelocity_(angularVelocity),
      side_(side) {
  if (!(axisDirection.norm() > 0.0)) throw std::invalid_argument("CylinderWall: the axis direction must not be zero");
  if (!(radius > 0.0)) throw std::invalid_argument("CylinderWall: the radius must be > 0");
}

double CylinderWall::distance(const Vec3& x) const {
  const Vec3 r = x - axisPoint();
  const double fromAxis = (r - axis_ * axis_.dot(r)).norm();
  return side_ == Side::outside ? fromAxis - radius_ : radius_ - fromAxis;
}

// The contact point is where the particle's side puts it (the Kernel's arm R_i - overlap/2), i.e.
// at radius_ - overlap/2 from the axis, so that the relative contact velocity is that of two
// material points at the same place.
void CylinderWall::findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                                std::vector<WallContactCandidate>& out) const {
  if (side_ == Side::inside) return findContactsInside(p, range, first, last, out);
  const Vec3 a = axisPoint(), w = spin();
  for (std::size_t i = first; i < last; ++i) {
    const Vec3 r = p.position[i] - a;
    const Vec3 radial = r - axis_ * axis_.dot(r);
    const double reach = radius_ + p.radius[i] + range, d2 = radial.squaredNorm();
    if (d2 >= reach * reach || d2 == 0.0) continue;
    const double d = std::sqrt(d2);
    const Vec3 normal = radial / d;
    const double overlap = radius_ + p.radius[i] - d;
    const Vec3 wallVelocity = velocity_ + (radius_ - 0.5 * overlap) * w.cross(normal);
    out.push_back({std::uint32_t(i), normal, overlap, wallVelocity, w});
  }
}

// A particle at distance d from the axis touches the inside when d + R_i > radius: overlap
// R_i + d - radius, normal from the wall towards the axis (-radial). The contact point is where
// the particle's side puts it (the Kernel's arm R_i - overlap/2 along -normal), i.e. at
// radius + overlap/2 from the axis, and the wall's velocity is that of its material there.
// A particle on the axis itself (d = 0) is radius away from every point of the wall: no contact.
void CylinderWall::findContactsInside(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                                      std::vector<WallContactCandidate>& out) const {
  const Vec3 a = axisPoint(), w = spin();
  for (std::size_t i = first; i < last; ++i) {
    const Vec3 r = p.position[i] - a;
    const Vec3 radial = r - axis_ * axis_.dot(r);
    const double reach = radius_ - p.radius[i] - range, d2 = radial.squaredNorm();
    if (reach > 0.0 && d2 <= reach * reach) continue;
    if (d2 == 0.0) continue;
    const double d = std::sqrt(d2);
    const Vec3 outward = radial / d;
    const double overlap = p.radius[i] + d - radius_;
    const Vec3 wallVelocity = velocity_ + (radius_ + 0.5 * overlap) * w.cross(outward);
    out.push_back({std::uint32_t(i), -outward, overlap, wallVelocity, w});
  }
}

}  // namespace dpm
