// The avalanches of a slumping drum (Analysis/Drum/Avalanches.h) on synthetic angle series: a
// saw-tooth gives its teeth's tops and bottoms, noise below the drop gives none, NaN samples are
// skipped, an avalanche still falling at the end has no rest angle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Analysis/Drum/Avalanches.h"

namespace {

using namespace dpm;

// A bed that rises from `rest` to `top` in `rise` samples and falls back in one, `teeth` times.
std::vector<double> sawTooth(double rest, double top, int rise, int teeth) {
  std::vector<double> a;
  for (int t = 0; t < teeth; ++t)
    for (int k = 0; k < rise; ++k) a.push_back(rest + (top - rest) * k / (rise - 1));
  a.push_back(rest);
  a.push_back(rest + 1.0);
  a.push_back(rest + 4.0);
  return a;
}

TEST(DrumAvalanches, SawToothGivesItsTopsAndBottoms) {
  const Avalanches a = findAvalanches(sawTooth(28.0, 41.0, 8, 3), 3.0);
  ASSERT_EQ(a.startAngles.size(), 3u);
  ASSERT_EQ(a.restAngles.size(), 3u);
  for (double s : a.startAngles) EXPECT_DOUBLE_EQ(s, 41.0);
  for (double s : a.restAngles) EXPECT_DOUBLE_EQ(s, 28.0);
  EXPECT_DOUBLE_EQ(a.meanStartAngle(), 41.0);
  EXPECT_DOUBLE_EQ(a.meanRestAngle(), 28.0);
}

TEST(DrumAvalanches, AnAvalancheOverSeveralSamplesRestsAtItsLowest) {
  // 40 -> 37 -> 33 -> 30 -> 31 -> 36: one avalanche from 40, at rest at 30
  const Avalanches a = findAvalanches({35.0, 38.0, 40.0, 37.0, 33.0, 30.0, 31.0, 36.0}, 2.0);
  ASSERT_EQ(a.startAngles.size(), 1u);
  ASSERT_EQ(a.restAngles.size(), 1u);
  EXPECT_DOUBLE_EQ(a.startAngles[0], 40.0);
  EXPECT_DOUBLE_EQ(a.restAngles[0], 30.0);
}

TEST(DrumAvalanches, NoiseBelowTheDropIsNoAvalanche) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);  // a rolling bed: 42 +- 1 deg
  std::vector<double> angles;
  for (int k = 0; k < 500; ++k) angles.push_back(42.0 + noise(rng));
  const Avalanches a = findAvalanches(angles, 2.5);
  EXPECT_TRUE(a.startAngles.empty());
  EXPECT_TRUE(a.restAngles.empty());
  EXPECT_TRUE(std::isnan(a.meanStartAngle()));
  EXPECT_TRUE(std::isnan(a.meanRestAngle()));
  EXPECT_FALSE(findAvalanches(angles, 1.5).startAngles.empty());  // the same noise, a smaller drop
}

TEST(DrumAvalanches, SkipsInvalidSamplesAndLeavesAnUnfinishedAvalancheWithoutRest) {
  const double nan = std::nan("");
  const Avalanches a = findAvalanches({nan, 30.0, 35.0, nan, 39.0, 33.0, 29.0}, 3.0);
  ASSERT_EQ(a.startAngles.size(), 1u);
  EXPECT_DOUBLE_EQ(a.startAngles[0], 39.0);
  EXPECT_TRUE(a.restAngles.empty());  // still falling (or at rest without having risen again)
  EXPECT_TRUE(findAvalanches({}, 3.0).startAngles.empty());
  EXPECT_THROW(findAvalanches({1.0}, 0.0), std::invalid_argument);
}

}  // namespace
