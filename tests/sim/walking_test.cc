// The whole controller walking (posture, terrain and movement levels) on smooth ground: a first
// check of the movement level (issue 5 holds the paper's walking experiments).
#include <gtest/gtest.h>

#include "sim/scenario_runner.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

class WalksOnFlatGround : public ::testing::TestWithParam<std::string> {};

// Forward at full speed for 30 s: the body advances, every leg steps, the robot stays up, and
// the token ring never lets two ring neighbours swing forward at once (Rule 1 as the movement
// level applies it: no two neighbours in transfer or skip together).
//
// The feet themselves do not keep Rule 1 yet: the ground truth (rule1_violations) counts
// hundreds of ticks in which two neighbouring feet touch nothing, and ground accommodation may
// lower a supporting leg that lost its load beside a stepping one. Both are recorded here and
// reported in issue 5, not asserted.
TEST_P(WalksOnFlatGround, AdvancesWithEveryLegSteppingAndNeverTwoNeighboursSwinging) {
  const Scenario scenario = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                                             "/scenarios/walking/flat-" + GetParam() + ".yaml");
  int swinging_together = 0, off_support_together = 0;
  const RunResult r = RunScenario(scenario, [&](const TickView& tick) {
    const RobotModel& robot = tick.world.robot();
    for (int k = 0; k < robot.leg_count; ++k) {
      const int a = robot.neighbour_ring[k];
      const int b = robot.neighbour_ring[(k + 1) % robot.leg_count];
      auto swinging = [&](int leg) {
        return tick.state.phase[leg] == LegPhase::kTransfer ||
               tick.state.phase[leg] == LegPhase::kSkip;
      };
      swinging_together += swinging(a) && swinging(b);
      off_support_together +=
          tick.state.phase[a] != LegPhase::kSupport && tick.state.phase[b] != LegPhase::kSupport;
    }
  });
  RecordProperty("mean_speed_cm_s", std::to_string(r.metrics.mean_speed * 100));
  RecordProperty("ground_truth_rule1_violations", std::to_string(r.metrics.rule1_violations));
  RecordProperty("neighbours_off_support_together", std::to_string(off_support_together));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GT(r.metrics.displacement.x(), 0.2);
  EXPECT_EQ(swinging_together, 0);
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
