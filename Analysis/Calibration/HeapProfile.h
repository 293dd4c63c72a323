#pragma once
// The angle of repose of a heap from its surface profile: the height of the topmost particle
// surface along x (the heap is a slice periodic in y, or any heap seen from the side), a straight
// line fitted to each flank between two fractions of the heap height (leaving out the rounded top
// and the toe), and the angles of the two lines.
#include <cstddef>
#include <vector>

#include "Base/ParticleStore.h"

namespace dpm {

// Heights z(x) of the topmost particle surface on the vertical lines x = centre of each bin,
// over all y: max of z_i + sqrt(r_i^2 - (x - x_i)^2) for the spheres the line passes through;
// `floor` where none does (the plate).
struct SurfaceProfile {
  double xMin = 0.0, xMax = 0.0;  // the range the bins cover
  std::vector<double> x, height;
  static SurfaceProfile measure(const ParticleStore& p, double xMin, double xMax, double binWidth,
                                double floor = 0.0);
};

// z = slope x + intercept by least squares (Eigen's column-pivoting QR).
struct LineFit {
  double slope = 0.0, intercept = 0.0;
  double rmsResidual = 0.0;  // of the points about the line
  std::size_t points = 0;
  // x where the line reaches height z (the line's own x for slope 0: +-infinity is not returned,
  // the caller clamps)
  double xAt(double z) const { return (z - intercept) / slope; }
  static LineFit fit(const std::vector<double>& x, const std::vector<double>& z);
};

struct HeapFit {
  double height = 0.0;   // highest point of the profile above the floor
  double peakX = 0.0;    // where it is
  LineFit left, right;   // the flanks x < peakX and x > peakX
  double angleLeftDeg = 0.0, angleRightDeg = 0.0, angleDeg = 0.0;  // atan |slope|, and their mean
  double toeLeft = 0.0, toeRight = 0.0;  // where the lines reach the floor, within [xMin, xMax]
  double base() const { return toeRight - toeLeft; }
  bool valid() const { return left.points >= 3 && right.points >= 3; }  // both flanks fitted

  // Fits each flank over the profile points whose height above the floor lies in
  // [lowFraction, highFraction] x height.
  static HeapFit fit(const SurfaceProfile& profile, double lowFraction, double highFraction, double floor = 0.0);
};

}  // namespace dpm
