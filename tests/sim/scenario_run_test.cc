// Real MuJoCo runs of the shipped scenarios (ctest label "scenario").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/result_json.h"
#include "sim/scenario_runner.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

std::string ScenarioPath(const std::string& relative) {
  return std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/" + relative;
}

// The run, checking on every tick that nothing in the simulation became NaN.
RunResult RunChecked(const Scenario& scenario) {
  return RunScenario(scenario, [](const TickView& tick) {
    const mjModel* m = tick.world.model();
    for (int k = 0; k < m->nq; ++k) ASSERT_TRUE(std::isfinite(tick.world.data()->qpos[k])) << k;
    for (int i = 0; i < tick.targets.leg_count; ++i) {
      for (int j = 0; j < 3; ++j) ASSERT_TRUE(std::isfinite(tick.targets.q[i][j]));
    }
  });
}

class StandsOnFlatGround : public ::testing::TestWithParam<std::string> {};

TEST_P(StandsOnFlatGround, ReleasedItLandsOnAllFeetAndStaysUp) {
  const Scenario scenario = LoadScenarioFile(ScenarioPath(GetParam()));
  double last_clearance = 0.0;
  int feet_down_at_end = 0;
  const RunResult r = RunScenario(scenario, [&](const TickView& tick) {
    const mjtNum* p = tick.world.data()->xpos + 3 * tick.world.torso_body();
    last_clearance = p[2] - tick.world.robot().body.size.z() / 2;
    feet_down_at_end = 0;
    for (bool on : tick.feet_down) feet_down_at_end += on;
  });
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.metrics.success);
  ASSERT_TRUE(r.metrics.all_feet_contact_time.has_value());
  EXPECT_LT(*r.metrics.all_feet_contact_time, 0.5);
  EXPECT_EQ(feet_down_at_end, r.metrics.leg_count);
  EXPECT_GT(last_clearance, 0.04);  // standing on its legs, not on its belly
  EXPECT_LT(r.metrics.distance, 0.01);
  EXPECT_EQ(r.metrics.rule1_violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, StandsOnFlatGround,
                         ::testing::Values("stand-flat.yaml", "stand-flat-hexapod3.yaml"),
                         [](const auto& info) {
                           return info.param == "stand-flat.yaml" ? "genghis2" : "hexapod3";
                         });

class EveryTerrainType : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTerrainType, BuildsAndRunsFiveSecondsWithoutNaN) {
  Scenario scenario = LoadScenarioFile(ScenarioPath("terrain/" + GetParam() + ".yaml"));
  scenario.duration = 5.0;
  const RunResult r = RunChecked(scenario);
  EXPECT_NEAR(r.metrics.sim_time, 5.0, 1e-9);
  const nlohmann::json json = ToJson(r);
  for (const char* key : {"scenario",
                          "robot",
                          "seed",
                          "sim_time",
                          "success",
                          "goal_time",
                          "fell",
                          "stuck",
                          "distance",
                          "displacement",
                          "mean_speed",
                          "yaw_change_deg",
                          "mean_yaw_rate_deg_s",
                          "steps",
                          "foothold_searches",
                          "foothold_failures",
                          "skips",
                          "rule1_violations",
                          "rule1_commanded_violations",
                          "min_stability_margin",
                          "all_feet_contact_time",
                          "settled_time",
                          "feet_down_at_end",
                          "clearance_at_end",
                          "joint_limit_hits",
                          "direction_inversions",
                          "expectations",
                          "perf"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(std::isfinite(r.metrics.distance));
  EXPECT_TRUE(std::isfinite(r.metrics.yaw_change));
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryTerrainType,
                         ::testing::Values("flat", "step", "box", "hole", "ditch", "wall", "cliff",
                                           "slope", "rough", "stairs", "soft"));

TEST(ScenarioRun, SameScenarioAndSeedGiveTheSameResultBitForBit) {
  Scenario scenario = LoadScenarioFile(ScenarioPath("terrain/rough.yaml"));
  scenario.duration = 2.0;
  scenario.faults = Faults{0.05, 0.01, 0.002};
  nlohmann::json a = ToJson(RunScenario(scenario)), b = ToJson(RunScenario(scenario));
  a.erase("perf");
  b.erase("perf");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(ScenarioRun, ALevelNotBuiltYetIsBadInput) {
  Scenario scenario = LoadScenarioFile(ScenarioPath("stand-flat.yaml"));
  scenario.levels.drive = true;
  EXPECT_THROW(RunScenario(scenario), InputError);
}

}  // namespace
}  // namespace terrapod::sim
