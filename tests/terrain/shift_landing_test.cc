// A horizontal move (a step) puts the foot down where it was aimed, once it is lowered back to
// the ground it is expected on. A 2-joint foot swings on an arc about its yaw axis: lifted, its
// lever is longer, so a move measured in the air comes down short (genghis2's 4.5 cm step below
// by 1.1 cm, before the move ended at a yaw angle).
#include <gtest/gtest.h>

#include "terrapod/posture/posture_distance.h"
#include "terrapod/terrain/leg_collision_avoidance.h"
#include "terrapod/terrain/leg_motion.h"
#include "test_robots.h"

namespace terrapod {
namespace {

// Moves `leg` of `robot` from joint angles q by `delta` lifted `lift`, the foot following its
// command (nothing in the way), then lowers it to `land_z`; returns where it comes down.
Vec3 Landing(const std::string& robot_name, int leg_index, JointAngles q, const Vec3& delta,
             double lift, double land_z) {
  const RobotModel robot = testing::ShippedRobot(robot_name);
  const LegModel& leg = robot.legs[leg_index];
  const JointAngleLevers levers = LeversAtReference(leg);
  const TerrainConfig config;
  Vec3 p = ForwardKinematics(leg, q);
  LegTerrainState state;
  BeginShift(lift, 0.15, state, p, delta);
  for (int tick = 0; tick < 1000 && state.mode == LegTerrainMode::kShift; ++tick) {
    ShiftLeg(leg, levers, config, 0.01, p, state, q, p);
  }
  EXPECT_EQ(state.mode, LegTerrainMode::kDescend);
  for (int tick = 0; tick < 1000 && p.z() > land_z + 1e-4; ++tick) {
    MoveFoot(leg, levers, Vec3(0, 0, std::max(-0.0015, land_z - p.z())), q, p);
  }
  return p;
}

TEST(ShiftLanding, Genghis2sStepComesDownAtTheFrontOfItsStroke) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  for (int i : {0, 2, 3, 5}) {  // both sides, middle and corner legs
    const LegModel& leg = robot.legs[i];
    // from 2 cm behind its reference to 2.5 cm ahead of it (the lift alone carries the foot
    // 0.6 cm farther back along its arc)
    const JointAngles from =
        InverseKinematicsXZ(leg, leg.p_BF_reference + Vec3(-0.02, 0, 0), leg.q_reference).q;
    const Vec3 start = ForwardKinematics(leg, from);
    const Vec3 down = Landing("genghis2", i, from, Vec3(0.045, 0, 0), 0.025, start.z());
    EXPECT_NEAR(down.x(), leg.p_BF_reference.x() + 0.025, 0.001) << "leg " << i + 1;
    EXPECT_NEAR(down.z(), start.z(), 0.001);
  }
}

// A step taken back from the bottom of a search, 1.5 cm below the foothold it left: it comes down
// over that foothold when lowered to its height, not where the move would put it 1.5 cm lower.
TEST(ShiftLanding, Genghis2sStepTakenBackComesDownOverTheFootholdItLeft) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  const LegModel& leg = robot.legs[0];
  const Vec3 origin = leg.p_BF_reference + Vec3(-0.015, 0, 0);
  const JointAngles low =
      InverseKinematicsXZ(leg, leg.p_BF_reference + Vec3(0.015, 0, -0.015), leg.q_reference).q;
  const Vec3 p = ForwardKinematics(leg, low);
  // a 2-joint leg's move is along x only (its y follows the arc)
  const Vec3 back(origin.x() - p.x(), 0.0, origin.z() - p.z());
  const Vec3 down = Landing("genghis2", 0, low, back, origin.z() + 0.025 - p.z(), origin.z());
  EXPECT_NEAR(down.x(), origin.x(), 0.001);
}

// A 3-joint leg lifts and lowers its foot straight up and down: the move is its delta.
TEST(ShiftLanding, Hexapod3sStepComesDownWhereItWasAimed) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  const LegModel& leg = robot.legs[2];
  const Vec3 start = ForwardKinematics(leg, leg.q_reference);
  const Vec3 down = Landing("hexapod3", 2, leg.q_reference, Vec3(0.03, 0.01, 0), 0.025, start.z());
  EXPECT_NEAR(down.x(), start.x() + 0.03, 0.001);
  EXPECT_NEAR(down.y(), start.y() + 0.01, 0.001);
}

}  // namespace
}  // namespace terrapod
