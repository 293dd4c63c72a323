#include "Walls/PlaneWall.h"

#include <stdexcept>

namespace dpm {

PlaneWall::PlaneWall(const Vec3& normal, const Vec3& point, const Vec3& velocity)
    : normal_(normal.normalized()), origin_(point) {
  if (!(normal.norm() > 0.0)) throw std::invalid_argument("PlaneWall: the normal must not be zero");
  if (velocity != Vec3::Zero()) setTranslation(velocity, 0.0);
}

void PlaneWall::findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                             std::vector<WallContactCandidate>& out) const {
  const double offset = normal_.dot(point());
  for (std::size_t i = first; i < last; ++i) {
    const double overlap = p.radius[i] - (normal_.dot(p.position[i]) - offset);
    if (overlap > -range) out.push_back({std::uint32_t(i), normal_, overlap, velocity_, Vec3::Zero()});
  }
}

}  // namespace dpm
