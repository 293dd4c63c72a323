#include "Boundaries/DeletionBoundary.h"

#include <cmath>
#include <stdexcept>

namespace dpm {

DeletionBoundary::DeletionBoundary(const Vec3& normal, const Vec3& point) : normal_(normal), point_(point) {
  const double length = normal.norm();
  if (!(length > 0.0 && std::isfinite(length)))
    throw std::invalid_argument("DeletionBoundary: the normal must be a finite, non-zero vector");
  normal_ /= length;
}

std::vector<std::uint32_t> DeletionBoundary::collect(const ParticleStore& p) {
  std::vector<std::uint32_t> slots;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!past(p, i)) continue;
    slots.push_back(std::uint32_t(i));
    mass_ += p.mass[i];
    masses_.push_back(p.mass[i]);
    diameters_.push_back(2.0 * p.radius[i]);
  }
  return slots;
}

}  // namespace dpm
