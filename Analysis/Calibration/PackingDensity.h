#pragma once
// Bulk densities of a powder in a container: the mass and solid volume of the particles whose
// centres lie in a box, over the box's volume (apparent density, solid fraction); the height of
// the powder's settled surface; and the Hausner ratio, tapped over apparent density.
#include <cstddef>

#include "Base/ParticleStore.h"

namespace dpm {

struct Packing {
  double mass = 0.0, solidVolume = 0.0, volume = 0.0;
  std::size_t particles = 0;
  double density() const { return volume > 0.0 ? mass / volume : 0.0; }
  double solidFraction() const { return volume > 0.0 ? solidVolume / volume : 0.0; }
  // The particles whose centres are in [lo, hi], over the volume of that box.
  static Packing inBox(const ParticleStore& p, const Vec3& lo, const Vec3& hi);
};

// The surface height above `floor`: the mean, over a grid of square columns of side `cell` on
// [lo.x, hi.x] x [lo.y, hi.y] (the last column of each axis may be narrower; each is weighted by its
// area), of the highest particle top z_i + r_i among the particles whose centres lie in the column
// (`floor` where there are none). Only particles with centres in [lo.z, hi.z] count.
double surfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double cell, double floor);

// The surface height from the solid fraction profile: phi(z), the volume of the particles whose
// centres lie in [lo.x, hi.x] x [lo.y, hi.y] inside horizontal slices of thickness `dz` from `floor`
// up (each sphere cut exactly by the slice's planes) over the slice's volume, is scanned down from
// the top; the surface is the highest z where phi rises through half of `bulk` (linear between the
// slices' centres; `floor` when it never does). Every particle near the surface counts, not only
// the highest of a column, so the level moves little when one grain sits on top of the others.
double halfBulkSurfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double dz, double bulk,
                             double floor);

// Hausner ratio = tapped density / apparent density (0 when the apparent density is 0).
inline double hausnerRatio(double tappedDensity, double apparentDensity) {
  return apparentDensity > 0.0 ? tappedDensity / apparentDensity : 0.0;
}

}  // namespace dpm
