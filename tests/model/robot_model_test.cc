#include "terrapod/model/robot_model.h"

#include <gtest/gtest.h>

#include "test_robots.h"

namespace terrapod {
namespace {

TEST(RobotModel, HexapodRingIsThePapersCircuit) {
  for (const char* name : {"genghis2", "hexapod3"}) {
    const RobotModel robot = testing::ShippedRobot(name);
    const std::array<int, kMaxLegs> ring = RingFromGeometry(robot);
    // 1-3-5-6-4-2 in the paper's numbering, 0-based here
    const std::array<int, 6> expected = {0, 2, 4, 5, 3, 1};
    for (int k = 0; k < 6; ++k) EXPECT_EQ(ring[k], expected[k]) << name;
    EXPECT_EQ(robot.Neighbours(0), (std::array<int, 2>{1, 2}));  // leg 1: legs 2 and 3
    EXPECT_EQ(robot.Neighbours(3), (std::array<int, 2>{5, 1}));  // leg 4: legs 6 and 2
  }
}

TEST(RobotModel, TripodsHaveNoNeighboursInCommon) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  for (const std::array<int, 3>& tripod : {std::array<int, 3>{0, 3, 4}, {1, 2, 5}}) {
    for (int leg : tripod) {
      for (int neighbour : robot.Neighbours(leg)) {
        EXPECT_EQ(std::count(tripod.begin(), tripod.end(), neighbour), 0);
      }
    }
  }
}

TEST(RobotModel, GenghisIsFaithfulToThePaper) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  EXPECT_TRUE(robot.HasTwoJointLegs());
  EXPECT_NEAR(robot.body.size.x(), 0.40, 0.02);
  EXPECT_NEAR(robot.body.size.y(), 0.15, 0.01);
  EXPECT_NEAR(robot.TotalMass(), 1.8, 0.1);
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    EXPECT_NEAR(leg.links[leg.joint_count - 1].length, 0.10, 0.01);
    // legs vertical: about 8 cm between the ground and the underside of the body
    JointAngles down = leg.q_reference;
    down[1] = (M_PI / 2) / leg.joints[1].axis.y();  // pitch turned so the leg points down
    const double lowest = ForwardKinematics(leg, down).z();
    EXPECT_NEAR(-lowest - robot.body.size.z() / 2, 0.08, 0.01) << leg.name;
    // reference posture: legs orthogonal to the body axis (Figure 1)
    EXPECT_NEAR(leg.p_BF_reference.x(), leg.p_BM.x(), 1e-6) << leg.name;
  }
}

}  // namespace
}  // namespace terrapod
