#include "terrapod/controller.h"

#include <gtest/gtest.h>

#include <random>

#include "posture/posture_test_support.h"
#include "terrapod/posture/posture_distance.h"

namespace terrapod {
namespace {

using testing::ShippedRobot;

SensorFrame FrameFromAngles(const RobotModel& robot, const std::array<JointAngles, kMaxLegs>& q) {
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  frame.q = q;
  return frame;
}

// Closed loop with perfect servos: each tick the robot reports the angles it was sent.
TEST(Controller, PostureLevelAloneReachesTheOptimalPosture) {
  const RobotModel robot = ShippedRobot("hexapod3");
  Controller controller(robot, ControllerConfig{});
  std::mt19937 rng(3);
  const PostureCommand start = testing::RandomPosture(robot, 0.3, rng);
  const OptimalPosture oracle = SolveOptimalPosture(start.feet, ReferencePosture(robot));
  SensorFrame frame = FrameFromAngles(robot, start.q);
  for (int tick = 0; tick < 5000; ++tick) {
    frame.q = controller.Step(frame, DriveCommand{}, 0.001).q;
  }
  for (int i = 0; i < robot.leg_count; ++i) {
    EXPECT_LT((ForwardKinematics(robot.legs[i], frame.q[i]) - oracle.posture.p_BF[i]).norm(), 1e-4);
  }
  EXPECT_NEAR(controller.state().distance_to_reference, oracle.distance, 1e-8);
  EXPECT_NEAR(controller.state().time, 5.0, 1e-9);
}

TEST(Controller, SeedsFromTheSensorsOnTheFirstTick) {
  const RobotModel robot = ShippedRobot("genghis2");
  ControllerConfig config;
  config.levels.posture = false;  // nothing moves: the targets are the sensed angles
  Controller controller(robot, config);
  std::mt19937 rng(4);
  const PostureCommand start = testing::RandomPosture(robot, 0.3, rng);
  const JointTargets targets = controller.Step(FrameFromAngles(robot, start.q), {}, 0.001);
  for (int i = 0; i < robot.leg_count; ++i) EXPECT_EQ(targets.q[i], start.q[i]);
}

TEST(Controller, NonFiniteSensorsAndClockNeverReachTheTargets) {
  const RobotModel robot = ShippedRobot("genghis2");
  Controller controller(robot, ControllerConfig{});
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) q[i] = robot.legs[i].q_reference;
  q[2][1] = NAN;
  SensorFrame frame = FrameFromAngles(robot, q);
  for (double dt : std::array<double, 5>{0.001, NAN, -1.0, INFINITY, 0.001}) {
    const JointTargets targets = controller.Step(frame, {}, dt);
    for (int i = 0; i < robot.leg_count; ++i) {
      for (int j = 0; j < robot.legs[i].joint_count; ++j) {
        ASSERT_TRUE(std::isfinite(targets.q[i][j]));
      }
    }
  }
  EXPECT_NEAR(controller.state().time, 0.002, 1e-12);
}

TEST(Controller, LevelsNotBuiltYetOrWithoutTheirLevelBelowAreRefused) {
  ControllerConfig config;
  config.levels.drive = true;
  EXPECT_THROW(Controller(ShippedRobot("hexapod3"), config), std::invalid_argument);
  ControllerConfig movement_alone;
  movement_alone.levels.movement = true;  // steps go through the terrain level
  EXPECT_THROW(Controller(ShippedRobot("hexapod3"), movement_alone), std::invalid_argument);
}

// A foot being lowered to find the ground does not pull the body up toward it while it is above
// its reference height: with leg 1 hanging 3 cm up (its switch open) and the other five feet
// down, the five stay within half a millimetre of their reference heights in the body frame while
// it comes down. Counted, it would ask the body to rise toward it, which only the five can do,
// by pushing down (2.9 mm).
TEST(Controller, AFootLoweredFromAboveItsReferenceHeightDoesNotPullTheBodyUp) {
  const RobotModel robot = ShippedRobot("hexapod3");
  ControllerConfig config;
  config.levels.terrain = true;
  Controller controller(robot, config);
  const Posture reference = ReferencePosture(robot);
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) q[i] = robot.legs[i].q_reference;
  q[0] = InverseKinematics(robot.legs[0], reference.p_BF[0] + Vec3(0, 0, 0.03)).q;
  SensorFrame frame = FrameFromAngles(robot, q);
  frame.has_foot_contacts = true;
  for (int i = 1; i < robot.leg_count; ++i) frame.foot_contact[i] = true;
  double worst = 0.0;  // the supporting feet's largest mean height change, body frame
  int ticks_above = 0;
  for (int tick = 0; tick < 200; ++tick) {
    frame.q = controller.Step(frame, DriveCommand{}, 0.01).q;
    if (ForwardKinematics(robot.legs[0], frame.q[0]).z() <= reference.p_BF[0].z()) break;
    ++ticks_above;
    double mean = 0.0;
    for (int i = 1; i < robot.leg_count; ++i) {
      mean += ForwardKinematics(robot.legs[i], frame.q[i]).z() - reference.p_BF[i].z();
    }
    worst = std::max(worst, std::abs(mean / (robot.leg_count - 1)));
  }
  RecordProperty("worst_mm", std::to_string(worst * 1000));
  EXPECT_GT(ticks_above, 20);  // it did come down, from above
  EXPECT_LT(worst, 5e-4);      // measured 0.23 mm, from the 3 ticks the switch's debounce holds it
}

TEST(Controller, ResetSeedsAgain) {
  const RobotModel robot = ShippedRobot("hexapod3");
  Controller controller(robot, ControllerConfig{});
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) q[i] = robot.legs[i].q_reference;
  controller.Step(FrameFromAngles(robot, q), {}, 0.001);
  controller.Reset();
  EXPECT_FALSE(controller.state().initialized);
  EXPECT_EQ(controller.state().time, 0.0);
}

}  // namespace
}  // namespace terrapod
