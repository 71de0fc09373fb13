// The controller's length and speed defaults follow a robot's size outside the range they were
// tuned on, and are left as tuned inside it.
#include "terrapod/size_scaling.h"

#include <gtest/gtest.h>

#include "test_robots.h"

namespace terrapod {
namespace {

// hexapod3 with every length multiplied by k (mass and servo torques do not enter the scale).
RobotModel Scaled(const RobotModel& robot, double k) {
  RobotModel scaled = robot;
  for (int i = 0; i < scaled.leg_count; ++i) {
    scaled.legs[i].p_BM *= k;
    scaled.legs[i].p_BF_reference *= k;
  }
  return scaled;
}

TEST(SizeScaling, TheShippedRobotsStandWithinTheTunedRangeAndAreNotScaled) {
  EXPECT_NEAR(StandingHeight(testing::ShippedRobot("genghis2")), 0.08, 1e-9);
  for (const char* name : {"genghis2", "genghis2-contacts", "hexapod3", "quadruped3", "octopod3"}) {
    EXPECT_EQ(SizeScale(testing::ShippedRobot(name)), 1.0) << name;
  }
}

TEST(SizeScaling, ARobotOutsideTheRangeIsScaledByItsHeightOverTheNearerEnd) {
  const RobotModel hexapod3 = testing::ShippedRobot("hexapod3");  // stands 10 cm high
  EXPECT_NEAR(SizeScale(Scaled(hexapod3, 0.5)), 0.05 / 0.08, 1e-9);
  EXPECT_NEAR(SizeScale(Scaled(hexapod3, 2.0)), 2.0, 1e-9);
  EXPECT_EQ(SizeScale(Scaled(hexapod3, 0.9)), 1.0);  // 9 cm: inside the range
}

TEST(SizeScaling, ScalesLengthsAndSpeedsAndLeavesTimesAnglesAndCounts) {
  BalanceConfig posture;
  TerrainConfig terrain;
  MovementConfig movement;
  DriveConfig drive;
  ScaleLengthsAndSpeeds(2.0, posture, terrain, movement, drive);
  const BalanceConfig p0;
  const TerrainConfig t0;
  const MovementConfig m0;
  const DriveConfig d0;
  EXPECT_DOUBLE_EQ(posture.max_foot_speed, 2 * p0.max_foot_speed);
  EXPECT_EQ(posture.rate, p0.rate);
  EXPECT_DOUBLE_EQ(terrain.descent_speed, 2 * t0.descent_speed);
  EXPECT_DOUBLE_EQ(terrain.paused_step_descent_speed, 2 * t0.paused_step_descent_speed);
  EXPECT_DOUBLE_EQ(terrain.paused_step_descent_high_margin, 2 * t0.paused_step_descent_high_margin);
  EXPECT_EQ(terrain.paused_step_descent_high_factor, t0.paused_step_descent_high_factor);
  EXPECT_DOUBLE_EQ(terrain.search_step, 2 * t0.search_step);
  EXPECT_DOUBLE_EQ(terrain.trial_depth, 2 * t0.trial_depth);
  EXPECT_DOUBLE_EQ(terrain.collision_lag, 2 * t0.collision_lag);
  EXPECT_DOUBLE_EQ(terrain.extreme_descent, 2 * t0.extreme_descent);
  EXPECT_DOUBLE_EQ(terrain.obstacle_raise, 2 * t0.obstacle_raise);
  EXPECT_EQ(terrain.obstacle_tilt, t0.obstacle_tilt);
  EXPECT_EQ(terrain.obstacle_hold, t0.obstacle_hold);
  EXPECT_EQ(terrain.support_fraction, t0.support_fraction);
  EXPECT_EQ(terrain.search_positions, t0.search_positions);
  EXPECT_EQ(terrain.extreme_rate, t0.extreme_rate);  // shared with the tilt, an angle's rate
  EXPECT_DOUBLE_EQ(movement.stroke, 2 * m0.stroke);
  EXPECT_DOUBLE_EQ(movement.step_height, 2 * m0.step_height);
  EXPECT_DOUBLE_EQ(movement.step_speed, 2 * m0.step_speed);
  EXPECT_DOUBLE_EQ(drive.cliff_back_distance, 2 * d0.cliff_back_distance);
  EXPECT_EQ(drive.cliff_drop, 0.0);  // still derived from the robot's own reach
  EXPECT_EQ(drive.cliff_turn, d0.cliff_turn);
  EXPECT_EQ(drive.back_off_time, d0.back_off_time);
}

// The default stroke is kept within the feet's reach: genghis2's 2-joint feet reach 4.8 cm
// either way, so its 6 cm becomes 0.8 x 4.8; the 3-joint robots keep theirs.
TEST(SizeScaling, TheDefaultStrokeStaysWithinTheFeetsReach) {
  MovementConfig genghis2;
  FitStrokeToReach(testing::ShippedRobot("genghis2"), genghis2);
  EXPECT_NEAR(genghis2.stroke, kStrokeReachFraction * 0.0482, 0.002);
  EXPECT_LT(genghis2.stroke, MovementConfig{}.stroke);
  for (const char* name : {"hexapod3", "quadruped3", "octopod3"}) {
    MovementConfig movement;
    FitStrokeToReach(testing::ShippedRobot(name), movement);
    EXPECT_EQ(movement.stroke, MovementConfig{}.stroke) << name;
  }
}

}  // namespace
}  // namespace terrapod
