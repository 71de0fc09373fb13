#include "sim/result_json.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "terrapod/io/input_error.h"

namespace terrapod::sim {
namespace {

nlohmann::json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json ToJson(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  nlohmann::json steps = nlohmann::json::array();
  nlohmann::json failures = nlohmann::json::array(), skips = nlohmann::json::array();
  nlohmann::json searches = nlohmann::json::array();
  for (int i = 0; i < m.leg_count; ++i) {
    steps.push_back(m.steps[i]);
    searches.push_back(m.foothold_searches[i]);
    failures.push_back(m.foothold_failures[i]);
    skips.push_back(m.skips[i]);
  }
  nlohmann::json expectations = nlohmann::json::array();
  for (const ExpectationVerdict& v : m.expectations) {
    const bool finite = v.measured && std::isfinite(*v.measured);
    expectations.push_back({{"measure", v.expectation.measure},
                            {"bound", ToString(v.expectation.bound)},
                            {"value", v.expectation.value},
                            {"measured", finite ? nlohmann::json(*v.measured) : nullptr},
                            {"met", v.met}});
  }
  // a margin of -infinity (no foot down) is not JSON: say null
  const nlohmann::json margin = m.min_stability_margin && std::isfinite(*m.min_stability_margin)
                                    ? nlohmann::json(*m.min_stability_margin)
                                    : nlohmann::json(nullptr);
  return {
      {"scenario", r.scenario},
      {"robot", r.robot},
      {"controller", r.controller},
      {"seed", r.seed},
      {"sim_time", m.sim_time},
      {"success", m.success},
      {"goal_time", OrNull(m.goal_time)},
      {"fell", m.fell},
      {"stuck", m.stuck},
      {"distance", m.distance},
      {"displacement", {m.displacement.x(), m.displacement.y()}},
      {"mean_speed", m.mean_speed},
      {"yaw_change_deg", m.yaw_change * 180.0 / M_PI},
      {"mean_yaw_rate_deg_s", m.mean_yaw_rate * 180.0 / M_PI},
      {"steps", steps},
      {"foothold_searches", searches},
      {"foothold_failures", failures},
      {"skips", skips},
      {"rule1_violations", m.rule1_violations},
      {"rule1_commanded_violations", m.rule1_commanded_violations},
      {"min_stability_margin", margin},
      {"all_feet_contact_time", OrNull(m.all_feet_contact_time)},
      {"settled_time", OrNull(m.settled_time)},
      {"feet_down_at_end", m.feet_down_at_end},
      {"clearance_at_end", m.clearance_at_end},
      {"joint_limit_hits", m.joint_limit_hits},
      {"direction_inversions", m.direction_inversions},
      {"expectations", expectations},
      {"perf",
       {{"controller_step_us_median", r.perf.controller_step_us_median},
        {"physics_step_us_median", r.perf.physics_step_us_median},
        {"realtime_factor", r.perf.realtime_factor}}},
  };
}

void WriteJson(const nlohmann::json& json, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the result: " + std::strerror(errno));
  out << json.dump(2) << "\n";
  if (!out) throw InputError(path + ": cannot write the result: " + std::strerror(errno));
}

}  // namespace terrapod::sim
