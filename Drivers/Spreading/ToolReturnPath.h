#pragma once
// The tool's way back between two layers, as a prescribed wall motion: from where the spread left
// it, up by the layer thickness plus a clearance, back along -x to its start above the bed, and
// down by the clearance: it ends one layer higher than it spread, at its start. Each leg starts and
// ends at rest, its speed rising and falling as a half cosine, at most `speed`, and its vertical
// acceleration at most `maxVerticalAcceleration`: below g, a grain lying on the tool stays on it
// instead of being thrown off when the lift starts or stops. The waypoints and times are plain
// numbers, so a restart file restores the same motion.
#include <algorithm>
#include <array>
#include <cmath>

#include "Walls/Wall.h"

namespace dpm {

struct ToolReturnPath {
  std::array<double, 4> times{};  // when the tool is at each waypoint
  std::array<Vec3, 4> points{};   // its displacement there (from where it was built)

  // The path from `from` at time t to the start one layer up: x = 0, z = layerHeight.
  static ToolReturnPath plan(const Vec3& from, double t, double layerThickness, double lift, double layerHeight,
                             double speed, double maxVerticalAcceleration) {
    ToolReturnPath p;
    p.points[0] = from;
    p.points[1] = from + Vec3(0, 0, layerThickness + lift);
    p.points[2] = Vec3(0, 0, p.points[1].z());
    p.points[3] = Vec3(0, 0, layerHeight);
    p.times[0] = t;
    for (std::size_t i = 1; i < 4; ++i)
      p.times[i] = p.times[i - 1] + legTime(p.points[i] - p.points[i - 1], speed, maxVerticalAcceleration);
    return p;
  }
  // A half-cosine leg over d takes pi |d| / (2 T) as its top speed and pi^2 |d_z| / (2 T^2) as its
  // top vertical acceleration: the shortest T that keeps both within their limits.
  static double legTime(const Vec3& d, double speed, double maxVerticalAcceleration) {
    const double bySpeed = M_PI * d.norm() / (2.0 * speed);
    const double byAcceleration =
        maxVerticalAcceleration > 0.0 ? M_PI * std::sqrt(std::abs(d.z()) / (2.0 * maxVerticalAcceleration)) : 0.0;
    return std::max(bySpeed, byAcceleration);
  }
  double endTime() const { return times[3]; }
  Vec3 displacement(double t) const {
    for (std::size_t i = 0; i < 3; ++i)
      if (t < times[i + 1]) {
        if (t <= times[i]) return points[i];
        return points[i] + (points[i + 1] - points[i]) * (0.5 * (1.0 - std::cos(M_PI * phaseOf(i, t))));
      }
    return points[3];
  }
  Vec3 velocity(double t) const {
    for (std::size_t i = 0; i < 3; ++i)
      if (t >= times[i] && t < times[i + 1])
        return (points[i + 1] - points[i]) * (0.5 * M_PI / (times[i + 1] - times[i]) * std::sin(M_PI * phaseOf(i, t)));
    return Vec3::Zero();
  }
  // Makes `wall` follow this path.
  void apply(Wall& wall) const {
    const ToolReturnPath p = *this;
    wall.setMotion([p](double t) { return p.displacement(t); }, [p](double t) { return p.velocity(t); });
  }

 private:
  double phaseOf(std::size_t i, double t) const { return (t - times[i]) / (times[i + 1] - times[i]); }
};

}  // namespace dpm
