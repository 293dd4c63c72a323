#pragma once
// The free surface of the bed in a rotating drum and the angle of a line fitted to its middle
// part (the dynamic angle of repose, as a GranuDrum measures it from images).
//
// The drum's axis is along y (a periodic slice [sliceLo, sliceHi]); the cross-section is x-z with
// gravity along -z. The surface is a contour of the coarse-grained volume fraction phi(x, z)
// (averaged over y): in each column of the grid, the highest height where phi rises through half
// the bulk value, scanning down from the top of the drum (linear interpolation between grid
// points). The bulk value is the median over the columns of each column's largest phi. A few
// particles thrown above the bed do not reach half the bulk value and are not taken for the
// surface (unlike the topmost particle per bin). The fit is a least-squares line z = a + b x over
// the middle `fitFraction` of the surface's x-extent, so that the bends at the walls are left out.
#include <cstddef>
#include <vector>

#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"

namespace dpm {

struct DrumSurfaceSettings {
  double cgWidth = 37e-6;     // w of the Gaussian kernel (cut off at 3 w)
  double spacing = 18.5e-6;   // of the grid in x and z
  int depthPoints = 4;        // grid points across the slice (phi is their mean)
  double fitFraction = 0.6;   // middle part of the surface's x-extent used for the fit
};

struct DrumSurface {
  std::vector<double> x, z;         // the surface, one point per column where it was found
  double bulkVolumeFraction = 0.0;  // median of the columns' largest phi
  double xFitLo = 0.0, xFitHi = 0.0;
  std::size_t fitPoints = 0;
  double intercept = 0.0, slope = 0.0;  // z = intercept + slope x, drum coordinates
  double angleDeg = 0.0;                // atan(slope), degrees (positive: rising towards +x)
  bool valid = false;                   // at least 3 points in the fit range
};

// centre: the axis' position in x and z; radius: the drum's inner radius.
DrumSurface measureDrumSurface(const ParticleStore& p, const PeriodicBox& box, double centreX, double centreZ,
                               double radius, double sliceLo, double sliceHi, const DrumSurfaceSettings& settings);

// Least-squares line z = a + b x through the points (needs two distinct x); returns {a, b}.
std::pair<double, double> fitLine(const std::vector<double>& x, const std::vector<double>& z);

}  // namespace dpm
