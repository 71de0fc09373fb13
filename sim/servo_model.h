// The robot's position servos. MuJoCo's position actuators have a torque limit (set in the
// model) but no speed limit, so the servo model slews each actuator's target toward the
// controller's joint target by at most the joint's max_speed per physics step.
#pragma once

#include <array>

#include "sim/world.h"
#include "terrapod/controller.h"

namespace terrapod::sim {

inline constexpr double kStillSpeed = 0.05;  // rad/s: a joint driven slower than this is still

class ServoModel {
 public:
  explicit ServoModel(const World& world);

  // The joint targets the servos now move toward (clamped to the joint ranges).
  void SetTargets(const JointTargets& targets);
  // Moves each actuator's target one physics step toward the joint target.
  void Slew(World& world);
  // True when the servo of joint j of leg i was driven faster than kStillSpeed in the last
  // physics step: its motor current then says nothing about the load (Genghis II).
  bool Moving(int leg, int joint) const;

 private:
  JointTargets targets_;
  double dt_ = 0.0;
  std::array<std::array<double, kMaxJointsPerLeg>, kMaxLegs> last_slew_{};  // rad per step
};

}  // namespace terrapod::sim
