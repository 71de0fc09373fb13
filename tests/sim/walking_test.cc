// The whole controller walking (posture, terrain and movement levels) on smooth ground: a first
// check of the movement level (issue 5 holds the paper's walking experiments).
#include <gtest/gtest.h>

#include "sim/scenario_runner.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

class WalksOnFlatGround : public ::testing::TestWithParam<std::string> {};

// Forward at full speed for 30 s: the body advances, every leg steps, Rule 1 always holds, and
// the robot stays up.
TEST_P(WalksOnFlatGround, AdvancesWithEveryLegSteppingAndNeverTwoNeighboursUp) {
  const Scenario scenario = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                                             "/scenarios/walking/flat-" + GetParam() + ".yaml");
  const RunResult r = RunScenario(scenario);
  RecordProperty("mean_speed_cm_s", std::to_string(r.metrics.mean_speed * 100));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GT(r.metrics.displacement.x(), 0.2);
  EXPECT_EQ(r.metrics.rule1_violations, 0);
  for (int i = 0; i < r.metrics.leg_count; ++i) EXPECT_GE(r.metrics.steps[i], 4) << "leg " << i + 1;
}

INSTANTIATE_TEST_SUITE_P(Robots, WalksOnFlatGround,
                         ::testing::Values("genghis2", "genghis2-contacts", "hexapod3"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace terrapod::sim
