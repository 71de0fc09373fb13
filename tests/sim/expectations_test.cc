// Judging a scenario's expectations on a run's measures: each bound, the per-leg and
// displacement selectors, and a measure the run never produced.
#include "sim/expectations.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "sim/result_json.h"
#include "sim/run_metrics.h"

namespace terrapod::sim {
namespace {

Expectation Expect(const std::string& field, Expectation::Bound bound, double value, int leg = 0,
                   int axis = -1) {
  Expectation e;
  e.measure = e.field = field;
  e.bound = bound;
  e.value = value;
  e.leg = leg;
  e.axis = axis;
  return e;
}

RunMetrics ARun() {
  RunMetrics m;
  m.leg_count = 6;
  m.settled_time = 2.5;
  m.feet_down_at_end = 6;
  m.foothold_searches = {0, 2, 1, 0, 0, 0};
  m.displacement = Eigen::Vector2d(0.3, -0.02);
  m.mean_yaw_rate = 0.15;  // rad/s: 8.6 deg/s
  m.fell = false;
  return m;
}

bool Met(const Expectation& e, const RunMetrics& m) { return Judge({e}, m).at(0).met; }

using B = Expectation::Bound;

TEST(Expectations, EachBoundComparesAsItsName) {
  const RunMetrics m = ARun();
  EXPECT_TRUE(Met(Expect("settled_time", B::kBelow, 5), m));
  EXPECT_FALSE(Met(Expect("settled_time", B::kBelow, 2.5), m));
  EXPECT_TRUE(Met(Expect("settled_time", B::kAtMost, 2.5), m));
  EXPECT_TRUE(Met(Expect("settled_time", B::kAbove, 2), m));
  EXPECT_FALSE(Met(Expect("settled_time", B::kAbove, 2.5), m));
  EXPECT_TRUE(Met(Expect("settled_time", B::kAtLeast, 2.5), m));
  EXPECT_TRUE(Met(Expect("feet_down_at_end", B::kEquals, 6), m));
  EXPECT_FALSE(Met(Expect("feet_down_at_end", B::kEquals, 5), m));
  EXPECT_TRUE(Met(Expect("fell", B::kEquals, 0), m));
  EXPECT_FALSE(Met(Expect("stuck", B::kEquals, 1), m));
}

TEST(Expectations, MeasuresAreInTheResultJsonsUnits) {
  const RunMetrics m = ARun();
  EXPECT_NEAR(*Measured(Expect("mean_yaw_rate_deg_s", B::kAbove, 0), m), 8.594, 1e-3);
  EXPECT_TRUE(Met(Expect("mean_yaw_rate_deg_s", B::kAtLeast, 8), m));
}

TEST(Expectations, ALegOrTheSumOverTheLegsAndAnAxisOfTheDisplacement) {
  const RunMetrics m = ARun();
  EXPECT_EQ(*Measured(Expect("foothold_searches", B::kAtLeast, 1, 2), m), 2.0);
  EXPECT_EQ(*Measured(Expect("foothold_searches", B::kAtLeast, 1, 1), m), 0.0);
  EXPECT_EQ(*Measured(Expect("foothold_searches", B::kAtLeast, 1, 0), m), 3.0);
  EXPECT_EQ(*Measured(Expect("displacement", B::kBelow, 0, 0, 0), m), 0.3);
  EXPECT_EQ(*Measured(Expect("displacement", B::kBelow, 0, 0, 1), m), -0.02);
}

TEST(Expectations, AMeasureTheRunNeverProducedIsNotMet) {
  RunMetrics m = ARun();
  m.settled_time.reset();
  const ExpectationVerdict v = Judge({Expect("settled_time", B::kBelow, 100)}, m).at(0);
  EXPECT_FALSE(v.measured);
  EXPECT_FALSE(v.met);
  // no foot down at some tick: the margin is -infinity, below any bound it could be asked above
  m.min_stability_margin = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Met(Expect("min_stability_margin", B::kAbove, -1), m));
  EXPECT_FALSE(Met(Expect("min_stability_margin", B::kBelow, 1), m));
}

// The names a scenario may expect are the result JSON's, and each has a value in a run that
// produced every measure: the loader's list and the judge cannot drift apart.
TEST(Expectations, EveryExpectableNameIsAResultFieldWithAValue) {
  RunResult r;
  r.metrics = ARun();
  r.metrics.goal_time = 20.0;
  r.metrics.min_stability_margin = 0.04;
  r.metrics.all_feet_contact_time = 0.1;
  const nlohmann::json json = ToJson(r);
  std::vector<std::string> names;
  for (std::string_view n : kExpectableNumbers) names.emplace_back(n);
  for (std::string_view n : kExpectableFlags) names.emplace_back(n);
  for (std::string_view n : kExpectablePerLeg) names.emplace_back(n);
  for (const std::string& name : names) {
    EXPECT_TRUE(json.contains(name)) << name;
    EXPECT_TRUE(Measured(Expect(name, B::kEquals, 0), r.metrics).has_value()) << name;
  }
  EXPECT_TRUE(json.contains("displacement"));
}

}  // namespace
}  // namespace terrapod::sim
