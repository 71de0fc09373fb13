// What a scenario expects of its run: bounds on the measures of its result (the `expect` map of
// a scenario file, docs/scenarios.md; the measures are the result JSON's, docs/results.md).
// The simulator judges them when the run ends (sim/expectations.h), so a scenario carries its
// own pass criteria, as the ctest cases do in code, and `terrapod bench` counts a variant as a
// success only when it meets them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace terrapod {

struct Expectation {
  enum class Bound { kAbove, kBelow, kAtLeast, kAtMost, kEquals };
  // the measure as the file names it: a result field (settled_time), one leg of a per-leg field
  // (foothold_searches.1, legs numbered from 1 as in the paper), or the sum over the legs
  // (skips), or one axis of the displacement (displacement.x)
  std::string measure;
  std::string field;  // the result field alone (foothold_searches)
  int leg = 0;        // 1-based; 0 for the sum over the legs
  int axis = -1;      // displacement: 0 for x, 1 for y
  Bound bound = Bound::kEquals;
  double value = 0.0;  // true and false as 1 and 0; `legs` in the file as the robot's leg count
};

// The result fields an expectation may bound, by kind.
inline constexpr std::string_view kExpectableNumbers[] = {"sim_time",
                                                          "goal_time",
                                                          "distance",
                                                          "mean_speed",
                                                          "yaw_change_deg",
                                                          "mean_yaw_rate_deg_s",
                                                          "rule1_violations",
                                                          "rule1_commanded_violations",
                                                          "min_stability_margin",
                                                          "all_feet_contact_time",
                                                          "settled_time",
                                                          "feet_down_at_end",
                                                          "clearance_at_end",
                                                          "joint_limit_hits",
                                                          "direction_inversions"};
inline constexpr std::string_view kExpectableFlags[] = {"fell", "stuck"};
inline constexpr std::string_view kExpectablePerLeg[] = {"steps", "foothold_searches",
                                                         "foothold_failures", "skips"};

// True for `fell` and `stuck`, bounded as true or false rather than by a number.
bool IsFlag(const Expectation& expectation);
// "above", "below", "at_least", "at_most" or "equals", as in the file.
const char* ToString(Expectation::Bound bound);
// One line: "settled_time below 5".
std::string Describe(const Expectation& expectation);

}  // namespace terrapod
