#include "sim/expectations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/run_metrics.h"

namespace terrapod::sim {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::optional<double> PerLeg(const std::array<int, kMaxLegs>& counts, int leg, int leg_count) {
  if (leg > 0) return counts[leg - 1];
  int sum = 0;
  for (int i = 0; i < leg_count; ++i) sum += counts[i];
  return sum;
}

}  // namespace

std::optional<double> Measured(const Expectation& e, const RunMetrics& m) {
  const std::string& f = e.field;
  if (f == "fell") return m.fell ? 1.0 : 0.0;
  if (f == "stuck") return m.stuck ? 1.0 : 0.0;
  if (f == "displacement") return m.displacement[e.axis == 1 ? 1 : 0];
  if (f == "steps") return PerLeg(m.steps, e.leg, m.leg_count);
  if (f == "foothold_searches") return PerLeg(m.foothold_searches, e.leg, m.leg_count);
  if (f == "foothold_failures") return PerLeg(m.foothold_failures, e.leg, m.leg_count);
  if (f == "skips") return PerLeg(m.skips, e.leg, m.leg_count);
  if (f == "sim_time") return m.sim_time;
  if (f == "goal_time") return m.goal_time;
  if (f == "distance") return m.distance;
  if (f == "mean_speed") return m.mean_speed;
  if (f == "yaw_change_deg") return m.yaw_change * kDegPerRad;
  if (f == "mean_yaw_rate_deg_s") return m.mean_yaw_rate * kDegPerRad;
  if (f == "rule1_violations") return m.rule1_violations;
  if (f == "rule1_commanded_violations") return m.rule1_commanded_violations;
  if (f == "min_stability_margin") return m.min_stability_margin;
  if (f == "all_feet_contact_time") return m.all_feet_contact_time;
  if (f == "settled_time") return m.settled_time;
  if (f == "feet_down_at_end") return m.feet_down_at_end;
  if (f == "clearance_at_end") return m.clearance_at_end;
  if (f == "joint_limit_hits") return m.joint_limit_hits;
  if (f == "direction_inversions") return m.direction_inversions;
  return std::nullopt;  // the scenario loader lets no other name through
}

bool AllMet(const std::vector<ExpectationVerdict>& verdicts) {
  return std::all_of(verdicts.begin(), verdicts.end(),
                     [](const ExpectationVerdict& v) { return v.met; });
}

std::vector<ExpectationVerdict> Judge(const std::vector<Expectation>& expectations,
                                      const RunMetrics& metrics) {
  std::vector<ExpectationVerdict> verdicts;
  for (const Expectation& e : expectations) {
    ExpectationVerdict v{e, Measured(e, metrics), false};
    if (v.measured && std::isfinite(*v.measured)) {
      const double x = *v.measured;
      switch (e.bound) {
        case Expectation::Bound::kAbove:
          v.met = x > e.value;
          break;
        case Expectation::Bound::kBelow:
          v.met = x < e.value;
          break;
        case Expectation::Bound::kAtLeast:
          v.met = x >= e.value;
          break;
        case Expectation::Bound::kAtMost:
          v.met = x <= e.value;
          break;
        case Expectation::Bound::kEquals:
          v.met = std::abs(x - e.value) <= 1e-9 * std::max(1.0, std::abs(e.value));
          break;
      }
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

}  // namespace terrapod::sim
