// The controller a scenario chose, behind the one interface the runner drives: terrapod's
// Controller (controller: terrapod, the default) or the baseline FixedTripod
// (controller: fixed-tripod). Both take the same SensorFrame and DriveCommand and give
// JointTargets; robot, terrain, sensors, faults and metrics do not know which one runs.
#pragma once

#include <memory>

#include "terrapod/baseline/fixed_tripod.h"
#include "terrapod/controller.h"
#include "terrapod/io/scenario.h"

namespace terrapod::sim {

class ScenarioController {
 public:
  virtual ~ScenarioController() = default;

  // One control tick of dt seconds.
  virtual JointTargets Step(const SensorFrame& frame, const DriveCommand& command,
                            double dt) noexcept = 0;
  // An experiment's push on one leg (scenario leg_moves); a controller without a terrain level
  // ignores it.
  virtual void RequestLegShift(int leg, const Vec3& delta) noexcept = 0;
  // What the metrics, the tick log and the gait diagram read, in terrapod's terms: phases,
  // steps, commanded feet. The baseline fills what it has (phases kSupport and kTransfer, steps,
  // foot targets) and leaves the rest at its defaults.
  virtual const ControllerState& state() const = 0;
};

// Throws InputError (on the scenario's `levels` or `fixed_tripod`) for a configuration the
// chosen controller cannot run.
std::unique_ptr<ScenarioController> MakeScenarioController(const RobotModel& robot,
                                                           const Scenario& scenario);

// The controller configuration a scenario asks of terrapod's controller.
ControllerConfig ConfigFor(const Scenario& scenario);

}  // namespace terrapod::sim
