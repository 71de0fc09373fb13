// The paper's terrain-level experiments (movement and drive off), as real MuJoCo runs of the
// scenarios in scenarios/terrain-adaptation/ (ctest label "scenario").
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sim/run_metrics.h"
#include "sim/scenario_runner.h"
#include "terrapod/io/scenario_file.h"
#include "test_robots.h"

namespace terrapod::sim {
namespace {

// A run's result (the terrain-adaptation measures are in it: feet_down_at_end,
// clearance_at_end, foothold_searches, as `terrapod bench` reports them for variants) and where
// leg 1's foot ended.
struct Outcome {
  RunResult result;
  Eigen::Vector3d leg1_foot = Eigen::Vector3d::Zero();  // world frame, at the end
};

Outcome RunExperiment(const std::string& name) {
  const Scenario scenario = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                                             "/scenarios/terrain-adaptation/" + name + ".yaml");
  Outcome o;
  o.result = RunScenario(scenario, [&](const TickView& tick) {
    const mjtNum* foot = tick.world.data()->site_xpos + 3 * tick.world.leg(0).foot_site;
    o.leg1_foot = Eigen::Vector3d(foot[0], foot[1], foot[2]);
  });
  ::testing::Test::RecordProperty(
      "settled_time",
      o.result.metrics.settled_time ? std::to_string(*o.result.metrics.settled_time) : "never");
  return o;
}

void ExpectSettledOnAllFeet(const Outcome& o, double within) {
  const RunMetrics& m = o.result.metrics;
  EXPECT_FALSE(m.fell);
  ASSERT_TRUE(m.settled_time.has_value()) << "never had every foot down for 1 s";
  EXPECT_LT(*m.settled_time, within);
  EXPECT_EQ(m.feet_down_at_end, m.leg_count);
  EXPECT_GT(m.clearance_at_end, 0.02);  // up on its legs
  ASSERT_TRUE(m.min_stability_margin.has_value());
  EXPECT_GT(*m.min_stability_margin, 0.05);
}

class TerrainAdaptation : public ::testing::TestWithParam<std::string> {};

// Released on uneven ground (+-3 cm), every foot on the ground within a few seconds.
TEST_P(TerrainAdaptation, ReleasedOnUnevenGroundSettlesOnAllFeet) {
  ExpectSettledOnAllFeet(RunExperiment("uneven-" + GetParam()), 5.0);
}

// One leg on a 13 cm step, the others on flat ground: all feet in contact, body stable
// (hexapod3; genghis2's 2-joint legs cannot, below).
TEST(TerrainAdaptationHexapod3, OneLegOnAThirteenCentimetreStepSettlesOnAllFeet) {
  ExpectSettledOnAllFeet(RunExperiment("step-under-leg-hexapod3"), 15.0);
}

// genghis2 with one leg on the 13 cm step (the paper's Genghis II: more than 12 cm). With the
// box 2.5 cm beside the body no posture has that foot on the box top and the others on the
// floor: a straight 2-joint leg clears the box's near edge only with its mount about as high as
// the top, and the other legs then need 11 to 12.4 cm of their 10 (docs/walking-experiments.md,
// "Ninth session"). What it does, as over the hole it cannot reach the bottom of: the legs that
// cannot reach the floor search, and the robot stays up on its legs. (Released with the leg's
// shin inside the box's edge, MuJoCo threw the robot off the box onto flat ground, where it
// settled on all feet: this test's old form passed that way; see
// World.ReleasesEveryLegLinkClearOfRaisedGround.)
TEST(TerrainAdaptationGenghis2, OnAThirteenCentimetreStepUnderOneLegItSearchesAndStaysUp) {
  const Outcome o = RunExperiment("step-under-leg-genghis2");
  EXPECT_FALSE(o.result.metrics.fell);
  EXPECT_GT(o.result.metrics.clearance_at_end, 0.02);
  int searches = 0;
  for (int i = 1; i < o.result.metrics.leg_count; ++i) {
    searches += o.result.metrics.foothold_searches[i];
  }
  EXPECT_GE(searches, 1);
}

// One leg over a hole too deep to reach: the leg searches, and the robot stays up.
TEST_P(TerrainAdaptation, OverAHoleTooDeepTheLegSearchesAndTheRobotStaysUp) {
  const Outcome o = RunExperiment("deep-hole-" + GetParam());
  EXPECT_FALSE(o.result.metrics.fell);
  EXPECT_GE(o.result.metrics.foothold_searches[0], 1);
  EXPECT_GT(o.result.metrics.clearance_at_end, 0.02);
}

// genghis2, one leg over an 8 cm deep hole: about the deepest its legs reach. Its foot does not
// reach the bottom: it ends pressed against the hole's inner wall 2.5 cm above it, the leg near
// straight down, held by friction (docs/walking-experiments.md, "Seventeenth session").
TEST(TerrainAdaptationGenghis2, OneLegOverAnEightCentimetreHoleSettlesOnAllFeet) {
  ExpectSettledOnAllFeet(RunExperiment("hole-8cm-under-leg-genghis2"), 15.0);
}

// A leg pushed horizontally into a 4 cm box skips over it: it backs off and lifts at least once,
// and its foot ends beyond the box's near face, the robot still up. For genghis2 also with the
// box 6 mm farther ("far-genghis2"), where the blocked foot lags its command by less.
class BoxPush : public ::testing::TestWithParam<std::string> {};

TEST_P(BoxPush, ALegPushedIntoABoxSkipsOverIt) {
  const Outcome o = RunExperiment("box-push-" + GetParam());
  const Scenario scenario =
      LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) +
                       "/scenarios/terrain-adaptation/box-push-" + GetParam() + ".yaml");
  const TerrainFeature& box = scenario.terrain.at(0);
  EXPECT_FALSE(o.result.metrics.fell);
  EXPECT_GE(o.result.metrics.skips[0], 1);
  EXPECT_GT(o.leg1_foot.x(), box.center.x() - box.size.x() / 2);
  EXPECT_GT(o.result.metrics.clearance_at_end, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Placements, BoxPush,
                         ::testing::Values("genghis2", "far-genghis2", "hexapod3"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// hexapod3's 3-joint leg goes past the box and puts its foot down on the far side.
TEST(TerrainAdaptationHexapod3, APushedLegEndsOnTheFarSideOfTheBoxOnTheGround) {
  const Outcome o = RunExperiment("box-push-hexapod3");
  EXPECT_GT(o.leg1_foot.x(), 0.26 + 0.005);  // the box ends at x = 0.26
  EXPECT_LT(o.leg1_foot.z(), 0.02);          // on the ground, not on the box
  EXPECT_EQ(o.result.metrics.feet_down_at_end, o.result.metrics.leg_count);
}

// How far below the underside of the body a foot reaches: the deepest hole under one leg the
// robot can put that foot down in while its body stays above the rim (joint ranges sampled
// every half degree).
double ReachBelowBelly(const std::string& robot_name) {
  const RobotModel robot = testing::ShippedRobot(robot_name);
  const LegModel& leg = robot.legs[0];
  constexpr double kStep = 0.5 * 3.14159265358979323846 / 180;
  double lowest = 0.0;
  JointAngles q{};
  for (q[1] = leg.joints[1].min_angle; q[1] <= leg.joints[1].max_angle; q[1] += kStep) {
    if (leg.joint_count == 2) {
      lowest = std::min(lowest, ForwardKinematics(leg, q).z());
      continue;
    }
    for (q[2] = leg.joints[2].min_angle; q[2] <= leg.joints[2].max_angle; q[2] += kStep) {
      lowest = std::min(lowest, ForwardKinematics(leg, q).z());
    }
  }
  return -lowest - robot.body.size.z() / 2;
}

// The paper's Genghis II accommodated a hole more than 12 cm deep under one leg. With the
// dimensions the paper gives (legs about 10 cm, 8 cm of clearance with the legs vertical) a
// foot reaches only 8 cm below the body, so no controller can do it with this model: the
// 8 cm hole above is its test, and a 13 cm hole is hexapod3's. This pins the geometry, so a
// model change that makes the deeper hole possible shows up here.
TEST(TerrainAdaptationGeometry, Genghis2ReachesEightCentimetresBelowItsBellyHexapod3MoreThan12) {
  RecordProperty("genghis2_reach_m", std::to_string(ReachBelowBelly("genghis2")));
  RecordProperty("hexapod3_reach_m", std::to_string(ReachBelowBelly("hexapod3")));
  EXPECT_NEAR(ReachBelowBelly("genghis2"), 0.08, 0.002);
  EXPECT_GT(ReachBelowBelly("hexapod3"), 0.12);
}

// genghis2 with one leg over the 13 cm hole it cannot reach the bottom of: as over any hole too
// deep, the leg searches, and the robot stays up, its body clear of the ground.
TEST(TerrainAdaptationGenghis2, OverAThirteenCentimetreHoleTheLegSearchesAndTheRobotStaysUp) {
  const Outcome o = RunExperiment("hole-under-leg-genghis2");
  EXPECT_FALSE(o.result.metrics.fell);
  EXPECT_GE(o.result.metrics.foothold_searches[0], 1);
  EXPECT_GT(o.result.metrics.clearance_at_end, 0.02);
}

// One leg over a 13 cm deep hole (hexapod3; genghis2's legs cannot reach that deep, see
// above).
TEST(TerrainAdaptationHexapod3, OneLegOverAThirteenCentimetreHoleSettlesOnAllFeet) {
  ExpectSettledOnAllFeet(RunExperiment("hole-under-leg-hexapod3"), 15.0);
}

// On a 15 degree slope (uphill ahead), slope adaptation raises the least stability margin.
TEST_P(TerrainAdaptation, SlopeAdaptationRaisesTheStabilityMarginOnAFifteenDegreeSlope) {
  const Outcome on = RunExperiment("slope15-on-" + GetParam());
  const Outcome off = RunExperiment("slope15-off-" + GetParam());
  ASSERT_TRUE(on.result.metrics.min_stability_margin && off.result.metrics.min_stability_margin);
  RecordProperty("margin_on", std::to_string(*on.result.metrics.min_stability_margin));
  RecordProperty("margin_off", std::to_string(*off.result.metrics.min_stability_margin));
  EXPECT_FALSE(on.result.metrics.fell);
  EXPECT_GT(*on.result.metrics.min_stability_margin,
            *off.result.metrics.min_stability_margin + 0.005);
}

INSTANTIATE_TEST_SUITE_P(Robots, TerrainAdaptation, ::testing::Values("genghis2", "hexapod3"));

}  // namespace
}  // namespace terrapod::sim

