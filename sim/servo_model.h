// The robot's position servos. MuJoCo's position actuators have a torque limit (set in the
// model) but no speed limit, so the servo model slews each actuator's target toward the
// controller's joint target by at most the joint's max_speed per physics step.
#pragma once

#include "sim/world.h"
#include "terrapod/controller.h"

namespace terrapod::sim {

class ServoModel {
 public:
  explicit ServoModel(const World& world);

  // The joint targets the servos now move toward (clamped to the joint ranges).
  void SetTargets(const JointTargets& targets);
  // Moves each actuator's target one physics step toward the joint target.
  void Slew(World& world) const;
  // True when joint j of leg i is still being slewed toward its target.
  bool Moving(const World& world, int leg, int joint) const;

 private:
  JointTargets targets_;
};

}  // namespace terrapod::sim
