// What terrapod bench reports from the runs of a course: a summary per terrain family and
// controller (success rate, mean speed on success, falls, stuck, unmet expectations, timeouts,
// least and median stability margin, runs without a Rule 1 tick), the table of it, results.json
// and results.csv, and an SVG chart of the success rate by difficulty with one line per
// controller. Pure functions of the runs: the same runs give the same text, byte for byte (wall
// times appear only in the JSON's timing fields).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/bench_runner.h"

namespace terrapod::sim {

struct BenchSummary {
  std::string family;  // "all" for the whole course
  std::string controller;
  int runs = 0;
  int successes = 0;  // goal reached without falling, every expectation met
  int falls = 0;
  int stuck = 0;                        // no progress toward the goal for kStuckTime
  int unmet = 0;                        // up to the end, but some expectation not met
  int timeouts = 0;                     // none of these: the duration ran out first
  int errors = 0;                       // the simulation failed
  std::optional<double> mean_speed;     // m/s, over the successful runs
  std::optional<double> mean_speed_bl;  // body lengths per second, over the successful runs
  std::optional<double> least_margin;   // m, the least stability margin of any successful run
  // m, the median over the successful runs of each run's least margin: one bad tick in one
  // run (-infinity when no foot touched) decides least_margin, not this
  std::optional<double> median_margin;
  // runs, whatever their outcome, with no Rule 1 tick by the ground truth (rule1_violations 0)
  int rule1_clean = 0;
  double success_rate() const { return runs > 0 ? static_cast<double>(successes) / runs : 0.0; }
};

// One summary per family (in name order) and controller (in the order they first appear),
// then one per controller for the whole course (family "all").
std::vector<BenchSummary> Summarize(const std::vector<BenchRun>& runs);

// The summaries as a fixed-width text table.
std::string SummaryTable(const std::vector<BenchSummary>& summaries);

// One row per run, in the runs' order; no timing, so it is the same for any job count.
std::string RunsCsv(const std::vector<BenchRun>& runs);

// Every run's full result (docs/results.md) with its family and difficulty, and the summaries.
nlohmann::json BenchJson(const std::vector<BenchRun>& runs,
                         const std::vector<BenchSummary>& summaries);

// Success rate (%) against difficulty (1 to 5), one line per controller, over every family.
std::string SuccessByDifficultySvg(const std::vector<BenchRun>& runs);

}  // namespace terrapod::sim
