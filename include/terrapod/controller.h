// The controller: one control tick from what the robot senses to where its joints should go.
// Start reading here.
//
//   SensorFrame + DriveCommand
//     drive      task level: whiskers, cliffs -> speed and turn                 (drive/)
//     movement   task level: token ring, stepping legs, strokes (eqs. 8-10)      (movement/)
//     terrain    environment level: leg and body positioning mechanisms         (terrain/)
//     posture    proprioceptive level: the balances (eqs. 4-7, 11-13)
//   -> JointTargets
//
// Higher levels never move the body themselves: they move single legs, or add a bias to a
// balance, and the balances do the rest. RobotModel and ControllerConfig never change after
// construction; everything a tick changes lives in ControllerState, a plain copyable value.
// Step() neither allocates nor throws.
#pragma once

#include <array>
#include <optional>

#include "terrapod/drive/drive_level.h"
#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/movement/movement_level.h"
#include "terrapod/posture/balances.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_level.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

// Which levels run. A level works with every level above it switched off.
struct Levels {
  bool posture = true;
  bool terrain = false;
  bool movement = false;
  bool drive = false;
};

struct ControllerConfig {
  Levels levels;
  BalanceConfig posture;
  TerrainConfig terrain;
  MovementConfig movement;
  DriveConfig drive;
};

// What a leg is doing, as the paper's gait diagrams show it.
enum class LegPhase { kSupport, kLift, kTransfer, kDescend, kSearch, kSkip };
const char* ToString(LegPhase phase);

// Everything one tick changes.
struct ControllerState {
  bool initialized = false;  // false until the first tick seeds the command from the sensors
  double time = 0.0;         // s since the first tick
  PostureCommand command;    // the commanded posture: joint angles and feet, body frame
  // Per-DOF biases the upper levels ask of the balances (see Balances::Step).
  Vec6 posture_bias = Vec6::Zero();
  LegMask supporting{};                    // legs the balances move (all, until a level lifts one)
  std::array<LegPhase, kMaxLegs> phase{};  // all kSupport until the movement level steps
  std::array<int, kMaxLegs> steps{};       // steps taken per leg
  int direction_inversions = 0;
  BalanceTick last_balance;            // what the balances did in the last tick
  TerrainState terrain;                // the terrain level's memory
  MovementState movement;              // the movement level's: tokens, steps
  DriveState drive;                    // the driving module's: mode, timers
  DriveCommand driven;                 // the command the movement level executed last
  double distance_to_reference = 0.0;  // D (eq. 1) of the commanded posture, m^2
};

class Controller {
 public:
  // Throws std::invalid_argument for a configuration this robot cannot run, including levels
  // not implemented yet.
  Controller(const RobotModel& robot, const ControllerConfig& config);

  // One control tick of dt seconds.
  JointTargets Step(const SensorFrame& frame, const DriveCommand& command, double dt) noexcept;

  // A higher level (or an experiment) asks the terrain level to move one supported leg
  // horizontally by `delta` (body frame, m); it skips obstacles on the way, then lets the foot
  // down. Ignored unless the terrain level runs and the leg is supported. Not for the real-time
  // loop's hot path, but it does not allocate either.
  void RequestLegShift(int leg, const Vec3& delta) noexcept;

  // A higher level decides which leg (0-based) steps next, instead of Rule 2: it steps as soon
  // as Rule 1 lets it, and no other leg starts a step before it; Rule 2 (or the configured
  // step_order) resumes afterwards. nullopt or a leg out of range withdraws the request.
  // Effective while the movement level runs.
  void ImposeNextStep(std::optional<int> leg) noexcept;

  // Forget everything: the next tick seeds the command from the sensors again.
  void Reset() noexcept;

  const RobotModel& robot() const { return robot_; }
  const ControllerConfig& config() const { return config_; }
  const ControllerState& state() const { return state_; }
  const Balances& balances() const { return balances_; }

 private:
  void Seed(const SensorFrame& frame) noexcept;

  RobotModel robot_;
  ControllerConfig config_;
  Balances balances_;
  TerrainLevel terrain_;
  MovementLevel movement_;
  DriveLevel drive_;
  ControllerState state_;
};

}  // namespace terrapod
