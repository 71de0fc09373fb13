// How fast a leg is lowered (DescentSpeed): a stepping foot on a robot that pauses for every
// load reading comes down faster while it is well above the foothold its step left, and never
// by that faster move below the margin above it.
#include <gtest/gtest.h>

#include "terrapod/terrain/ground_accommodation.h"

namespace terrapod {
namespace {

constexpr double kDt = 0.01;

// A stepping leg whose step left its foothold at z = -0.08 (body frame).
LegTerrainState SteppingFrom(double z) {
  LegTerrainState leg;
  leg.mode = LegTerrainMode::kDescend;
  leg.stepping = true;
  leg.step_origin = Vec3(0.15, 0.15, z);
  return leg;
}

TEST(StepDescent, IsFasterWhileTheFootIsWellAboveTheFootholdItLeft) {
  TerrainConfig config;
  config.paused_step_descent_high_factor = 2.0;
  ASSERT_EQ(config.paused_step_descent_high_margin, 0.005);
  const LegTerrainState leg = SteppingFrom(-0.08);
  // lifted 2.5 cm: twice the paused speed
  EXPECT_DOUBLE_EQ(DescentSpeed(config, true, leg, Vec3(0.18, 0.15, -0.055), kDt),
                   2 * config.paused_step_descent_speed);
  // 1 mm above the margin: the move ends on it (1 mm, between the two speeds' moves)
  EXPECT_NEAR(DescentSpeed(config, true, leg, Vec3(0.18, 0.15, -0.074), kDt) * kDt, 0.001, 1e-12);
  // within the margin, and below the foothold it left: the paused speed
  EXPECT_DOUBLE_EQ(DescentSpeed(config, true, leg, Vec3(0.18, 0.15, -0.077), kDt),
                   config.paused_step_descent_speed);
  EXPECT_DOUBLE_EQ(DescentSpeed(config, true, leg, Vec3(0.18, 0.15, -0.1), kDt),
                   config.paused_step_descent_speed);
}

TEST(StepDescent, StaysAtTheAccommodationSpeedForSupportingLegsAndRobotsThatReadEveryTick) {
  TerrainConfig config;
  config.paused_step_descent_high_factor = 2.0;
  LegTerrainState supporting = SteppingFrom(-0.08);
  supporting.stepping = false;
  const Vec3 high(0.18, 0.15, -0.055);
  EXPECT_DOUBLE_EQ(DescentSpeed(config, true, supporting, high, kDt), config.descent_speed);
  EXPECT_DOUBLE_EQ(DescentSpeed(config, false, SteppingFrom(-0.08), high, kDt),
                   config.descent_speed);
}

TEST(StepDescent, IsOffByDefault) {
  const TerrainConfig config;
  EXPECT_EQ(config.paused_step_descent_high_factor, 1.0);
  EXPECT_DOUBLE_EQ(DescentSpeed(config, true, SteppingFrom(-0.08), Vec3(0.18, 0.15, -0.055), kDt),
                   config.paused_step_descent_speed);
}

}  // namespace
}  // namespace terrapod
