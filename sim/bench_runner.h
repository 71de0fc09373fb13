// The benchmark course runner (terrapod bench): every scenario file under a folder, run once per
// controller, on a pool of worker threads. Each run owns its world, sensors and controller, and
// every random draw comes from its scenario's seed, so a run's result does not depend on the
// number of workers or on the order in which they finish.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/scenario_runner.h"
#include "terrapod/io/scenario.h"

namespace terrapod::sim {

// One run of the course: a scenario under one controller.
struct BenchCase {
  std::string file;          // the scenario file, relative to the course folder
  std::string family;        // the first folder under the course folder ("-" at its top)
  int difficulty = 0;        // the scenario's difficulty, 0 when it gives none
  std::string robot;         // the robot's name
  double body_length = 0.0;  // m, of the scenario's robot (speeds in body lengths per second)
  Scenario scenario;         // with `controller` set to the one this case runs
  int start = 0;             // 0: the scenario's own start; k > 0: its k-th perturbed start
};

// The k-th perturbed start (k > 0) moves the robot's start by up to kStartShift in x and y and
// turns it by up to kStartTurn, drawn from a generator seeded with k: the same for every
// scenario and controller, so one start compares both controllers. Long runs over rough ground
// diverge on such small differences; a course run from several starts tells a change of the
// controller from that chaos. k = 0 leaves the scenario as it is.
inline constexpr double kStartShift = 0.01;  // m
inline constexpr double kStartTurn = 0.035;  // rad, about 2 degrees
void PerturbStart(int k, Scenario& scenario);

struct BenchRun {
  BenchCase bench_case;
  RunResult result;
  std::string error;       // a simulation failure (the run counts as failed), empty if none
  double wall_time = 0.0;  // s
};

// The .yaml files under `dir`, at any depth, in lexicographic order of their paths. Throws
// InputError if `dir` is not a folder or holds no scenario.
std::vector<std::string> FindScenarioFiles(const std::string& dir);

// Every scenario under `dir` for each controller, from `starts` starts (the scenario's own,
// then PerturbStart's 1 to starts - 1): all files are loaded and checked, and each controller
// is built once for its scenario (InputError), before anything runs. Cases are ordered by
// file, then start, then controller.
std::vector<BenchCase> PlanBench(const std::string& dir,
                                 const std::vector<ControllerKind>& controllers, int starts = 1);

// Called as each run ends, by the worker that ran it, under a lock (one call at a time).
using BenchProgress = std::function<void(int done, int total, const BenchRun& run)>;

// Runs every case on `jobs` worker threads (the calling thread is one); results in the order of
// `cases`. A simulation failure is recorded in its run; any other exception (such as an
// InputError for levels the controller does not have) stops the bench and is rethrown.
std::vector<BenchRun> RunBench(const std::vector<BenchCase>& cases, int jobs,
                               const BenchProgress& progress = {});

}  // namespace terrapod::sim
