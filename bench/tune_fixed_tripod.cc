// How the baseline fixed tripod was tuned (docs/baseline.md): on flat ground, a sweep of the
// stroke (a fraction of the robot's fastest stroke, eq. 8), the period (a factor on the least
// period its servos allow at that stroke) and the duty factor, for each shipped hexapod. Prints
// one row per gait: the speed eq. 8 promises, the speed measured over 2.5 m (or the duration),
// and whether it fell.
// usage: tune_fixed_tripod [JOBS] [DURATION_S]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/bench_runner.h"
#include "terrapod/baseline/fixed_tripod.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/io/scenario_file.h"

using namespace terrapod;

int main(int argc, char** argv) {
  const int jobs = argc > 1 ? std::atoi(argv[1]) : 2;
  const std::string duration = argc > 2 ? argv[2] : "20";
  struct Gait {
    std::string robot;
    double fraction, factor, duty, stroke, period, body_length;
  };
  std::vector<Gait> gaits;
  std::vector<sim::BenchCase> cases;
  for (const std::string robot_name : {"genghis2", "hexapod3"}) {
    const RobotModel robot = LoadRobotFile(ResolveRobotPath(robot_name));
    for (double duty : {0.5, 0.6}) {
      const double h = TunedTripodGait(robot, FixedTripodConfig{}).step_height;
      const TripodLimit limit = ComputeTripodLimit(robot, duty, h);
      for (double fraction : {0.5, 0.7, 0.85, 1.0}) {
        const double stroke = fraction * limit.stroke;
        const double fastest = MinPeriod(robot, TripodStep{stroke, h, duty});
        for (double factor : {1.0, 1.25, 1.5, 2.0, 3.0}) {
          const double period = factor * fastest;
          const std::string yaml =
              "name: tune\nrobot: " + robot_name + "\nduration: " + duration +
              "\ncontroller: fixed-tripod\nfixed_tripod: {stroke: " + std::to_string(stroke) +
              ", period: " + std::to_string(period) + ", duty: " + std::to_string(duty) +
              "}\ncommands:\n  - {t: 0, speed: 1, turn: 0}\ngoal: {x: 2.5}\n";
          sim::BenchCase c;
          c.scenario = ParseScenarioYaml(yaml, "tune.yaml", "");
          c.robot = robot_name;
          c.body_length = robot.body.size.x();
          cases.push_back(c);
          gaits.push_back({robot_name, fraction, factor, duty, stroke, period, c.body_length});
        }
      }
    }
  }
  const std::vector<sim::BenchRun> runs = sim::RunBench(cases, jobs);
  std::printf("%-9s %5s %5s %6s %7s %7s %9s %9s %7s %5s %9s %8s\n", "robot", "duty", "S/S*",
              "T/Tmin", "S cm", "T s", "eq8 cm/s", "meas cm/s", "BL/s", "fell", "margin mm",
              "drift %");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Gait& g = gaits[k];
    const sim::RunMetrics& m = runs[k].result.metrics;
    const double margin = m.min_stability_margin.value_or(0.0);
    std::printf(
        "%-9s %5.2f %5.2f %6.2f %7.2f %7.3f %9.1f %9.1f %7.2f %5s %9.1f %8.1f\n", g.robot.c_str(),
        g.duty, g.fraction, g.factor, g.stroke * 100, g.period,
        g.stroke / (g.duty * g.period) * 100, m.mean_speed * 100, m.mean_speed / g.body_length,
        m.fell ? "FELL" : "-", margin * 1000,
        m.displacement.x() > 0 ? 100 * std::abs(m.displacement.y()) / m.displacement.x() : 0.0);
  }
  return 0;
}
