// A stepping foot found loaded far below the foothold it left is believed only after
// deep_foothold_readings loaded readings in a row; one found near that height after two.
#include <gtest/gtest.h>

#include "terrain/standing_on_switches.h"
#include "terrapod/terrain/terrain_level.h"
#include "test_robots.h"

namespace terrapod {
namespace {

// Ticks of the terrain level until leg 0, coming down `below` (m) under the foothold its step
// left, is taken as supporting; every foot reads loaded all along (foot switches).
int TicksUntilTheStepLands(double below, const TerrainConfig& config) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  const TerrainLevel level(robot, config);
  auto [command, frame] = testing::StandAtReference(robot);
  TerrainState state;
  LegTerrainState& leg = state.legs[0];
  leg.mode = LegTerrainMode::kDescend;
  leg.stepping = true;
  leg.step_origin = command.feet.p_BF[0] + Vec3(-0.06, 0, below);
  LegMask supporting{};
  for (int tick = 1; tick <= 100; ++tick) {
    level.Step(frame, 0.01, command, supporting, state);
    if (supporting[0]) return tick;
  }
  return -1;
}

TEST(DeepFoothold, IsBelievedOnlyAfterTheDeepReadingsInARow) {
  TerrainConfig config;
  ASSERT_EQ(config.deep_foothold_readings, 10);
  EXPECT_EQ(TicksUntilTheStepLands(0.02, config), 2);   // rough ground: two readings
  EXPECT_EQ(TicksUntilTheStepLands(0.08, config), 10);  // over an edge: ten
  config.deep_foothold_readings = 4;
  EXPECT_EQ(TicksUntilTheStepLands(0.08, config), 4);
}

}  // namespace
}  // namespace terrapod
