// What the robots' geometry allows: how deep their feet reach, and how far past the body's front
// a front foot gets at a step's height.
#include "terrapod/model/reach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "terrapod/io/robot_file.h"

namespace terrapod {
namespace {

RobotModel Robot(const char* name) { return LoadRobotFile(ResolveRobotPath(name)); }

TEST(Reach, Genghis2sFeetGoTenCentimetresBelowTheirMounts) {
  EXPECT_NEAR(DeepestReach(Robot("genghis2")), 0.10, 0.003);  // a 10 cm leg below its coxa
  EXPECT_GT(DeepestReach(Robot("hexapod3")), 0.17);
}

// genghis2 at a 10 cm riser: a front foot 2 cm above its mount (8 cm up) reaches out
// 1.5 + sqrt(10^2 - 2^2) = 11.3 cm at 40 degrees of yaw, so 15 + 11.3 sin 40 = 22.26 cm ahead
// of the centre: 2.26 cm past the front face, 20 cm out. Higher than the leg lifts, nothing.
TEST(Reach, Genghis2sFrontFeetGetTwoCentimetresPastItsFaceAtATenCentimetreStep) {
  const RobotModel robot = Robot("genghis2");
  EXPECT_NEAR(FrontReachPastBody(robot, 0.10), 0.0226, 0.0021);
  EXPECT_LT(FrontReachPastBody(robot, 0.0), 0.0);  // on the ground, just behind the face
  EXPECT_TRUE(std::isnan(FrontReachPastBody(robot, 0.20)));
}

TEST(Reach, Hexapod3sFrontFeetReachWellPastItsFace) {
  const RobotModel robot = Robot("hexapod3");
  EXPECT_GT(FrontReachPastBody(robot, 0.10), 0.15);
  EXPECT_TRUE(std::isnan(FrontReachPastBody(robot, 0.50)));
}

// genghis2's feet, 7.5 cm out from their yaw axes, reach 7.5 sin 40 = 4.8 cm either way along x
// at the reference height; hexapod3's reach past its 7 cm stroke.
TEST(Reach, Genghis2sFeetMoveFourPointEightCentimetresEitherWay) {
  EXPECT_NEAR(StrokeReach(Robot("genghis2")), 0.0482, 0.002);
  EXPECT_GT(StrokeReach(Robot("hexapod3")), 0.08);
}

}  // namespace
}  // namespace terrapod
