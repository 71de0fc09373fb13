// One posture tick (all balances, inverse kinematics, limits) through Controller::Step, and the
// closed-form optimal posture. Target: a posture tick under 1 us median for six legs.
#include <benchmark/benchmark.h>

#include <random>

#include "terrapod/controller.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/posture/optimal_posture.h"

namespace terrapod {
namespace {

// a posture a few degrees off the reference on every joint, so every balance has work to do
SensorFrame PerturbedFrame(const RobotModel& robot) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) {
    for (int j = 0; j < robot.legs[i].joint_count; ++j) {
      frame.q[i][j] = robot.legs[i].q_reference[j] + offset(rng);
    }
  }
  return frame;
}

void BM_PostureTick(benchmark::State& state, const char* name) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath(name));
  Controller controller(robot, ControllerConfig{});
  const SensorFrame frame = PerturbedFrame(robot);
  int tick = 0;
  for (auto _ : state) {
    // restart now and then, so the balances keep working rather than idling at the optimum
    if (++tick % 200 == 0) controller.Reset();
    benchmark::DoNotOptimize(controller.Step(frame, DriveCommand{}, 0.001));
  }
}
BENCHMARK_CAPTURE(BM_PostureTick, genghis2, "genghis2");
BENCHMARK_CAPTURE(BM_PostureTick, hexapod3, "hexapod3");
BENCHMARK_CAPTURE(BM_PostureTick, quadruped3, "quadruped3");
BENCHMARK_CAPTURE(BM_PostureTick, octopod3, "octopod3");

void BM_ClosedFormOptimum(benchmark::State& state, const char* name) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath(name));
  const SensorFrame frame = PerturbedFrame(robot);
  Posture current, reference;
  current.leg_count = reference.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) {
    current.p_BF[i] = ForwardKinematics(robot.legs[i], frame.q[i]);
    reference.p_BF[i] = robot.legs[i].p_BF_reference;
  }
  for (auto _ : state) benchmark::DoNotOptimize(SolveOptimalPosture(current, reference));
}
BENCHMARK_CAPTURE(BM_ClosedFormOptimum, hexapod3, "hexapod3");

}  // namespace
}  // namespace terrapod

BENCHMARK_MAIN();
