// Runs one scenario: the controller it chose (sim/scenario_controller.h) drives the simulated robot
// exactly as it would drive a real one (sensor frame in, joint targets out), at the scenario's
// control period, with the physics stepping underneath; the metrics watch from outside. Stops at
// the goal, at a fall, when stuck, or at the scenario's duration.
#pragma once

#include <functional>
#include <string>

#include "sim/run_metrics.h"
#include "sim/scenario_controller.h"
#include "terrapod/controller.h"
#include "terrapod/io/scenario.h"

namespace terrapod::sim {

struct RunPerf {
  double controller_step_us_median = 0.0;
  double physics_step_us_median = 0.0;
  double realtime_factor = 0.0;  // simulated seconds per wall-clock second
};

struct RunResult {
  std::string scenario;
  std::string robot;
  std::string controller;  // terrapod or fixed-tripod
  std::uint64_t seed = 0;
  RunMetrics metrics;
  RunPerf perf;
};

// Called once per control tick, after the physics steps of that tick.
struct TickView {
  double t = 0.0;
  const World& world;
  const SensorFrame& frame;
  const JointTargets& targets;
  const ControllerState& state;
  const RunMetrics& metrics;
};
using TickObserver = std::function<void(const TickView&)>;

// Throws InputError for a scenario this robot cannot run (such as a level not built yet) and
// SimError if the simulation fails.
RunResult RunScenario(const Scenario& scenario, const TickObserver& observer = {});

}  // namespace terrapod::sim
