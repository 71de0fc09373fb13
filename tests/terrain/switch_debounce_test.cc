// A foot switch chatters as a supporting foot rocks on the ground: a supporting leg is taken off
// the ground only when its switch has stayed open for three ticks in a row. A foot coming down
// is believed on the switch as before.
#include <gtest/gtest.h>

#include "terrain/standing_on_switches.h"
#include "terrapod/terrain/terrain_level.h"
#include "test_robots.h"

namespace terrapod {
namespace {

struct Standing {
  RobotModel robot = testing::ShippedRobot("genghis2-contacts");
  TerrainLevel level{robot, TerrainConfig{}};
  testing::StandingOnSwitches start = testing::StandAtReference(robot);
  PostureCommand& command = start.command;
  SensorFrame& frame = start.frame;
  TerrainState state;
  LegMask supporting{};

  Standing() {
    for (int tick = 0; tick < 5; ++tick) Tick();
  }
  void Tick() { level.Step(frame, 0.01, command, supporting, state); }
};

TEST(FootSwitchDebounce, ASupportingFootStaysDownThroughTwoOpenTicks) {
  Standing s;
  ASSERT_TRUE(s.supporting[0]);
  const double z = s.command.feet.p_BF[0].z();
  s.frame.foot_contact[0] = false;
  for (int tick = 0; tick < 2; ++tick) {
    s.Tick();
    EXPECT_TRUE(s.supporting[0]) << "tick " << tick;
    EXPECT_EQ(s.state.legs[0].mode, LegTerrainMode::kSupport);
  }
  s.frame.foot_contact[0] = true;
  s.Tick();
  EXPECT_TRUE(s.supporting[0]);
  EXPECT_DOUBLE_EQ(s.command.feet.p_BF[0].z(), z);  // never lowered
}

TEST(FootSwitchDebounce, ASupportingFootIsLoweredAfterThreeOpenTicks) {
  Standing s;
  s.frame.foot_contact[0] = false;
  s.Tick();
  s.Tick();
  EXPECT_TRUE(s.supporting[0]);
  s.Tick();
  EXPECT_FALSE(s.supporting[0]);
  EXPECT_EQ(s.state.legs[0].mode, LegTerrainMode::kDescend);
}

TEST(FootSwitchDebounce, AFootComingDownIsNotHeldUp) {
  Standing s;
  s.state.legs[0].mode = LegTerrainMode::kDescend;
  s.frame.foot_contact[0] = false;
  const double z = s.command.feet.p_BF[0].z();
  s.Tick();
  EXPECT_FALSE(s.supporting[0]);
  EXPECT_LT(s.command.feet.p_BF[0].z(), z);  // lowered on the first open tick
}

}  // namespace
}  // namespace terrapod
