#pragma once
// One tap of the ApparentDensity cup: its height z(t) and velocity over the time t since the tap
// began (docs/calibration.md).
//
// drop (a tap tester's, ASTM B527 / ISO 3953): the cup is lifted by A over the first half of the
// period P = 1/f, z = A (1 - cos(2 pi t / P)) / 2 (at rest at both ends; the deceleration at the top,
// 2 pi^2 A / P^2, must not exceed g, or the lift itself would throw the powder), then falls freely
// from rest, z = A - g (t - P/2)^2 / 2, hits its stop at z = 0 with the speed sqrt(2 g A) and stays
// there for the rest of the period.
// sine (a vibration): z = A sin^2(pi f t) over one period, peak acceleration 2 pi^2 f^2 A.
#include <cmath>
#include <string>

namespace dpm {

struct TapMotion {
  enum class Mode { Drop, Sine };
  Mode mode = Mode::Drop;
  double amplitude = 0.0, frequency = 0.0, gravity = 9.81;

  static Mode parseMode(const std::string& name) { return name == "sine" ? Mode::Sine : Mode::Drop; }
  double period() const { return 1.0 / frequency; }
  // drop: the longest lift that keeps the powder on the floor needs P >= pi sqrt(2 A / g)
  double shortestDropPeriod() const { return M_PI * std::sqrt(2.0 * amplitude / gravity); }
  double fallTime() const { return std::sqrt(2.0 * amplitude / gravity); }
  double impactSpeed() const { return mode == Mode::Drop ? std::sqrt(2.0 * gravity * amplitude) : 0.0; }
  // the largest acceleration of the cup away from the impact (drop: the lift's, at its ends)
  double peakAcceleration() const {
    const double w = 2.0 * M_PI * frequency;
    return 0.5 * amplitude * w * w;
  }

  double height(double t) const {
    const double p = period();
    if (!(t > 0.0 && t < p)) return 0.0;
    if (mode == Mode::Sine) {
      const double s = std::sin(M_PI * frequency * t);
      return amplitude * s * s;
    }
    if (t <= 0.5 * p) return 0.5 * amplitude * (1.0 - std::cos(2.0 * M_PI * t / p));
    const double fall = t - 0.5 * p;
    return fall < fallTime() ? amplitude - 0.5 * gravity * fall * fall : 0.0;
  }
  double velocity(double t) const {
    const double p = period();
    if (!(t > 0.0 && t < p)) return 0.0;
    if (mode == Mode::Sine) return amplitude * M_PI * frequency * std::sin(2.0 * M_PI * frequency * t);
    if (t <= 0.5 * p) return amplitude * M_PI / p * std::sin(2.0 * M_PI * t / p);
    const double fall = t - 0.5 * p;
    return fall < fallTime() ? -gravity * fall : 0.0;
  }
};

}  // namespace dpm
