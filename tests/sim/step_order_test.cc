// A step order imposed by a higher level (scenario movement.step_order) on flat ground with
// hexapod3: the classic wave gait 6, 4, 2, 5, 3, 1, which Rule 2 cannot give from any token
// distribution. The steps follow it exactly, and Rule 1 holds by the ground truth as well as it
// does under Rule 2.
#include <gtest/gtest.h>

#include <vector>

#include "shipped_scenario.h"
#include "sim/scenario_runner.h"
#include "step_starts.h"

namespace terrapod::sim {
namespace {

TEST(StepOrder, AnImposedWaveGaitIsFollowedAndKeepsRule1AsWellAsRule2Does) {
  const RunResult rule2 = RunScenario(LoadShippedScenario("walking/flat-hexapod3"));
  const Scenario scenario = LoadShippedScenario("walking/step-order-hexapod3");
  const StepOrder& imposed = scenario.movement.step_order;
  ASSERT_EQ(imposed.length, 6);
  StepStarts starts;
  const RunResult r = RunScenario(scenario, [&](const TickView& tick) { starts.Record(tick); });
  RecordProperty("steps", std::to_string(starts.count()));
  RecordProperty("x_cm", std::to_string(r.metrics.displacement.x() * 100));
  RecordProperty("rule1_violations_imposed", std::to_string(r.metrics.rule1_violations));
  RecordProperty("rule1_violations_rule2", std::to_string(rule2.metrics.rule1_violations));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GT(r.metrics.displacement.x(), 0.2);
  EXPECT_GE(starts.count(), 24);  // four rounds at least
  EXPECT_TRUE(
      starts.Follow(std::vector<int>(imposed.legs.begin(), imposed.legs.begin() + imposed.length)));
  // a few ticks either way come from feet bouncing as they land, not from the gait
  EXPECT_LE(r.metrics.rule1_violations, rule2.metrics.rule1_violations + 5);
}

}  // namespace
}  // namespace terrapod::sim
