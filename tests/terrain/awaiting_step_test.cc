// Ground accommodation leaves a supporting leg be while it waits for its neighbours' landings to
// step (awaits_step, set by the movement level), as while a neighbour steps: a foot about to lift
// that is pressed down only rocks the body off its neighbours' feet.
#include <gtest/gtest.h>

#include "terrain/standing_on_switches.h"
#include "terrapod/terrain/terrain_level.h"
#include "test_robots.h"

namespace terrapod {
namespace {

// How far leg 1's commanded foot goes down in `ticks` ticks while its switch reads open.
double LoweredBy(bool awaits_step, int ticks) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  const TerrainLevel level(robot, TerrainConfig{});
  auto [command, frame] = testing::StandAtReference(robot);
  frame.foot_contact[0] = false;
  TerrainState state;
  state.legs[0].awaits_step = awaits_step;
  const double z0 = command.feet.p_BF[0].z();
  LegMask supporting{};
  for (int tick = 0; tick < ticks; ++tick) level.Step(frame, 0.01, command, supporting, state);
  return z0 - command.feet.p_BF[0].z();
}

TEST(AwaitingStep, ASupportingLegWaitingToStepIsNotLowered) {
  EXPECT_GT(LoweredBy(false, 10), 0.002);  // ground accommodation: lowered at 0.05 m/s
  EXPECT_EQ(LoweredBy(true, 10), 0.0);
}

}  // namespace
}  // namespace terrapod
