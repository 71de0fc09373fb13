// Robots of other sizes (scenarios/sizes/): hexapod3 at half and at twice its size, with no
// walking section of their own, walked with the controller's defaults scaled to their size
// (terrapod/size_scaling.h). Each scenario is a hexapod3 experiment with every length scaled
// with the robot; the criteria are those of the hexapod3 tests, their distances scaled too.
// The small robot's servos are given a rotor inertia scaled with it (sim/mjcf_builder.h). Without
// the scaling the half-size robot walked smooth ground at 0.96 cm/s with 1051 ground-truth Rule 1
// ticks and was stuck on the rough ground, and the double-size one walked 3.0 cm/s
// (docs/walking-experiments.md, "Fourteenth session").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "driving_run.h"
#include "shipped_scenario.h"
#include "sim/scenario_runner.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/size_scaling.h"
#include "tripod_fraction.h"

namespace terrapod::sim {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

class RobotSizes : public ::testing::TestWithParam<std::string> {
 protected:
  RobotModel Robot() const { return LoadRobotFile(ResolveRobotPath(GetParam())); }
  // how many times hexapod3's size the robot is (its scenarios' lengths are scaled by this)
  double Size() const {
    return Robot().body.size.x() / LoadRobotFile(ResolveRobotPath("hexapod3")).body.size.x();
  }
  Scenario Load(const std::string& name) const {
    return LoadShippedScenario("sizes/" + name + "-" + GetParam());
  }
};

// hexapod3's speed on smooth ground with the controller's own defaults (its robot file's
// walking section set aside), which the scaled robots are scaled copies of.
double Hexapod3SpeedWithTheDefaults() {
  static const double speed = [] {
    Scenario scenario = LoadShippedScenario("walking/flat-hexapod3");
    scenario.movement.stroke = MovementConfig{}.stroke;
    scenario.posture_level.max_foot_speed = BalanceConfig{}.max_foot_speed;
    return RunScenario(scenario).metrics.mean_speed;
  }();
  return speed;
}

// On smooth ground a tripod emerges, no two ring neighbours' feet are ever off the ground
// together, and the robot walks about as much faster or slower than hexapod3 as its defaults
// are scaled (its servos are as fast: the same gestures take the same time).
TEST_P(RobotSizes, WalksSmoothGroundInATripodAsFastAsItsScaleSays) {
  RunResult r;
  const double fraction = TripodFraction(Load("flat"), &r);
  RecordProperty("tripod_fraction", std::to_string(fraction));
  RecordProperty("speed_cm_s", std::to_string(100 * r.metrics.mean_speed));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GE(fraction, 0.8);
  EXPECT_EQ(r.metrics.rule1_violations, 0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
  EXPECT_GT(r.metrics.mean_speed, 0.7 * SizeScale(Robot()) * Hexapod3SpeedWithTheDefaults());
}

TEST_P(RobotSizes, TurnsOnTheSpot) {
  const RunResult r = RunScenario(Load("turn-on-spot"));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GE(std::abs(r.metrics.mean_yaw_rate) * kDegPerRad, 5.0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

// Rough ground, a step up and one down as high as hexapod3's 10 cm scaled, and an obstacle
// under the left legs: each reaches its goal without falling; the step's riser and the
// obstacle are skipped.
TEST_P(RobotSizes, CrossesRoughGroundStepsAndAnObstacle) {
  const int height_cm = static_cast<int>(std::lround(10 * Size()));
  const std::string obstacle = Size() < 1 ? "obstacle-35mm-left" : "obstacle-14cm-left";
  for (const std::string& name :
       {std::string("rough"), "step-up-" + std::to_string(height_cm) + "cm",
        "step-down-" + std::to_string(height_cm) + "cm", obstacle}) {
    const RunResult r = RunScenario(Load(name));
    EXPECT_FALSE(r.metrics.fell) << name;
    EXPECT_TRUE(r.metrics.goal_time.has_value()) << name;
    EXPECT_EQ(r.metrics.rule1_commanded_violations, 0) << name;
    int skips = 0, left_skips = 0;
    for (int i = 0; i < r.metrics.leg_count; ++i) {
      skips += r.metrics.skips[i];
      if (Robot().legs[i].p_BM.y() > 0) left_skips += r.metrics.skips[i];
    }
    if (name.rfind("step-up", 0) == 0) {
      EXPECT_GT(skips, 0) << name;
    }
    if (name == obstacle) {
      EXPECT_GT(left_skips, 0) << name;
    }
  }
}

// The driving module on: at a cliff the range sensors see the drop, the robot never gets its
// front over the edge, and it turns away.
TEST_P(RobotSizes, AtACliffTurnsAwayAndNeverFalls) {
  const DrivingRun run = RunDriving(Load("cliff"));
  const RunResult& r = run.result;
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GE(run.last.drops, 1);
  EXPECT_LT(run.front_most + Robot().body.size.x() / 2, run.feature_x);
  EXPECT_GT(std::abs(r.metrics.yaw_change) * kDegPerRad, 90.0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

// A wall ahead, the driving module on: the whiskers make the robot back off and turn away, its
// front never within hexapod3's 15 cm of the wall, scaled.
TEST_P(RobotSizes, AtAWallTheWhiskersTurnItAway) {
  const DrivingRun run = RunDriving(Load("wall"));
  const RunResult& r = run.result;
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GE(run.last.avoid_turns + run.last.back_offs, 1);
  EXPECT_LT(run.front_most, run.feature_x - 0.15 * Size());
  EXPECT_GT(std::abs(r.metrics.yaw_change) * kDegPerRad, 30.0);
  EXPECT_EQ(r.metrics.rule1_commanded_violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Hexapod3Scaled, RobotSizes,
                         ::testing::Values("hexapod3-small", "hexapod3-large"), ParamName());

}  // namespace
}  // namespace terrapod::sim