namespace terrapod::sim {
namespace {

// With foot switches, ground accommodation need not wait for still joints: the same uneven
// ground is settled on sooner (the paper's prediction for contact sensors).
TEST(TerrainAdaptationGenghis2, FootSwitchesSettleSoonerThanLoadSensing) {
  const Outcome loads = RunExperiment("uneven-genghis2");
  const Outcome switches = RunExperiment("uneven-genghis2-contacts");
  ASSERT_TRUE(loads.result.metrics.all_feet_contact_time &&
              switches.result.metrics.all_feet_contact_time);
  RecordProperty("all_feet_loads", std::to_string(*loads.result.metrics.all_feet_contact_time));
  RecordProperty("all_feet_switches",
                 std::to_string(*switches.result.metrics.all_feet_contact_time));
  EXPECT_LT(*switches.result.metrics.all_feet_contact_time,
            0.5 * *loads.result.metrics.all_feet_contact_time);
  ExpectSettledOnAllFeet(switches, 5.0);
}

// A block under the belly, taller than the body's clearance: with obstacle avoidance the body
// contact raises the body off it and the robot stands on all feet; without, it rests on it.
TEST(TerrainAdaptationHexapod3, ABellyContactRaisesTheBodyOffTheObstacle) {
  const Outcome on = RunExperiment("belly-box-on-hexapod3");
  const Outcome off = RunExperiment("belly-box-off-hexapod3");
  RecordProperty("clearance_on_mm", std::to_string(on.result.metrics.clearance_at_end * 1000));
  RecordProperty("clearance_off_mm", std::to_string(off.result.metrics.clearance_at_end * 1000));
  EXPECT_TRUE(on.result.metrics.settled_time.has_value());
  // the belly off the block with obstacle avoidance (3 mm when written), resting on it without
  // (its feet touch the ground too, but the block carries the body)
  EXPECT_GT(on.result.metrics.clearance_at_end, 0.0015);
  EXPECT_LT(off.result.metrics.clearance_at_end, 0.0005);
  EXPECT_FALSE(on.result.metrics.fell);
}

}  // namespace
}  // namespace terrapod::sim
