// The viewer's keys as logic: what overrides the scenario's command, how the levels switch.
#include "sim/viewer_controls.h"

#include <gtest/gtest.h>

namespace terrapod::sim {
namespace {

Levels Walking() { return Levels{true, true, true, false}; }

// the rule the controller has today: movement steps through the terrain level
std::string NeedsTerrainForMovement(const Levels& l) {
  return l.movement && !l.terrain ? "movement needs terrain" : "";
}

TEST(ViewerControls, ArrowsOverrideTheScenarioOnlyWhileHeld) {
  ViewerControls c(Walking(), {});
  const DriveCommand scenario{0.5, 0.2};
  EXPECT_EQ(c.Command(scenario).speed, 0.5);
  c.Press(ViewerKey::kDown);
  c.Press(ViewerKey::kLeft);
  EXPECT_TRUE(c.driving());
  EXPECT_EQ(c.Command(scenario).speed, -1.0);
  EXPECT_EQ(c.Command(scenario).turn, 1.0);  // turn > 0 is to the left
  c.Release(ViewerKey::kLeft);
  EXPECT_EQ(c.Command(scenario).turn, 0.0);
  c.Release(ViewerKey::kDown);
  EXPECT_FALSE(c.driving());
  EXPECT_EQ(c.Command(scenario).speed, 0.5);
  EXPECT_EQ(c.Command(scenario).turn, 0.2);
}

TEST(ViewerControls, CruiseLatchesTheCommandAndArrowsStepIt) {
  ViewerControls c(Walking(), {});
  const DriveCommand scenario{0.5, 0.0};
  c.Command(scenario);
  c.Press(ViewerKey::kCruise);
  c.Press(ViewerKey::kUp);
  c.Release(ViewerKey::kUp);
  c.Press(ViewerKey::kRight);
  c.Release(ViewerKey::kRight);
  const DriveCommand latched = c.Command(DriveCommand{0.0, 0.0});  // the scenario changed
  EXPECT_DOUBLE_EQ(latched.speed, 0.5 + ViewerControls::kCruiseStep);
  EXPECT_DOUBLE_EQ(latched.turn, -ViewerControls::kCruiseStep);
  for (int k = 0; k < 10; ++k) {
    c.Press(ViewerKey::kUp);
    c.Release(ViewerKey::kUp);
  }
  EXPECT_EQ(c.Command(scenario).speed, 1.0);  // clamped
  c.Press(ViewerKey::kCruise);
  EXPECT_EQ(c.Command(scenario).speed, 0.5);
}

TEST(ViewerControls, SwitchingALevelOffSwitchesOffEveryLevelAboveIt) {
  ViewerControls c(Walking(), NeedsTerrainForMovement);
  c.Press(ViewerKey::kLevel3);  // terrain
  EXPECT_TRUE(c.levels().posture);
  EXPECT_FALSE(c.levels().terrain);
  EXPECT_FALSE(c.levels().movement);
  EXPECT_EQ(LevelsText(c.levels()), "posture - - -");
  c.Press(ViewerKey::kLevel2);  // movement on brings terrain back under it
  EXPECT_TRUE(c.levels().terrain);
  EXPECT_TRUE(c.levels().movement);
  c.Press(ViewerKey::kLevel4);  // posture off: nothing runs
  EXPECT_EQ(LevelsText(c.levels()), "- - - -");
}

TEST(ViewerControls, ALevelTheControllerRefusesStaysAsItWasWithTheReason) {
  ViewerControls c(Walking(),
                   [](const Levels& l) -> std::string { return l.drive ? "not built yet" : ""; });
  c.Press(ViewerKey::kLevel1);
  EXPECT_FALSE(c.levels().drive);
  EXPECT_TRUE(c.levels().movement);
  EXPECT_NE(c.message().find("not built yet"), std::string::npos);
}

TEST(ViewerControls, SimulationSpeedDoublesAndHalvesWithinItsBounds) {
  ViewerControls c(Walking(), {});
  c.Press(ViewerKey::kFaster);
  EXPECT_EQ(c.sim_speed(), 2.0);
  for (int k = 0; k < 20; ++k) c.Press(ViewerKey::kFaster);
  EXPECT_EQ(c.sim_speed(), ViewerControls::kMaxSimSpeed);
  for (int k = 0; k < 40; ++k) c.Press(ViewerKey::kSlower);
  EXPECT_EQ(c.sim_speed(), ViewerControls::kMinSimSpeed);
}

TEST(ViewerControls, RestartIsTakenOnceAndBringsBackTheScenario) {
  ViewerControls c(Walking(), NeedsTerrainForMovement);
  c.Press(ViewerKey::kLevel3);
  c.Press(ViewerKey::kPause);
  c.Press(ViewerKey::kCruise);
  c.Press(ViewerKey::kRestart);
  EXPECT_TRUE(c.TakeRestart());
  EXPECT_FALSE(c.TakeRestart());
  c.Restarted(Walking());
  EXPECT_TRUE(c.levels().movement);
  EXPECT_FALSE(c.paused());
  EXPECT_FALSE(c.cruise());
}

}  // namespace
}  // namespace terrapod::sim
