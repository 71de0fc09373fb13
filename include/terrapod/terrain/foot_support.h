// Whether a foot carries weight, from what the robot senses of that leg.
//
// Reads:  the leg's joint angles and loads (and their validity), its foot switch if any.
// Writes: nothing; returns the support state and the estimated vertical ground force.
//
// With joint loads, the ground's force on the foot follows from the servo torques through the
// leg's Jacobian (tau_servo = tau_weight - J^T f at rest, tau_weight the torque holding the
// leg's own links up). The force is taken as vertical, as the paper does for Genghis II, and
// fitted to the pitch servos' torques. A foot switch, where the robot has one, decides alone.
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"

namespace terrapod {

enum class Support {
  kUnknown,   // no valid reading now (a joint is moving, or a detection was missed)
  kUnloaded,  // null or too little load: the foot is not supporting the body
  kLoaded,
};

struct SupportReading {
  Support support = Support::kUnknown;
  double vertical_force = 0.0;  // N, upward force of the ground on the foot (body z), if known
};

SupportReading ReadSupport(const LegModel& leg, const JointAngles& q, const JointAngles& load,
                           const std::array<bool, kMaxJointsPerLeg>& load_valid, bool has_switch,
                           bool foot_switch, double threshold) noexcept;

}  // namespace terrapod
