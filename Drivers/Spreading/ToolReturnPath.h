#pragma once
// The tool's way back between two layers, as a prescribed wall motion: from where the spread left
// it, up by the layer thickness plus a clearance, back along -x to its start above the bed, and
// down by the clearance, at one speed: it ends one layer higher than it spread, at its start. The
// waypoints are plain numbers, so a restart file restores the same motion.
#include <array>
#include <cmath>

#include "Walls/Wall.h"

namespace dpm {

struct ToolReturnPath {
  std::array<double, 4> times{};  // when the tool is at each waypoint
  std::array<Vec3, 4> points{};   // its displacement there (from where it was built)

  // The path from `from` at time t to the start one layer up: x = 0, z = layerHeight.
  static ToolReturnPath plan(const Vec3& from, double t, double layerThickness, double lift, double layerHeight,
                             double speed) {
    ToolReturnPath p;
    p.points[0] = from;
    p.points[1] = from + Vec3(0, 0, layerThickness + lift);
    p.points[2] = Vec3(0, 0, p.points[1].z());
    p.points[3] = Vec3(0, 0, layerHeight);
    p.times[0] = t;
    for (std::size_t i = 1; i < 4; ++i) p.times[i] = p.times[i - 1] + (p.points[i] - p.points[i - 1]).norm() / speed;
    return p;
  }
  double endTime() const { return times[3]; }
  Vec3 displacement(double t) const {
    for (std::size_t i = 0; i < 3; ++i)
      if (t < times[i + 1]) return t <= times[i] ? points[i] : points[i] + velocityOf(i) * (t - times[i]);
    return points[3];
  }
  Vec3 velocity(double t) const {
    for (std::size_t i = 0; i < 3; ++i)
      if (t >= times[i] && t < times[i + 1]) return velocityOf(i);
    return Vec3::Zero();
  }
  // Makes `wall` follow this path.
  void apply(Wall& wall) const {
    const ToolReturnPath p = *this;
    wall.setMotion([p](double t) { return p.displacement(t); }, [p](double t) { return p.velocity(t); });
  }

 private:
  Vec3 velocityOf(std::size_t i) const {
    const double dt = times[i + 1] - times[i];
    return dt > 0.0 ? Vec3((points[i + 1] - points[i]) / dt) : Vec3(Vec3::Zero());
  }
};

}  // namespace dpm
