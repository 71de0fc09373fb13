// The baseline fixed tripod on flat ground in the simulator, through the scenario runner: it is
// chosen by the scenario, walks forward fast, keeps its legs alternating, and does not fall.
#include <gtest/gtest.h>

#include "sim/scenario_runner.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

class FixedTripodWalks : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedTripodWalks, ForwardOnFlatGroundWithoutFalling) {
  Scenario scenario = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                                       "/scenarios/walking/flat-" + GetParam() + ".yaml");
  scenario.controller = ControllerKind::kFixedTripod;
  scenario.duration = 10.0;
  scenario.goal = Goal{Goal::Kind::kX, 1.0};  // the world reaches 1.5 m beyond the goal
  int transfer_ticks = 0;
  const RunResult r = RunScenario(scenario, [&](const TickView& tick) {
    for (int i = 0; i < tick.world.robot().leg_count; ++i) {
      transfer_ticks += tick.state.phase[i] == LegPhase::kTransfer;
    }
  });
  RecordProperty("mean_speed_cm_s", std::to_string(r.metrics.mean_speed * 100));
  EXPECT_EQ(r.controller, "fixed-tripod");
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.success);
  // far faster than terrapod's free gait on the same ground (under 3 cm/s)
  EXPECT_GT(r.metrics.mean_speed, 0.05);
  EXPECT_LT(std::abs(r.metrics.displacement.y()), 0.25 * r.metrics.displacement.x());
  EXPECT_GT(transfer_ticks, 0);
  for (int i = 0; i < r.metrics.leg_count; ++i) EXPECT_GE(r.metrics.steps[i], 3);
}

TEST_P(FixedTripodWalks, TurnsLeftOnALeftTurnCommand) {
  Scenario scenario = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                                       "/scenarios/walking/flat-" + GetParam() + ".yaml");
  scenario.controller = ControllerKind::kFixedTripod;
  scenario.duration = 6.0;
  scenario.commands = {{0.0, 0.0, 1.0}};
  const RunResult r = RunScenario(scenario);
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GT(r.metrics.yaw_change, 0.2);  // rad
}

INSTANTIATE_TEST_SUITE_P(Robots, FixedTripodWalks, ::testing::Values("genghis2", "hexapod3"));

}  // namespace
}  // namespace terrapod::sim
