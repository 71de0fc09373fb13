// The scenario runner's input hook, as the viewer uses it: a command in place of the scenario's,
// levels switched during a run, a run ended early.
#include <gtest/gtest.h>

#include "sim/scenario_runner.h"
#include "sim/world.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

Scenario Walking(double duration) {
  Scenario s =
      LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/walking/flat-hexapod3.yaml");
  s.duration = duration;
  return s;
}

double BodyX(const World& world) { return world.data()->xpos[3 * world.torso_body()]; }

// The scenario says full speed ahead; the hook says full speed back, and it walks back.
TEST(InputHook, ReplacesTheScenarioCommand) {
  const RunResult r = RunScenario(Walking(12), {}, [](double, TickInput& in) {
    in.command = DriveCommand{-1.0, 0.0};
  });
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_LT(r.metrics.displacement.x(), -0.1);
}

// Switching the movement level off halfway (the paper's "deactivate the levels above" test):
// the robot stops walking and stands on posture and terrain control. (The balances first centre
// the body over the feet it stopped on, a centimetre or two; then it stands still.)
TEST(InputHook, SwitchesLevelsDuringARun) {
  double x_at_switch = 0, x_settled = 0, x_end = 0;
  bool levels_seen_off = false;
  const RunResult r = RunScenario(
      Walking(14),
      [&](const TickView& tick) {
        if (tick.t <= 8.0) x_at_switch = BodyX(tick.world);
        if (tick.t <= 10.0) x_settled = BodyX(tick.world);
        x_end = BodyX(tick.world);
        if (tick.t > 8.0) levels_seen_off = !tick.levels.movement && tick.levels.terrain;
      },
      [](double t, TickInput& in) { in.levels.movement = t < 8.0; });
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(levels_seen_off);
  EXPECT_GT(x_at_switch, 0.05) << "it walked before the switch";
  EXPECT_NEAR(x_settled, x_at_switch, 0.04) << "it stopped";
  EXPECT_NEAR(x_end, x_settled, 0.005) << "and stood";
  RecordProperty("x_at_switch", std::to_string(x_at_switch));
  RecordProperty("x_settled", std::to_string(x_settled));
  RecordProperty("x_end", std::to_string(x_end));
}

TEST(InputHook, StopsTheRun) {
  const RunResult r =
      RunScenario(Walking(10), {}, [](double t, TickInput& in) { in.stop = t >= 1.0; });
  EXPECT_NEAR(r.metrics.sim_time, 1.0, 0.02);
}

TEST(InputHook, LevelsTheControllerCannotRunAreBadInput) {
  EXPECT_THROW(
      RunScenario(Walking(1), {}, [](double, TickInput& in) { in.levels.terrain = false; }),
      InputError);
}

}  // namespace
}  // namespace terrapod::sim
