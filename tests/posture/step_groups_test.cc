// The yaw balance's levers fitted per step group: a group's feet offset together read as no
// yaw, a rigid yaw reads as the paper's sum does, and robots whose groups are symmetric keep
// the paper's levers.
#include "terrapod/posture/step_groups.h"

#include <gtest/gtest.h>

#include "test_robots.h"

namespace terrapod {
namespace {

using testing::ShippedRobot;

// The legs of step group `group` (0 or 1): every other leg round the neighbour ring.
std::vector<int> Group(const RobotModel& robot, int group) {
  std::vector<int> legs;
  for (int k = group; k < robot.leg_count; k += 2) legs.push_back(robot.neighbour_ring[k]);
  return legs;
}

double RY(const RobotModel& robot, int leg) { return robot.legs[leg].p_BF_reference.y(); }

class HexapodYawLevers : public ::testing::TestWithParam<std::string> {};

TEST_P(HexapodYawLevers, AGroupOffsetTogetherAlongXReadsAsNoYaw) {
  const RobotModel robot = ShippedRobot(GetParam());
  const YawLevers fitted = StepGroupYawLevers(robot);
  const YawLevers paper = WholeBodyYawLevers(robot);
  for (int group = 0; group < 2; ++group) {
    double fitted_yaw = 0.0, paper_yaw = 0.0;  // sum_i l_i d for d = 1 on the group's feet
    for (int leg : Group(robot, group)) {
      fitted_yaw += fitted[leg];
      paper_yaw += paper[leg];
    }
    EXPECT_NEAR(fitted_yaw, 0.0, 1e-12) << "group " << group;
    // the confound the fit removes: a tripod has two feet on one side and one on the other
    EXPECT_GT(std::abs(paper_yaw), 0.05) << "group " << group;
  }
}

TEST_P(HexapodYawLevers, AGroupsOwnRotationReadsInFull) {
  const RobotModel robot = ShippedRobot(GetParam());
  const YawLevers fitted = StepGroupYawLevers(robot);
  for (int group = 0; group < 2; ++group) {
    // the group's feet rotated by phi about the body's centre: d_i = -r_y,i phi
    double measure = 0.0, second_moment = 0.0;
    for (int leg : Group(robot, group)) {
      measure += fitted[leg] * RY(robot, leg);  // -sum_i l_i d_i, per unit phi
      second_moment += RY(robot, leg) * RY(robot, leg);
    }
    EXPECT_NEAR(measure, second_moment, 1e-12) << "group " << group;
  }
}

TEST_P(HexapodYawLevers, ARigidYawOfAllFeetReadsAsInThePapersSum) {
  const RobotModel robot = ShippedRobot(GetParam());
  const YawLevers fitted = StepGroupYawLevers(robot);
  double fitted_measure = 0.0, paper_measure = 0.0;
  for (int i = 0; i < robot.leg_count; ++i) {
    fitted_measure += fitted[i] * RY(robot, i);
    paper_measure += RY(robot, i) * RY(robot, i);
  }
  EXPECT_NEAR(fitted_measure, paper_measure, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Robots, HexapodYawLevers, ::testing::Values("genghis2", "hexapod3"));

class SymmetricGroups : public ::testing::TestWithParam<std::string> {};

TEST_P(SymmetricGroups, KeepThePapersLevers) {
  const RobotModel robot = ShippedRobot(GetParam());
  const YawLevers fitted = StepGroupYawLevers(robot);
  for (int i = 0; i < robot.leg_count; ++i) {
    EXPECT_NEAR(fitted[i], RY(robot, i), 1e-12) << "leg " << i + 1;
  }
}

// a quadruped's diagonal pairs, an octopod's groups of two feet a side
INSTANTIATE_TEST_SUITE_P(Robots, SymmetricGroups, ::testing::Values("quadruped3", "octopod3"));

TEST(StepGroupYawLevers, AreThePapersForAnOddNumberOfLegs) {
  RobotModel robot = ShippedRobot("genghis2");
  robot.leg_count = 5;  // legs 1 to 5 round a ring of five: no two alternating groups
  robot.neighbour_ring = {0, 2, 4, 3, 1};
  const YawLevers fitted = StepGroupYawLevers(robot);
  for (int i = 0; i < robot.leg_count; ++i) EXPECT_EQ(fitted[i], RY(robot, i)) << "leg " << i + 1;
}

}  // namespace
}  // namespace terrapod
