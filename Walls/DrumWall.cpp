#include "Walls/DrumWall.h"

#include <cmath>
#include <stdexcept>

namespace dpm {

DrumWall::DrumWall(const Vec3& axisPoint, const Vec3& axisDirection, double radius, double angularVelocity)
    : axisOrigin_(axisPoint), axis_(axisDirection.normalized()), radius_(radius), angularVelocity_(angularVelocity) {
  if (!(axisDirection.norm() > 0.0)) throw std::invalid_argument("DrumWall: the axis direction must not be zero");
  if (!(radius > 0.0)) throw std::invalid_argument("DrumWall: the radius must be > 0");
}

double DrumWall::distance(const Vec3& x) const {
  const Vec3 r = x - axisPoint();
  return radius_ - (r - axis_ * axis_.dot(r)).norm();
}

// A particle at distance d from the axis touches the drum when d + R_i > radius: overlap
// R_i + d - radius, normal from the wall towards the axis (-radial). The contact point is where
// the particle's side puts it (the Kernel's arm R_i - overlap/2 along -normal), i.e. at
// radius + overlap/2 from the axis, and the wall's velocity is that of its material there.
// A particle on the axis itself (d = 0) is radius away from every point of the wall: no contact.
void DrumWall::findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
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
