// What passes between the controller and a robot (or the simulator) each tick: what the robot
// senses, the driving command, and the joint targets for its servos. Plain values, no I/O.
#pragma once

#include <array>

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"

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
  // Contact sensors along the lower body (rear, middle and front thirds) and on its front face.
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

}  // namespace terrapod
