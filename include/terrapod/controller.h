// The controller: one control tick from what the robot senses to where its joints should go.
// Start reading here.
//
//   SensorFrame + DriveCommand
//     drive      task level: whiskers, cliffs, stuck -> speed and turn          (later issue)
//     movement   task level: token ring, stepping legs, strokes (eqs. 8-10)      (later issue)
//     terrain    environment level: leg and body positioning mechanisms         (later issue)
//     posture    proprioceptive level: the balances (eqs. 4-7, 11-13)
//   -> JointTargets
//
// Higher levels never move the body themselves: they move single legs, or add a bias to a
// balance, and the balances do the rest. RobotModel and ControllerConfig never change after
// construction; everything a tick changes lives in ControllerState, a plain copyable value.
// Step() neither allocates nor throws.
#pragma once

#include <array>

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/posture/balances.h"

namespace terrapod {

// What the robot senses in one tick. Joint angles are always there; the rest as the robot has.
struct SensorFrame {
  int leg_count = 0;
  std::array<JointAngles, kMaxLegs> q{};     // measured joint angles, rad
  std::array<JointAngles, kMaxLegs> load{};  // measured joint loads (actuator torque), N m
  // Whether each load reading is valid now (on Genghis II only while the joint is still).
  std::array<std::array<bool, kMaxJointsPerLeg>, kMaxLegs> load_valid{};
  bool has_foot_contacts = false;
  std::array<bool, kMaxLegs> foot_contact{};  // foot switches, where the robot has them
  // Inclinometer, rad: body attitude as yaw-pitch-roll (Rz Ry Rx), so pitch is the turn about
  // the body's y axis (positive: nose down) and roll about x (positive: left side up).
  bool has_pitch = false;
  bool has_roll = false;
  double pitch = 0.0;
  double roll = 0.0;
  // Contact sensors along the lower body (front, middle and rear thirds) and on its front face.
  bool has_body_contacts = false;
  std::array<bool, 3> belly_contact{};
  bool bumper_contact = false;
  // Whiskers at the front corners: left, right.
  bool has_whiskers = false;
  std::array<bool, 2> whisker{};
  // Infrared range sensors, m; +infinity when nothing is in reach.
  int range_count = 0;
  std::array<double, 4> range{};
};

// The driving command: speed and turn in [-1, 1]; turn > 0 turns left.
struct DriveCommand {
  double speed = 0.0;
  double turn = 0.0;
};

// The joint position targets for the servos.
struct JointTargets {
  int leg_count = 0;
  std::array<JointAngles, kMaxLegs> q{};
};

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
  double distance_to_reference = 0.0;  // D (eq. 1) of the commanded posture, m^2
};

class Controller {
 public:
  // Throws std::invalid_argument for a configuration this robot cannot run, including levels
  // not implemented yet.
  Controller(const RobotModel& robot, const ControllerConfig& config);

  // One control tick of dt seconds.
  JointTargets Step(const SensorFrame& frame, const DriveCommand& command, double dt) noexcept;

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
  ControllerState state_;
};

}  // namespace terrapod
