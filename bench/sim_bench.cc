// The closed loop in the simulator (sensors, controller with posture and terrain levels, servos
// and physics) for genghis2 on rough terrain, against bare mj_step on the same model. Targets: at
// least 50 times real time on one core, and the controller under 5% of the time of a physics step.
// Also bare mj_step with the robot on a bog of 400 soft tiles (each a body with a slide joint),
// what tiled soft ground costs.
#include <benchmark/benchmark.h>

#include <utility>

#include "sim/scenario_runner.h"
#include "sim/sensor_model.h"
#include "sim/servo_model.h"
#include "sim/world.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {
namespace {

// the rough-ground scenario, with every level the controller has so far
Scenario RoughScenario() {
  Scenario s = LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/terrain/rough.yaml");
  s.levels.terrain = true;
  return s;
}

// genghis2 standing on a bog: soft ground in 5 cm tiles over 1 m by 1 m, 400 of them
Scenario BogScenario() {
  Scenario s = RoughScenario();
  TerrainFeature bog;
  bog.type = TerrainFeature::Type::kSoft;
  bog.center = Eigen::Vector2d(0, 0);
  bog.size = Eigen::Vector2d(1.0, 1.0);
  bog.sink = 0.02;
  bog.tile = 0.05;
  s.terrain = {bog};
  return s;
}

// The robot landed and settled, so each iteration measures steady work.
struct SettledWorld {
  explicit SettledWorld(Scenario s = RoughScenario()) : scenario(std::move(s)) {
    for (int k = 0; k < 1000; ++k) world.Step();
  }
  Scenario scenario;
  RobotModel robot = LoadRobotFile(scenario.robot_file);
  World world{robot, scenario};
  ServoModel servos{world};
};

void BM_BareMjStep(benchmark::State& state) {
  SettledWorld w;
  for (auto _ : state) mj_step(w.world.model(), w.world.data());
  state.counters["sim_s_per_s"] = benchmark::Counter(
      state.iterations() * w.world.model()->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareMjStep);

void BM_BareMjStepOnABog(benchmark::State& state) {
  SettledWorld w(BogScenario());
  for (auto _ : state) mj_step(w.world.model(), w.world.data());
  state.counters["sim_s_per_s"] = benchmark::Counter(
      state.iterations() * w.world.model()->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareMjStepOnABog);

// One control tick: read the sensors, run the controller, slew the servos, step the physics.
void BM_ClosedLoopTick(benchmark::State& state) {
  SettledWorld w;
  SensorModel sensors(w.world, w.scenario.faults, w.scenario.seed);
  Controller controller(w.robot, ConfigFor(w.scenario));
  const double period = w.scenario.physics.control_period;
  const int steps = static_cast<int>(std::lround(period / w.scenario.physics.timestep));
  for (auto _ : state) {
    const SensorFrame frame = sensors.Read(w.world, w.servos);
    w.servos.SetTargets(controller.Step(frame, DriveCommand{1.0, 0.0}, period));
    for (int s = 0; s < steps; ++s) {
      w.servos.Slew(w.world);
      w.world.Step();
    }
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(state.iterations() * period, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopTick);

// The controller alone, on the frames the simulated robot senses.
void BM_ControllerStepInSim(benchmark::State& state) {
  SettledWorld w;
  SensorModel sensors(w.world, w.scenario.faults, w.scenario.seed);
  Controller controller(w.robot, ConfigFor(w.scenario));
  const SensorFrame frame = sensors.Read(w.world, w.servos);
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.Step(frame, DriveCommand{1.0, 0.0}, 0.01));
  }
}
BENCHMARK(BM_ControllerStepInSim);

}  // namespace
}  // namespace terrapod::sim

BENCHMARK_MAIN();
