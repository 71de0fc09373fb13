#include "sim/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/scenario_controller.h"
#include "sim/sensor_model.h"
#include "sim/servo_model.h"
#include "sim/world.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"

namespace terrapod::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Microseconds(Clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

double Median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

DriveCommand CommandAt(const Scenario& scenario, double t) {
  DriveCommand command;
  for (const ScenarioCommand& c : scenario.commands) {
    if (c.t > t + 1e-12) break;
    command.speed = c.speed;
    command.turn = c.turn;
  }
  return command;
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const TickObserver& observer,
                      const TickInputHook& input_hook) {
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  // the scenario as the input hook has changed it (its levels); the controller is built from it
  Scenario current = scenario;
  std::unique_ptr<ScenarioController> controller;
  const auto build_controller = [&] { controller = MakeScenarioController(robot, current); };
  build_controller();
  World world(robot, scenario);
  ServoModel servos(world);
  SensorModel sensors(world, scenario.faults, scenario.seed);
  MetricsRecorder recorder(world, scenario);

  const double period = scenario.physics.control_period;
  const int steps_per_tick =
      std::max(1, static_cast<int>(std::lround(period / scenario.physics.timestep)));
  const long ticks = static_cast<long>(std::floor(scenario.duration / period + 1e-9));
  std::vector<double> controller_us, physics_us;
  controller_us.reserve(ticks);
  physics_us.reserve(ticks * steps_per_tick);

  const Clock::time_point wall_start = Clock::now();
  double t = 0.0;
  std::size_t next_move = 0;
  for (long tick = 0; tick < ticks && !recorder.Finished(); ++tick) {
    const SensorFrame frame = sensors.Read(world, servos);
    for (; next_move < scenario.leg_moves.size() && scenario.leg_moves[next_move].t <= t + 1e-12;
         ++next_move) {
      const LegMove& move = scenario.leg_moves[next_move];
      if (move.leg >= robot.leg_count) {
        throw InputError(scenario.file, "leg_moves", "legs this robot has",
                         "leg " + std::to_string(move.leg + 1));
      }
      controller->RequestLegShift(move.leg, Vec3(move.dx, move.dy, 0.0));
    }
    TickInput input{CommandAt(scenario, t), current.levels};
    if (input_hook) {
      input_hook(t, input);
      if (input.stop) break;
      const Levels& l = input.levels;
      const Levels& was = current.levels;
      if (l.posture != was.posture || l.terrain != was.terrain || l.movement != was.movement ||
          l.drive != was.drive) {
        current.levels = l;
        build_controller();
      }
    }
    const Clock::time_point c0 = Clock::now();
    const JointTargets targets = controller->Step(frame, input.command, period);
    controller_us.push_back(Microseconds(Clock::now() - c0));
    servos.SetTargets(targets);
    for (int s = 0; s < steps_per_tick; ++s) {
      servos.Slew(world);
      const Clock::time_point p0 = Clock::now();
      world.Step();
      physics_us.push_back(Microseconds(Clock::now() - p0));
      recorder.AfterPhysicsStep(world);
    }
    t = (tick + 1) * period;
    recorder.Record(world, controller->state(), t);
    if (observer)
      observer(TickView{t, world, frame, targets, controller->state(), recorder.metrics(),
                        recorder.feet_down(), input.command, current.levels});
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();

  RunResult result;
  result.scenario = scenario.name;
  result.robot = robot.name;
  result.controller = ToString(scenario.controller);
  result.seed = scenario.seed;
  result.metrics = recorder.Finish(t);
  result.perf.controller_step_us_median = Median(controller_us);
  result.perf.physics_step_us_median = Median(physics_us);
  result.perf.realtime_factor = wall > 0 ? t / wall : 0.0;
  return result;
}

}  // namespace terrapod::sim
