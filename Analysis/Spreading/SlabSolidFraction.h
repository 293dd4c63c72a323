#pragma once
// The solid fraction of a horizontal slab of a powder bed: the particles' volume inside
// z in [zBottom, zTop] (each sphere cut exactly by the two planes), over the slab's volume. The
// slab is a LayerVolume: x in [xMin, xMax] (a particle counts when its centre is in that range),
// the whole periodic width in y.
#include "Analysis/Spreading/LayerMetrics.h"
#include "Base/ParticleStore.h"

namespace dpm {

// Volume of the sphere of `radius` centred at height zCentre between the planes z = zLo and z = zHi
// (zLo <= zHi): pi [R^2 u - u^3 / 3] from u1 to u2, u = z - zCentre clipped to [-R, R].
double sphereSlabVolume(double radius, double zCentre, double zLo, double zHi);

struct SlabSolidFraction {
  double solidVolume = 0.0;  // of the particles inside the slab
  double slabVolume = 0.0;   // (xMax - xMin) width height
  double solidFraction = 0.0;

  static SlabSolidFraction measure(const ParticleStore& p, const LayerVolume& slab);
};

}  // namespace dpm
