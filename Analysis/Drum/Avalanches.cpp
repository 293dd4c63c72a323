#include "Analysis/Drum/Avalanches.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dpm {
namespace {
double meanOf(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}
}  // namespace

double Avalanches::meanStartAngle() const { return meanOf(startAngles); }
double Avalanches::meanRestAngle() const { return meanOf(restAngles); }

Avalanches findAvalanches(const std::vector<double>& angles, double drop) {
  if (!(drop > 0.0)) throw std::invalid_argument("findAvalanches: the drop must be positive");
  Avalanches out;
  bool falling = false;  // after an avalanche's start, looking for its rest angle
  bool started = false;
  double extreme = 0.0;  // the highest angle while rising, the lowest while falling
  for (const double a : angles) {
    if (!std::isfinite(a)) continue;
    if (!started) {
      extreme = a;
      started = true;
      continue;
    }
    if (!falling) {
      if (a > extreme) extreme = a;
      else if (a < extreme - drop) {
        out.startAngles.push_back(extreme);
        falling = true;
        extreme = a;
      }
    } else {
      if (a < extreme) extreme = a;
      else if (a > extreme + drop) {
        out.restAngles.push_back(extreme);
        falling = false;
        extreme = a;
      }
    }
  }
  return out;
}

}  // namespace dpm
