// `terrapod run [SCENARIO]`: run a scenario in the simulator and report what happened.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scenario_path.h"
#include "sim/bench_runner.h"
#include "sim/result_json.h"
#include "sim/scenario_runner.h"
#include "sim/tick_log.h"
#include "subcommands.h"
#include "terrapod/io/gait_diagram.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::cli {
namespace {

std::string FormatNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

struct RunOptions {
  std::string scenario = kDefaultScenario;
  std::string json;
  std::string log;
  std::string gait_svg;
  int start = 0;  // a bench start (sim::PerturbStart); 0: the scenario's own
  bool quiet = false;
  bool check = false;
};

void PrintSummary(const sim::RunResult& r) {
  const sim::RunMetrics& m = r.metrics;
  const bool unmet = !sim::AllMet(m.expectations);
  const char* outcome = m.fell      ? "FELL"
                        : m.stuck   ? "STUCK"
                        : m.success ? "success"
                        : unmet     ? "EXPECTATIONS NOT MET"
                                    : "goal not reached";
  std::printf("%s (%s, seed %llu): %s after %.1f s simulated\n", r.scenario.c_str(),
              r.robot.c_str(), static_cast<unsigned long long>(r.seed), outcome, m.sim_time);
  std::printf(
      "  moved %.3f m (displacement %+.3f, %+.3f m), mean speed %.2f cm/s, turned %.1f deg\n",
      m.distance, m.displacement.x(), m.displacement.y(), m.mean_speed * 100,
      m.yaw_change * 180 / M_PI);
  // a robot that walks off at once may never have every foot down, yet its margin is measured
  // once the release is over (run_metrics.h)
  if (m.all_feet_contact_time) {
    std::printf("  all feet on the ground at %.2f s", *m.all_feet_contact_time);
  } else {
    std::printf("  the feet never were all on the ground together");
  }
  if (m.min_stability_margin) {
    std::printf("; least stability margin %.1f mm\n", *m.min_stability_margin * 1000);
  } else {
    std::printf("; no stability margin measured\n");
  }
  std::printf("  Rule 1 violations %d ticks (commanded: %d), joint-limit hits %d ticks\n",
              m.rule1_violations, m.rule1_commanded_violations, m.joint_limit_hits);
  for (const sim::ExpectationVerdict& v : m.expectations) {
    const bool flag = IsFlag(v.expectation);
    const std::string measured = !v.measured || !std::isfinite(*v.measured) ? "none"
                                 : flag ? (*v.measured != 0.0 ? "true" : "false")
                                        : FormatNumber(*v.measured);
    std::printf("  expected %s: %s, %s\n", Describe(v.expectation).c_str(), measured.c_str(),
                v.met ? "met" : "NOT MET");
  }
  std::printf("  speed: %.0fx real time; controller %.2f us, physics step %.1f us (medians)\n",
              r.perf.realtime_factor, r.perf.controller_step_us_median,
              r.perf.physics_step_us_median);
}

void Run(const RunOptions& o) {
  Scenario scenario = LoadScenarioFile(ResolveScenarioPath(o.scenario));
  sim::PerturbStart(o.start, scenario);
  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  std::unique_ptr<sim::TickLog> log;
  if (!o.log.empty())
    log = std::make_unique<sim::TickLog>(o.log, LoadRobotFile(scenario.robot_file));
  double next_progress = 0.0;
  GaitLog gait;  // collected only when a diagram is asked for
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  if (!o.gait_svg.empty()) {
    for (int k = 0; k < robot.leg_count; ++k) gait.ring.push_back(robot.neighbour_ring[k] + 1);
    gait.phase.resize(robot.leg_count);
    gait.contact.resize(robot.leg_count);
    gait.has_contact = true;
  }
  const sim::RunResult result = sim::RunScenario(scenario, [&](const sim::TickView& tick) {
    if (log) log->Write(tick);
    if (!o.gait_svg.empty()) {
      gait.time.push_back(tick.t);
      const std::array<bool, kMaxLegs>& on = tick.feet_down;
      for (int i = 0; i < robot.leg_count; ++i) {
        gait.phase[i].push_back(ToString(tick.state.phase[i]));
        gait.contact[i].push_back(on[i]);
      }
    }
    if (progress && tick.t >= next_progress) {
      const sim::RunMetrics& m = tick.metrics;
      std::fprintf(stderr, "\r  t %6.1f / %.0f s   distance %6.3f m   speed %5.2f cm/s ", tick.t,
                   scenario.duration, m.distance,
                   tick.t > 0 ? m.displacement.norm() / tick.t * 100 : 0.0);
      next_progress = tick.t + 0.5;
    }
  });
  if (progress) std::fprintf(stderr, "\r%78s\r", "");
  if (!o.json.empty()) sim::WriteJson(sim::ToJson(result), o.json);
  if (!o.gait_svg.empty() && !gait.time.empty()) {
    WriteTextFile(o.gait_svg, GaitDiagramSvg(gait, "Gait diagram: " + scenario.name));
  }
  if (!o.quiet) PrintSummary(result);
  if (o.check && !result.metrics.success) throw ExitWith{3};
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a scenario in the simulator and report the result");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("scenario", o->scenario,
                  "A scenario file, or the name of one in scenarios/ (e.g. stand-flat)")
      ->capture_default_str();
  cmd->add_option("--json", o->json, "Write the result as JSON to this file (default: none)");
  cmd->add_option("--log", o->log, "Write a CSV row per control tick to this file (default: none)");
  cmd->add_option("--gait-svg", o->gait_svg,
                  "Draw the gait diagram of the run to this SVG file (default: none)");
  cmd->add_option("--start", o->start,
                  "Start as terrapod bench's start K does (--starts N runs 0 to N-1): moved by up "
                  "to 1 cm and turned by up to 2 degrees, so a bench run can be rerun with a log "
                  "(default: 0, the scenario's own start)")
      ->check(CLI::Range(0, 100));
  cmd->add_flag("--quiet", o->quiet, "Print nothing but errors (default: off)");
  cmd->add_flag("--check", o->check,
                "Exit with status 3 unless the run is a success: the goal reached (without one, "
                "not fallen) and every expectation of the scenario met (default: off)");
  cmd->callback([o] { Run(*o); });
}

}  // namespace terrapod::cli
