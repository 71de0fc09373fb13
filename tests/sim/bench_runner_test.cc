// What the bench plans from a course folder: every file, for every controller, with its family
// (first folder) and difficulty; bad folders are bad input.
#include "sim/bench_runner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "terrapod/io/input_error.h"

namespace terrapod::sim {
namespace {

const std::string kMiniCourse = std::string(TERRAPOD_SOURCE_DIR) + "/tests/cli/mini-course";

TEST(BenchRunner, PlansEveryFileForEveryControllerWithItsFamilyAndDifficulty) {
  const std::vector<BenchCase> cases =
      PlanBench(kMiniCourse, {ControllerKind::kTerrapod, ControllerKind::kFixedTripod});
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].file, "flat/flat-genghis2.yaml");
  EXPECT_EQ(cases[0].scenario.controller, ControllerKind::kTerrapod);
  EXPECT_EQ(cases[1].file, "flat/flat-genghis2.yaml");
  EXPECT_EQ(cases[1].scenario.controller, ControllerKind::kFixedTripod);
  EXPECT_EQ(cases[0].family, "flat");
  EXPECT_EQ(cases[0].difficulty, 1);
  EXPECT_EQ(cases[0].robot, "genghis2");
  EXPECT_DOUBLE_EQ(cases[0].body_length, 0.40);
  EXPECT_EQ(cases[4].file, "steps/step-up-hexapod3.yaml");
  EXPECT_EQ(cases[4].family, "steps");
  EXPECT_EQ(cases[4].difficulty, 2);
  EXPECT_DOUBLE_EQ(cases[4].body_length, 0.24);
  // one controller only
  EXPECT_EQ(PlanBench(kMiniCourse, {ControllerKind::kFixedTripod}).size(), 3u);
}

// Several starts: the scenario's own first, then perturbed ones, each the same for both
// controllers and within the stated bounds, and different from one another.
TEST(BenchRunner, PlansEachScenarioFromSeveralStartsTheSameForEveryController) {
  const std::vector<BenchCase> one = PlanBench(kMiniCourse, {ControllerKind::kTerrapod});
  const std::vector<BenchCase> cases =
      PlanBench(kMiniCourse, {ControllerKind::kTerrapod, ControllerKind::kFixedTripod}, 3);
  ASSERT_EQ(cases.size(), 18u);
  for (int k = 0; k < 3; ++k) {
    const BenchCase& terrapod = cases[2 * k];
    const BenchCase& tripod = cases[2 * k + 1];
    EXPECT_EQ(terrapod.file, "flat/flat-genghis2.yaml");
    EXPECT_EQ(terrapod.start, k);
    EXPECT_EQ(tripod.start, k);
    EXPECT_EQ(tripod.scenario.controller, ControllerKind::kFixedTripod);
    EXPECT_EQ(terrapod.scenario.start_x, tripod.scenario.start_x);
    EXPECT_EQ(terrapod.scenario.start_yaw, tripod.scenario.start_yaw);
    const Scenario& own = one[0].scenario;
    EXPECT_LE(std::abs(terrapod.scenario.start_x - own.start_x), kStartShift);
    EXPECT_LE(std::abs(terrapod.scenario.start_y - own.start_y), kStartShift);
    EXPECT_LE(std::abs(terrapod.scenario.start_yaw - own.start_yaw), kStartTurn);
    if (k == 0) {
      EXPECT_EQ(terrapod.scenario.start_x, own.start_x);
      EXPECT_EQ(terrapod.scenario.start_yaw, own.start_yaw);
    } else {
      EXPECT_NE(terrapod.scenario.start_x, own.start_x);
    }
  }
  EXPECT_NE(cases[2].scenario.start_x, cases[4].scenario.start_x);
}

TEST(BenchRunner, AMissingOrEmptyFolderIsBadInput) {
  EXPECT_THROW(FindScenarioFiles("/no/such/course"), InputError);
  EXPECT_THROW(FindScenarioFiles(std::string(TERRAPOD_SOURCE_DIR) + "/docs"), InputError);
}

}  // namespace
}  // namespace terrapod::sim
