// The environment-driven level: terrain adaptation. It moves single legs to fit the ground and
// biases the balances to move the body; it works with only the posture level below it.
//
// Reads:  the sensor frame; the commanded posture.
// Writes: the commanded joint angles and feet of the legs it positions (descending, searching);
//         which legs the balances move (the supported ones); the terrain part of the posture
//         bias; its own TerrainState.
//
// Mechanisms, each switchable in TerrainConfig: ground accommodation, foothold search (leg
// positioning); slope adaptation, obstacle avoidance, extreme situations (body positioning).
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"
#include "terrapod/posture/balances.h"
#include "terrapod/posture/posture_distance.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

class TerrainLevel {
 public:
  TerrainLevel(const RobotModel& robot, const TerrainConfig& config);

  // One tick for every leg (a step of the movement level is one of this level's moves).
  // Returns the body bias it asks of the balances.
  Vec6 Step(const SensorFrame& frame, double dt, PostureCommand& command, LegMask& supporting,
            TerrainState& state) const noexcept;

  const TerrainConfig& config() const { return config_; }

 private:
  RobotModel robot_;
  TerrainConfig config_;
  std::array<JointAngleLevers, kMaxLegs> levers_{};
  double support_threshold_ = 0.0;  // N
  // the robot pauses for every load reading (loads valid only while still, no foot switches),
  // so its steps descend at paused_step_descent_speed (DescentSpeed)
  bool paused_descent_ = false;
};

}  // namespace terrapod
