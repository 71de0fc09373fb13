#include "sim/bench_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <random>
#include <thread>

#include "sim/world.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {

namespace fs = std::filesystem;

std::vector<std::string> FindScenarioFiles(const std::string& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    throw InputError(dir, "", "a folder of scenario files", "no such folder");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path().string());
    }
  }
  if (error) throw InputError(dir, "", "a readable folder", error.message());
  if (files.empty()) throw InputError(dir, "", "a folder of scenario files", "no .yaml file");
  std::sort(files.begin(), files.end());
  return files;
}

void PerturbStart(int k, Scenario& scenario) {
  if (k <= 0) return;
  std::mt19937 rng(static_cast<std::mt19937::result_type>(k));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  scenario.start_x += kStartShift * unit(rng);
  scenario.start_y += kStartShift * unit(rng);
  scenario.start_yaw += kStartTurn * unit(rng);
}

std::vector<BenchCase> PlanBench(const std::string& dir,
                                 const std::vector<ControllerKind>& controllers, int starts) {
  std::vector<BenchCase> cases;
  for (const std::string& file : FindScenarioFiles(dir)) {
    const Scenario scenario = LoadScenarioFile(file);
    const fs::path relative = fs::path(file).lexically_relative(dir);
    BenchCase c;
    c.file = relative.string();
    c.family = relative.has_parent_path() ? relative.begin()->string() : "-";
    c.difficulty = scenario.difficulty.value_or(0);
    const RobotModel robot = LoadRobotFile(scenario.robot_file);
    c.robot = robot.name;
    c.body_length = robot.body.size.x();
    for (int k = 0; k < std::max(1, starts); ++k) {
      c.start = k;
      for (ControllerKind controller : controllers) {
        c.scenario = scenario;
        PerturbStart(k, c.scenario);
        c.scenario.controller = controller;
        MakeScenarioController(robot, c.scenario);  // throws now for what it cannot run
        cases.push_back(c);
      }
    }
  }
  return cases;
}

std::vector<BenchRun> RunBench(const std::vector<BenchCase>& cases, int jobs,
                               const BenchProgress& progress) {
  std::vector<BenchRun> runs(cases.size());
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  std::exception_ptr input_error;  // a scenario this robot cannot run stops the bench
  auto worker = [&] {
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      BenchRun& run = runs[k];
      run.bench_case = cases[k];
      const auto start = std::chrono::steady_clock::now();
      try {
        run.result = RunScenario(cases[k].scenario);
      } catch (const SimError& e) {
        run.error = e.what();
        run.result.scenario = cases[k].scenario.name;
        run.result.robot = cases[k].robot;
        run.result.controller = ToString(cases[k].scenario.controller);
        run.result.seed = cases[k].scenario.seed;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report_mutex);
        if (!input_error) input_error = std::current_exception();
        next = cases.size();
        return;
      }
      run.wall_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard<std::mutex> lock(report_mutex);
      ++done;
      if (progress) progress(done, static_cast<int>(cases.size()), run);
    }
  };
  const int threads = std::clamp(jobs, 1, std::max(1, static_cast<int>(cases.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (input_error) std::rethrow_exception(input_error);
  return runs;
}

}  // namespace terrapod::sim
