#pragma once
// The avalanches of a slumping bed in a slowly turning drum, from its angle over time.
//
// At low speed the bed turns with the drum until its surface reaches the avalanche angle, then
// slides down to the rest angle, and so on: the angle is a saw-tooth. Powder analysers that image
// a slow drum report both (e.g. the "avalanche angle" and "rest angle" of a revolution powder
// analyser); the rest angle is the angle at which the bed stands after flowing, the static angle
// of repose. The teeth are found with a hysteresis of `drop` degrees: a maximum counts as an
// avalanche's start once the angle has fallen `drop` below it, and the lowest angle after it
// counts as its rest angle once the angle has risen `drop` above that (an avalanche still under
// way when the series ends has no rest angle). Fluctuations smaller than `drop` (a rolling bed's)
// give no avalanche.
#include <cstddef>
#include <vector>

namespace dpm {

struct Avalanches {
  std::vector<double> startAngles;  // the angle at the start of each avalanche (local maxima)
  std::vector<double> restAngles;   // the angle each came to rest at (the minimum after it)
  double meanStartAngle() const;    // NaN without avalanches
  double meanRestAngle() const;     // NaN without a rest angle
};

// angles: the samples in time order (NaN samples are skipped); drop > 0 in degrees.
Avalanches findAvalanches(const std::vector<double>& angles, double drop);

}  // namespace dpm
