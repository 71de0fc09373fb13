// The bench report from made-up runs: what each summary counts, and what the files hold.
#include "sim/bench_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace terrapod::sim {
namespace {

enum class Outcome { kSuccess, kFell, kStuck, kTimeout, kError };

BenchRun MakeRun(const std::string& family, int difficulty, const std::string& controller,
                 Outcome outcome, double speed = 0.0, double margin = 0.0) {
  BenchRun run;
  run.bench_case.file = family + "/x.yaml";
  run.bench_case.family = family;
  run.bench_case.difficulty = difficulty;
  run.bench_case.robot = "genghis2";
  run.bench_case.body_length = 0.4;
  run.result.scenario = "x";
  run.result.robot = "genghis2";
  run.result.controller = controller;
  RunMetrics& m = run.result.metrics;
  m.success = outcome == Outcome::kSuccess;
  m.fell = outcome == Outcome::kFell;
  m.stuck = outcome == Outcome::kStuck;
  if (outcome == Outcome::kError) run.error = "MuJoCo: unstable";
  m.mean_speed = speed;
  m.min_stability_margin = margin;
  if (m.success) m.goal_time = 10.0;
  m.rule1_violations = outcome == Outcome::kSuccess ? 0 : 3;
  return run;
}

std::vector<BenchRun> Runs() {
  return {MakeRun("flat", 1, "terrapod", Outcome::kSuccess, 0.02, 0.03),
          MakeRun("flat", 1, "fixed-tripod", Outcome::kSuccess, 0.10, 0.01),
          MakeRun("steps", 2, "terrapod", Outcome::kSuccess, 0.01, 0.02),
          MakeRun("steps", 2, "fixed-tripod", Outcome::kFell, 0.0, -0.05),
          MakeRun("steps", 4, "terrapod", Outcome::kStuck),
          MakeRun("steps", 4, "fixed-tripod", Outcome::kTimeout),
          MakeRun("steps", 4, "terrapod", Outcome::kError),
          MakeRun("steps", 4, "fixed-tripod", Outcome::kSuccess, 0.05, 0.015)};
}

const BenchSummary& Find(const std::vector<BenchSummary>& all, const std::string& family,
                         const std::string& controller) {
  for (const BenchSummary& s : all) {
    if (s.family == family && s.controller == controller) return s;
  }
  throw std::runtime_error("no summary for " + family + " " + controller);
}

TEST(BenchReport, SummariesCountEachOutcomeOnceAndAverageSuccessesOnly) {
  const std::vector<BenchSummary> all = Summarize(Runs());
  ASSERT_EQ(all.size(), 6u);  // flat, steps, all x 2 controllers
  EXPECT_EQ(all[0].family, "flat");
  EXPECT_EQ(all[0].controller, "terrapod");
  EXPECT_EQ(all.back().family, "all");

  const BenchSummary& t = Find(all, "steps", "terrapod");
  EXPECT_EQ(t.runs, 3);
  EXPECT_EQ(t.successes, 1);
  EXPECT_EQ(t.stuck, 1);
  EXPECT_EQ(t.errors, 1);
  EXPECT_NEAR(t.success_rate(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(*t.mean_speed, 0.01, 1e-12);

  const BenchSummary& f = Find(all, "steps", "fixed-tripod");
  EXPECT_EQ(f.falls, 1);
  EXPECT_EQ(f.timeouts, 1);
  EXPECT_EQ(f.successes, 1);
  EXPECT_NEAR(*f.mean_speed, 0.05, 1e-12);
  EXPECT_NEAR(*f.mean_speed_bl, 0.125, 1e-12);
  EXPECT_NEAR(*f.least_margin, 0.015, 1e-12);  // the fall's negative margin is not a success

  const BenchSummary& a = Find(all, "all", "fixed-tripod");
  EXPECT_EQ(a.runs, 4);
  EXPECT_EQ(a.successes, 2);
  EXPECT_NEAR(*a.mean_speed, 0.075, 1e-12);
  EXPECT_NEAR(*a.least_margin, 0.01, 1e-12);
  EXPECT_NEAR(*a.median_margin, 0.0125, 1e-12);  // of 0.01 and 0.015
  EXPECT_NEAR(*t.median_margin, 0.02, 1e-12);
  // the successes here have no Rule 1 tick, the other outcomes 3; an error has no metrics
  EXPECT_EQ(t.rule1_clean, 1);
  EXPECT_EQ(a.rule1_clean, 2);
  EXPECT_EQ(Find(all, "all", "terrapod").rule1_clean, 2);
}

TEST(BenchReport, AFamilyWithoutSuccessHasNoSpeed) {
  const std::vector<BenchSummary> all =
      Summarize({MakeRun("holes", 3, "terrapod", Outcome::kFell)});
  EXPECT_FALSE(all[0].mean_speed);
  EXPECT_FALSE(all[0].least_margin);
  EXPECT_FALSE(all[0].median_margin);
  EXPECT_NE(SummaryTable(all).find("holes"), std::string::npos);
  EXPECT_NE(SummaryTable(all).find("no R1"), std::string::npos);
}

TEST(BenchReport, ARunThatMissesAnExpectationIsUnmetNotATimeout) {
  BenchRun run = MakeRun("holes", 3, "terrapod", Outcome::kTimeout);
  Expectation settled;
  settled.measure = settled.field = "settled_time";
  settled.bound = Expectation::Bound::kBelow;
  settled.value = 5.0;
  run.result.metrics.expectations.push_back({settled, 9.0, false});
  const BenchSummary s = Summarize({run})[0];
  EXPECT_EQ(s.unmet, 1);
  EXPECT_EQ(s.timeouts, 0);
  EXPECT_NE(RunsCsv({run}).find(",terrapod,0,unmet,"), std::string::npos) << RunsCsv({run});
  EXPECT_NE(SummaryTable({s}).find("unmet"), std::string::npos);
}

TEST(BenchReport, TheTableWidensItsFamilyColumnForALongFolderName) {
  const std::string table = SummaryTable(
      Summarize({MakeRun("hole-8cm-moved-genghis2", 0, "terrapod", Outcome::kSuccess)}));
  std::istringstream in(table);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.find("controller"), row.find("terrapod")) << table;
  EXPECT_EQ(header.size(), row.size()) << table;
}

TEST(BenchReport, TheCsvHasOneRowPerRunWithItsOutcome) {
  const std::string csv = RunsCsv(Runs());
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0].rfind("file,family,difficulty,robot,controller", 0), 0u);
  EXPECT_NE(lines[4].find(",fixed-tripod,0,fell,"), std::string::npos) << lines[4];
  EXPECT_NE(lines[7].find(",terrapod,0,error,"), std::string::npos) << lines[7];
}

