// `terrapod bench [DIR]`: run a course of scenarios for each controller, in parallel, and report
// success, speed, falls and margins per terrain family (sim/bench_report.h).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim/bench_report.h"
#include "sim/bench_runner.h"
#include "sim/result_json.h"
#include "subcommands.h"
#include "terrapod/baseline/fixed_tripod.h"
#include "terrapod/io/gait_diagram.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"

namespace terrapod::cli {
namespace {

struct BenchOptions {
  std::string dir = std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/course";
  std::vector<std::string> controllers;
  int jobs = 0;
  int starts = 1;
  std::string out = "out/bench";
  bool quiet = false;
};

std::vector<ControllerKind> Controllers(const std::vector<std::string>& names) {
  std::vector<ControllerKind> kinds;
  for (const std::string& name : names) {
    const std::optional<ControllerKind> kind = ControllerKindNamed(name);
    if (!kind) throw InputError("--controller", "", "terrapod or fixed-tripod", name);
    if (std::find(kinds.begin(), kinds.end(), *kind) == kinds.end()) kinds.push_back(*kind);
  }
  if (kinds.empty()) kinds.assign(std::begin(kControllerKinds), std::end(kControllerKinds));
  return kinds;
}

void ShowProgress(int done, int total, const sim::BenchRun& run, bool tty, double elapsed) {
  if (tty) {
    constexpr int kBar = 30;
    const int filled = kBar * done / total;
    std::fprintf(stderr, "\r[%s%s] %d/%d  %.0f s  %-40.40s", std::string(filled, '#').c_str(),
                 std::string(kBar - filled, '.').c_str(), done, total, elapsed,
                 (run.result.scenario + " " + run.result.controller).c_str());
    if (done == total) std::fprintf(stderr, "\n");
  } else if (done == total || done % std::max(1, total / 20) == 0) {
    std::fprintf(stderr, "bench: %d/%d runs done, %.0f s\n", done, total, elapsed);
  }
}

// each robot's kinematic limit (eq. 8) beside the baseline's tuned gait
void PrintLimits(const std::vector<sim::BenchCase>& cases) {
  std::map<std::string, std::string> robots;  // name -> file
  for (const sim::BenchCase& c : cases) robots.emplace(c.robot, c.scenario.robot_file);
  for (const auto& [name, file] : robots) {
    const RobotModel robot = LoadRobotFile(file);
    const TripodGait gait = TunedTripodGait(robot, FixedTripodConfig{});
    const TripodLimit limit = ComputeTripodLimit(robot, kLimitDuty, gait.step_height);
    const double bl = robot.body.size.x();
    const double tuned = gait.stroke / (gait.duty * gait.period);
    std::printf(
        "%s: kinematic limit (eq. 8, beta %.2f, step %.1f cm): S %.1f cm (reach %.1f), T %.3f s, "
        "V %.1f cm/s = %.2f BL/s; fixed tripod: beta %.2f, S %.1f cm, T %.3f s, V %.1f cm/s = "
        "%.2f BL/s\n",
        name.c_str(), kLimitDuty, gait.step_height * 100, limit.stroke * 100,
        limit.max_stroke * 100, limit.period, limit.speed * 100, limit.speed / bl, gait.duty,
        gait.stroke * 100, gait.period, tuned * 100, tuned / bl);
  }
}

void Bench(const BenchOptions& o) {
  const std::vector<ControllerKind> kinds = Controllers(o.controllers);
  const std::vector<sim::BenchCase> cases = sim::PlanBench(o.dir, kinds, o.starts);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::error_code error;
  std::filesystem::create_directories(o.out, error);
  if (!std::filesystem::is_directory(o.out, error)) {
    throw InputError(o.out, "", "a folder the results can be written to", "cannot create it");
  }
  const bool tty = !o.quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (!o.quiet) std::fprintf(stderr, "bench: %zu runs on %d jobs\n", cases.size(), jobs);
  const std::vector<sim::BenchRun> runs =
      sim::RunBench(cases, jobs, [&](int done, int total, const sim::BenchRun& run) {
        if (!o.quiet) ShowProgress(done, total, run, tty, seconds());
      });
  const double wall = seconds();

  const std::vector<sim::BenchSummary> summaries = sim::Summarize(runs);
  nlohmann::json json = sim::BenchJson(runs, summaries);
  json["course"] = o.dir;
  json["jobs"] = jobs;
  json["wall_time_s"] = wall;
  double simulated = 0.0;
  for (const sim::BenchRun& run : runs) simulated += run.result.metrics.sim_time;
  json["simulated_time_s"] = simulated;
  const std::string out = o.out + "/";
  sim::WriteJson(json, out + "results.json");
  WriteTextFile(out + "results.csv", sim::RunsCsv(runs));
  WriteTextFile(out + "success-by-difficulty.svg", sim::SuccessByDifficultySvg(runs));
  if (o.quiet) return;
  std::printf("%s", sim::SummaryTable(summaries).c_str());
  PrintLimits(cases);
  std::printf("%zu runs, %.0f s simulated in %.1f s wall on %d jobs; results in %s\n", runs.size(),
              simulated, wall, jobs, o.out.c_str());
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Run a course of scenarios for each controller and compare them per terrain family");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("dir", o->dir, "A folder of scenario files, searched at any depth")
      ->capture_default_str();
  cmd->add_option("--controller", o->controllers,
                  "terrapod or fixed-tripod; repeat for both (the default)");
  cmd->add_option("--jobs,-j", o->jobs, "Runs in parallel (default: the machine's cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--starts", o->starts,
                  "Run each scenario from this many starts: its own, then ones moved by up to 1 cm "
                  "and turned by up to 2 degrees (the same for every scenario and controller)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for results.json, results.csv and the SVG chart")
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "Print nothing but errors");
  cmd->callback([o] { Bench(*o); });
}

}  // namespace terrapod::cli
