// The paper's walking experiments on terrain, as scenario runs (scenarios/experiments/):
// the emergent tripod gait and its resynchronisation after missed contact detections, rough
// random ground, 10 cm steps up and down and a 7 cm obstacle under the left legs, for the paper's
// genghis2, the six-legged hexapod3 and the eight-legged octopod3. What is not met yet (genghis2
// on the steps) is in docs/walking-experiments.md. Every run keeps Rule 1 as the controller
// commands it (no two ring neighbours stepping together); by the ground truth (rule1_violations)
// supporting feet still lose the ground on terrain, which is not asserted.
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
// detections are missed (faults.missed_contact_rate: 0.05). On eight legs the same rules give
// its analogue, two alternating groups of four (every other leg round the ring).
TEST_P(TripodGait, EmergesOnSmoothGroundAndResynchronisesAfterMissedContacts) {
  for (const std::string& name :
       {"walking/flat-" + GetParam(), "experiments/missed-contacts-" + GetParam()}) {
    RunResult r;
    const double fraction = TripodFraction(LoadShippedScenario(name), &r);
    RecordProperty(TestNameOf(name) + "_tripod_fraction", std::to_string(fraction));
    EXPECT_FALSE(r.metrics.fell) << name;
    EXPECT_GE(fraction, 0.8) << name;
    EXPECT_EQ(r.metrics.rule1_commanded_violations, 0) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, TripodGait, ::testing::Values("genghis2", "hexapod3", "octopod3"),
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
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RoughGround,
                         ::testing::Values("rough-seed1-genghis2", "rough-seed2-genghis2",
                                           "rough-seed3-genghis2", "rough-seed1-hexapod3",
                                           "rough-seed2-hexapod3", "rough-seed3-hexapod3",
                                           "rough-4cm-seed1-hexapod3", "rough-4cm-seed2-hexapod3",
                                           "rough-4cm-seed3-hexapod3", "rough-4cm-seed7-hexapod3",
                                           "rough-seed1-octopod3", "rough-seed2-octopod3",
                                           "rough-seed3-octopod3"),
                         ParamName());

// The 3-joint robots: six legs, and eight. genghis2 is not among them
// (docs/walking-experiments.md).
class ThreeJointLegs : public ::testing::TestWithParam<std::string> {};

// It climbs a 10 cm step up, its legs skipping the riser, and reaches the goal beyond.
TEST_P(ThreeJointLegs, ClimbsATenCentimetreStepSkippingItsRiser) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/step-up-10cm-" + GetParam()));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  int skips = 0;
  for (int i = 0; i < r.metrics.leg_count; ++i) skips += r.metrics.skips[i];
  EXPECT_GT(skips, 0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

// It walks down a 10 cm step and reaches the goal beyond. The slope adaptation shifts the body
// back as it tips forward over the edge; the strokes follow that shift, or no leg would have
// anything left to step for and the robot would stop at the edge.
TEST_P(ThreeJointLegs, WalksDownATenCentimetreStep) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/step-down-10cm-" + GetParam()));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

// A 7 cm obstacle under the left legs (Figure 7): the left legs skip onto it, and the robot
// reaches the goal beyond it.
TEST_P(ThreeJointLegs, ItsLeftLegsClimbASevenCentimetreObstacleSkipping) {
  const Scenario scenario = LoadShippedScenario("experiments/obstacle-7cm-left-" + GetParam());
  const RunResult r = RunScenario(scenario);
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  int left_skips = 0;
  for (int i = 0; i < robot.leg_count; ++i) {
    if (robot.legs[i].p_BM.y() > 0) left_skips += r.metrics.skips[i];
  }
  EXPECT_GT(left_skips, 0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, ThreeJointLegs, ::testing::Values("hexapod3", "octopod3"),
                         ParamName());

// genghis2 and the 7 cm obstacle under its left legs (Figure 7): the left legs skip the
// obstacle's face and climb onto it, and the robot reaches the goal beyond, as the 3-joint
// robots' case asks. (From start 0 legs 1, 3 and 5 each skip, as in the figure; on a 6 cm
// obstacle often the front left alone.) Met since the extreme situations lean the body toward
// a leg that finds no ground (terrain_config.h): from 3 of 4 starts of this file, and 23 of 45
// runs over other heights and placements (docs/walking-experiments.md, "Twenty-third session").
TEST(Genghis2, ItsLeftLegsSkipOntoASevenCentimetreObstacleAndItReachesTheGoal) {
  const RunResult r = RunScenario(LoadShippedScenario("experiments/obstacle-7cm-left-genghis2"));
  RecordProperty("goal_time_s", r.metrics.goal_time ? std::to_string(*r.metrics.goal_time) : "-");
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.goal_time.has_value());
  int left_skips = 0;
  for (int leg : {0, 2, 4}) {
    RecordProperty("skips_leg" + std::to_string(leg + 1), r.metrics.skips[leg]);
    left_skips += r.metrics.skips[leg];
  }
  EXPECT_GE(r.metrics.skips[0], 1);  // the front left meets the obstacle's face first
  EXPECT_GT(left_skips, 0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

}  // namespace
}  // namespace terrapod::sim
