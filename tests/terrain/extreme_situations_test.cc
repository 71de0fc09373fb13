// Extreme situations: a leg that finds no ground lowers the body and leans it toward that leg,
// so it reaches farther down; with no such leg the bias goes back to zero.
#include "terrapod/terrain/extreme_situations.h"

#include <gtest/gtest.h>

#include <cmath>

#include "terrapod/posture/rigid_transform.h"
#include "test_robots.h"

namespace terrapod {
namespace {

constexpr double kTick = 0.01;  // s

void RunFor(double seconds, const RobotModel& robot, const TerrainConfig& config,
            TerrainState& state) {
  const long ticks = std::lround(seconds / kTick);
  for (long k = 0; k < ticks; ++k) UpdateExtremeBias(robot, config, kTick, state);
}

TEST(ExtremeSituations, ALegFindingNoGroundLowersTheBodyAndLeansItTowardThatLeg) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  const TerrainConfig config;
  ASSERT_GT(config.extreme_tilt, 0.0);
  TerrainState state;
  state.legs[1].searching = true;  // front right: ahead of the centre and to its right
  RunFor(0.5, robot, config, state);
  EXPECT_NEAR(state.extreme_bias[kZ], -0.5 * config.extreme_rate, 1e-9);  // ramped, not a jump
  RunFor(5.0, robot, config, state);
  EXPECT_NEAR(state.extreme_bias[kZ], -config.extreme_descent, 1e-9);
  EXPECT_NEAR(state.extreme_bias[kTheta], config.extreme_tilt, 1e-9);  // nose down
  EXPECT_NEAR(state.extreme_bias[kPsi], config.extreme_tilt, 1e-9);    // left side up
  state.legs[1].searching = false;
  state.legs[4].mode = LegTerrainMode::kFailed;  // rear left, its search failed
  RunFor(10.0, robot, config, state);
  EXPECT_NEAR(state.extreme_bias[kTheta], -config.extreme_tilt, 1e-9);  // nose up
  EXPECT_NEAR(state.extreme_bias[kPsi], -config.extreme_tilt, 1e-9);
  state.legs[4].mode = LegTerrainMode::kSupport;
  RunFor(10.0, robot, config, state);
  for (int k = 0; k < kDofCount; ++k) EXPECT_NEAR(state.extreme_bias[k], 0.0, 1e-9) << k;
}

}  // namespace
}  // namespace terrapod
