// The paper's walking experiments on terrain, as scenario runs (scenarios/experiments/):
// the emergent tripod gait and its resynchronisation after missed contact detections, rough
// random ground, a 10 cm step up and a 7 cm obstacle under the left legs. What is not met yet
// (steps down, genghis2 on the step and the obstacle) is in docs/walking-experiments.md.
#include <gtest/gtest.h>

#include <vector>

#include "shipped_scenario.h"
#include "sim/scenario_runner.h"
#include "terrapod/io/robot_file.h"
#include "tripod_fraction.h"

namespace terrapod::sim {
namespace {

class TripodGait : public ::testing::TestWithParam<std::string> {};

// On smooth ground the free gait is a tripod, and it stays one when 5% of the contact
// detections are missed (faults.missed_contact_rate: 0.05).
TEST_P(TripodGait, EmergesOnSmoothGroundAndResynchronisesAfterMissedContacts) {
  for (const std::string& name :
       {"walking/flat-" + GetParam(), "experiments/missed-contacts-" + GetParam()}) {
    RunResult r;
    const double fraction = TripodFraction(LoadShippedScenario(name), &r);
    RecordProperty(TestNameOf(name) + "_tripod_fraction", std::to_string(fraction));
    EXPECT_FALSE(r.metrics.fell) << name;
    EXPECT_GE(fraction, 0.8) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, TripodGait, ::testing::Values("genghis2", "hexapod3"),
                         ParamName());

class RoughGround : public ::testing::TestWithParam<std::string> {};

// Rough random ground (cells up to 2 cm above or below), three seeds: the goal is reached
// without falling. hexapod3 also over cells up to 4 cm above or below (8 cm peak to peak, most
// of its 10 cm standing height), three seeds.
TEST_P(RoughGround, ReachesTheGoalWithoutFalling) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/" + GetParam()));
  RecordProperty("goal_time_s", r.metrics.goal_time ? std::to_string(*r.metrics.goal_time) : "-");
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
}

INSTANTIATE_TEST_SUITE_P(Seeds, RoughGround,
                         ::testing::Values("rough-seed1-genghis2", "rough-seed2-genghis2",
                                           "rough-seed3-genghis2", "rough-seed1-hexapod3",
                                           "rough-seed2-hexapod3", "rough-seed3-hexapod3",
                                           "rough-4cm-seed1-hexapod3", "rough-4cm-seed2-hexapod3",
                                           "rough-4cm-seed3-hexapod3", "rough-4cm-seed7-hexapod3"),
                         ParamName());

// hexapod3 climbs a 10 cm step up, its legs skipping the riser, and reaches the goal beyond.
TEST(Hexapod3, ClimbsATenCentimetreStepSkippingItsRiser) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/step-up-10cm-hexapod3"));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  int skips = 0;
  for (int i = 0; i < r.metrics.leg_count; ++i) skips += r.metrics.skips[i];
  EXPECT_GT(skips, 0);
}

// hexapod3 walks down a 10 cm step and reaches the goal beyond. The slope adaptation shifts the
// body back as it tips forward over the edge; the strokes follow that shift, or no leg would
// have anything left to step for and the robot would stop at the edge.
TEST(Hexapod3, WalksDownATenCentimetreStep) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/step-down-10cm-hexapod3"));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
}

// A 7 cm obstacle under the left legs (Figure 7): the left legs skip onto it, and the robot
// reaches the goal beyond it.
TEST(Hexapod3, ItsLeftLegsClimbASevenCentimetreObstacleSkipping) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/obstacle-7cm-left-hexapod3"));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  const RobotModel robot =
      LoadRobotFile(LoadShippedScenario("experiments/obstacle-7cm-left-hexapod3").robot_file);
  int left_skips = 0;
  for (int i = 0; i < robot.leg_count; ++i) {
    if (robot.legs[i].p_BM.y() > 0) left_skips += r.metrics.skips[i];
  }
  EXPECT_GT(left_skips, 0);
}

}  // namespace
}  // namespace terrapod::sim
