// `terrapod posture ROBOT`: perturb the robot's posture at random, then show the closed-form
// optimal posture for that configuration polygon beside what the balances reach from it with
// the feet held where they are (posture control alone, kinematically).
#include <cstdio>
#include <random>
#include <string>

#include "subcommands.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/balances.h"
#include "terrapod/posture/optimal_posture.h"
#include "terrapod/posture/posture_distance.h"

namespace terrapod::cli {
namespace {

struct PostureOptions {
  std::string robot;
  unsigned seed = 1;
  double perturbation = 0.3;
  double duration = 4.0;
  double dt = 0.001;
};

void PrintPosture(const char* title, const RobotModel& robot, const Posture& p, const Posture& r) {
  std::printf("%s  (D = %.3e m^2)\n", title, Distance(p, r));
  for (int i = 0; i < robot.leg_count; ++i) {
    std::printf("  leg %d  [%8.4f %8.4f %8.4f]\n", i + 1, p.p_BF[i].x(), p.p_BF[i].y(),
                p.p_BF[i].z());
  }
}

void Run(const PostureOptions& o) {
  const std::string path = ResolveRobotPath(o.robot);
  if (!(o.perturbation >= 0.0 && o.perturbation <= 1.0)) {
    throw InputError("command line", "--perturbation", "a fraction in [0, 1]",
                     FormatNumber(o.perturbation));
  }
  if (!(o.duration > 0.0 && o.duration <= 600.0)) {
    throw InputError("command line", "--duration", "seconds in (0, 600]", FormatNumber(o.duration));
  }
  const RobotModel robot = LoadRobotFile(path);
  const Balances balances(robot, BalanceConfig{});
  const Posture& reference = balances.reference();

  // every joint displaced from its reference angle by up to `perturbation` of its half range
  std::mt19937 rng(o.seed);
  PostureCommand command;
  command.feet.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    command.q[i] = leg.q_reference;
    for (int j = 0; j < leg.joint_count; ++j) {
      const double half = (leg.joints[j].max_angle - leg.joints[j].min_angle) / 2;
      std::uniform_real_distribution<double> offset(-o.perturbation * half, o.perturbation * half);
      command.q[i][j] += offset(rng);
    }
    ClampToJointLimits(leg, command.q[i]);
    command.feet.p_BF[i] = ForwardKinematics(leg, command.q[i]);
  }
  const OptimalPosture optimum = SolveOptimalPosture(command.feet, reference);

  std::printf("robot %s (%d legs), balances: %s, seed %u\n\n", robot.name.c_str(), robot.leg_count,
              ToString(balances.method()), o.seed);
  PrintPosture("reference posture", robot, reference, reference);
  PrintPosture("perturbed posture", robot, command.feet, reference);
  PrintPosture("closed-form optimal posture (exact rigid gesture)", robot, optimum.posture,
               reference);
  std::printf("  gesture: x %.4f y %.4f z %.4f m, phi %.2f theta %.2f psi %.2f deg\n",
              optimum.omega[kX], optimum.omega[kY], optimum.omega[kZ],
              optimum.omega[kPhi] * 180 / M_PI, optimum.omega[kTheta] * 180 / M_PI,
              optimum.omega[kPsi] * 180 / M_PI);

  LegMask all{};
  for (int i = 0; i < robot.leg_count; ++i) all[i] = true;
  const int ticks = static_cast<int>(o.duration / o.dt);
  int blocked = 0;
  for (int tick = 0; tick < ticks; ++tick) {
    blocked += balances.Step(command, Vec6::Zero(), all, o.dt).status == BalanceStatus::kBlocked;
  }
  char title[128];
  std::snprintf(title, sizeof title, "balances after %.1f s", o.duration);
  std::printf("\n");
  PrintPosture(title, robot, command.feet, reference);
  double worst = 0.0;
  for (int i = 0; i < robot.leg_count; ++i) {
    worst = std::max(worst, (command.feet.p_BF[i] - optimum.posture.p_BF[i]).norm());
  }
  std::printf("  farthest foot from the closed-form optimum: %.2f mm%s\n", worst * 1000,
              robot.HasTwoJointLegs()
                  ? " (2-joint legs cannot make exact rigid gestures: they change the polygon,\n"
                    "   so they neither reach this optimum nor keep its D)"
                  : "");
  if (blocked > 0) std::printf("  %d ticks blocked by a leg at its limits\n", blocked);
}

}  // namespace

void AddPostureCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "posture",
      "Perturb a robot's posture, then compare the closed-form optimum with the balances");
  auto o = std::make_shared<PostureOptions>();
  cmd->add_option("robot", o->robot, "A robot in robots/ (e.g. genghis2) or a path to a robot file")
      ->required();
  cmd->add_option("--seed", o->seed, "Seed of the random perturbation")->capture_default_str();
  cmd->add_option("--perturbation", o->perturbation,
                  "Largest joint offset, as a fraction of each joint's half range")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration, "Seconds the balances run")->capture_default_str();
  cmd->callback([o] { Run(*o); });
}

}  // namespace terrapod::cli