// A driving run's outcome without results.json: how far it turned, and its legs' foothold
// searches, failures and skips summed.
TEST(BenchReport, TheCsvHasTheTurnAndTheFootholdCountsOfEachRun) {
  BenchRun run = MakeRun("driving", 1, "terrapod", Outcome::kSuccess);
  RunMetrics& m = run.result.metrics;
  m.leg_count = 6;
  m.yaw_change = -M_PI / 2;
  m.foothold_searches = {2, 1, 0, 0, 0, 4};
  m.foothold_failures = {1, 0, 0, 0, 0, 2};
  m.skips = {0, 3, 0, 0, 0, 0};
  m.foothold_failures[6] = 9;  // past the robot's legs: not counted
  std::istringstream in(RunsCsv({run}));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_NE(header.find(",yaw_change_deg,foothold_searches,foothold_failures,skips,start"),
            std::string::npos)
      << header;
  EXPECT_NE(row.find(",-90.0,7,3,3,0"), std::string::npos) << row;
}

TEST(BenchReport, TheJsonHoldsEveryRunAndSummary) {
  const std::vector<BenchRun> runs = Runs();
  const nlohmann::json j = BenchJson(runs, Summarize(runs));
  ASSERT_EQ(j["runs"].size(), runs.size());
  EXPECT_EQ(j["runs"][3]["outcome"], "fell");
  EXPECT_EQ(j["runs"][3]["family"], "steps");
  EXPECT_EQ(j["summary"].size(), 6u);
  EXPECT_EQ(j["summary"][0]["success_rate"], 1.0);
  EXPECT_EQ(j["summary"][0]["runs_without_rule1_violations"], 1);
}

TEST(BenchReport, TheChartHasALinePerControllerAndAPointPerDifficultyRun) {
  const std::string svg = SuccessByDifficultySvg(Runs());
  auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<polyline"), 2);
  EXPECT_EQ(count("<circle"), 6);  // difficulties 1, 2 and 4 for each controller
  EXPECT_NE(svg.find("terrapod, difficulty 4: 0 of 2"), std::string::npos);
  EXPECT_NE(svg.find("fixed-tripod, difficulty 4: 1 of 2"), std::string::npos);
}

}  // namespace
}  // namespace terrapod::sim
