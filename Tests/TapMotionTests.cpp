// The ApparentDensity cup's tap (Drivers/Calibration/TapMotion.h): the drop tap is lifted by A
// without throwing the powder (its deceleration at the top at most g), falls freely and hits its
// stop with sqrt(2 g A); the sine tap is A sin^2(pi f t); both rest outside one period, and the
// velocity is the derivative of the height.
#include <gtest/gtest.h>

#include <cmath>

#include "Drivers/Calibration/TapMotion.h"

namespace dpm {
namespace {

const TapMotion drop{TapMotion::Mode::Drop, 0.1e-3, 60.0, 9.81};

TEST(TapMotion, DropLiftsByTheAmplitudeInTheFirstHalfPeriod) {
  const double p = drop.period();
  EXPECT_DOUBLE_EQ(drop.height(0.5 * p), 0.1e-3);
  EXPECT_NEAR(drop.height(0.25 * p), 0.05e-3, 1e-15);
  EXPECT_EQ(drop.height(-1e-3), 0.0);
  EXPECT_EQ(drop.height(p + 1e-6), 0.0);
  EXPECT_EQ(drop.velocity(p + 1e-6), 0.0);
}

TEST(TapMotion, DropFallsFreelyAndHitsItsStopWithSqrt2gA) {
  const double p = drop.period(), tf = std::sqrt(2.0 * 0.1e-3 / 9.81);
  const double t = 0.5 * p + 0.5 * tf;
  EXPECT_NEAR(drop.height(t), 0.1e-3 - 0.5 * 9.81 * 0.25 * tf * tf, 1e-15);
  EXPECT_NEAR(drop.velocity(0.5 * p + tf - 1e-12), -std::sqrt(2.0 * 9.81 * 0.1e-3), 1e-9);
  EXPECT_NEAR(drop.impactSpeed(), std::sqrt(2.0 * 9.81 * 0.1e-3), 1e-15);
  EXPECT_EQ(drop.height(0.5 * p + tf + 1e-6), 0.0);  // on its stop for the rest of the period
  EXPECT_EQ(drop.velocity(0.5 * p + tf + 1e-6), 0.0);
}

TEST(TapMotion, VelocityIsTheDerivativeOfTheHeight) {
  const TapMotion sine{TapMotion::Mode::Sine, 20e-6, 300.0, 9.81};
  for (const TapMotion& m : {drop, sine})
    for (double s : {0.1, 0.3, 0.45, 0.55, 0.6}) {
      const double t = s * m.period(), h = 1e-9;
      EXPECT_NEAR(m.velocity(t), (m.height(t + h) - m.height(t - h)) / (2.0 * h), 1e-6 * m.amplitude * m.frequency)
          << "at " << s << " of the period";
    }
  EXPECT_NEAR(sine.height(0.5 * sine.period()), 20e-6, 1e-18);
}

TEST(TapMotion, TheShortestDropPeriodDeceleratesTheLiftAtG) {
  TapMotion m = drop;
  m.frequency = 1.0 / m.shortestDropPeriod();
  EXPECT_NEAR(m.peakAcceleration(), 9.81, 1e-9);  // 2 pi^2 f^2 A = g
  const double p = m.period(), h = 1e-7;
  const double accelerationAtTop = (m.height(0.5 * p + h) - 2.0 * m.height(0.5 * p) + m.height(0.5 * p - h)) / (h * h);
  EXPECT_NEAR(accelerationAtTop, -9.81, 1e-3);
}

TEST(TapMotion, ModeNames) {
  EXPECT_EQ(TapMotion::parseMode("drop"), TapMotion::Mode::Drop);
  EXPECT_EQ(TapMotion::parseMode("sine"), TapMotion::Mode::Sine);
}

}  // namespace
}  // namespace dpm
