#include "sim/scenario_controller.h"

#include <optional>
#include <stdexcept>

#include "terrapod/io/input_error.h"

namespace terrapod::sim {
namespace {

class TerrapodController final : public ScenarioController {
 public:
  TerrapodController(const RobotModel& robot, const ControllerConfig& config)
      : controller_(robot, config) {}
  JointTargets Step(const SensorFrame& frame, const DriveCommand& command,
                    double dt) noexcept override {
    return controller_.Step(frame, command, dt);
  }
  void RequestLegShift(int leg, const Vec3& delta) noexcept override {
    controller_.RequestLegShift(leg, delta);
  }
  const ControllerState& state() const override { return controller_.state(); }

 private:
  Controller controller_;
};

class FixedTripodController final : public ScenarioController {
 public:
  FixedTripodController(const RobotModel& robot, const FixedTripodConfig& config)
      : tripod_(robot, config) {
    view_.supporting.fill(false);
    for (int i = 0; i < robot.leg_count; ++i) view_.supporting[i] = true;
  }
  JointTargets Step(const SensorFrame& frame, const DriveCommand& command,
                    double dt) noexcept override {
    const JointTargets targets = tripod_.Step(frame, command, dt);
    const FixedTripodState& s = tripod_.state();
    view_.initialized = true;
    view_.time = s.time;
    for (int i = 0; i < targets.leg_count; ++i) {
      view_.phase[i] = s.transfer[i] ? LegPhase::kTransfer : LegPhase::kSupport;
      view_.supporting[i] = !s.transfer[i];
      view_.terrain.legs[i].stepping = s.transfer[i];
      view_.steps[i] = s.steps[i];
      view_.command.q[i] = s.q[i];
      view_.command.feet.p_BF[i] = s.p_BF[i];
    }
    return targets;
  }
  void RequestLegShift(int, const Vec3&) noexcept override {}
  const ControllerState& state() const override { return view_; }

 private:
  FixedTripod tripod_;
  ControllerState view_;
};

}  // namespace

ControllerConfig ConfigFor(const Scenario& scenario) {
  ControllerConfig config;
  config.levels = scenario.levels;
  config.posture = scenario.posture_level;
  config.terrain = scenario.terrain_level;
  config.movement = scenario.movement;
  config.drive = scenario.drive_level;
  return config;
}

std::unique_ptr<ScenarioController> MakeScenarioController(const RobotModel& robot,
                                                           const Scenario& scenario) {
  switch (scenario.controller) {
    case ControllerKind::kTerrapod:
      try {
        return std::make_unique<TerrapodController>(robot, ConfigFor(scenario));
      } catch (const std::invalid_argument& e) {
        throw InputError(scenario.file, "levels", "levels this controller has", e.what());
      }
    case ControllerKind::kFixedTripod:
      try {
        return std::make_unique<FixedTripodController>(robot, scenario.fixed_tripod);
      } catch (const std::invalid_argument& e) {
        throw InputError(scenario.file, "fixed_tripod", "a gait this robot can walk", e.what());
      }
  }
  throw InputError(scenario.file, "controller", "terrapod or fixed-tripod", "an unknown one");
}

}  // namespace terrapod::sim
