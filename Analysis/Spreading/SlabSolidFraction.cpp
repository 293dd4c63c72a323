#include "Analysis/Spreading/SlabSolidFraction.h"

#include <algorithm>
#include <cmath>

namespace dpm {

double sphereSlabVolume(double radius, double zCentre, double zLo, double zHi) {
  const double u1 = std::clamp(zLo - zCentre, -radius, radius), u2 = std::clamp(zHi - zCentre, -radius, radius);
  if (!(u2 > u1)) return 0.0;
  const double r2 = radius * radius;
  const auto primitive = [&](double u) { return r2 * u - u * u * u / 3.0; };
  return M_PI * (primitive(u2) - primitive(u1));
}

SlabSolidFraction SlabSolidFraction::measure(const ParticleStore& p, const LayerVolume& slab) {
  SlabSolidFraction s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if (x.x() < slab.xMin || x.x() > slab.xMax) continue;
    s.solidVolume += sphereSlabVolume(p.radius[i], x.z(), slab.zBottom, slab.zTop());
  }
  s.slabVolume = slab.volume();
  s.solidFraction = s.slabVolume > 0.0 ? s.solidVolume / s.slabVolume : 0.0;
  return s;
}

}  // namespace dpm
