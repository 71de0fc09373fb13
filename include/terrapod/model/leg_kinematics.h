// Forward and inverse kinematics and the Jacobian of one leg, in the body frame.
//
// Angles are the joints' own readings (as a servo reports them). With all angles zero the leg
// is straight along its leg frame's x axis. Inverse kinematics is closed-form for the supported
// family (a yaw joint, then one or two pitch joints) and never returns NaN: an unreachable
// target gives the nearest reachable foot and says why in the status.
#pragma once

#include <Eigen/Core>
#include <array>

#include "terrapod/model/robot_model.h"

namespace terrapod {

using JointAngles = std::array<double, kMaxJointsPerLeg>;

enum class IkStatus {
  kOk,           // the foot reaches the target within kIkTolerance
  kUnreachable,  // the target is outside the leg's workspace; nearest solution returned
  kJointLimit,   // reachable only beyond a joint limit; angles clamped to the limits
};

inline constexpr double kIkTolerance = 1e-6;  // m

struct IkResult {
  JointAngles q{};
  IkStatus status = IkStatus::kOk;
  Vec3 p_BF = Vec3::Zero();  // the foot position the returned angles give
};

// Foot position in the body frame for joint angles q.
Vec3 ForwardKinematics(const LegModel& leg, const JointAngles& q);

// Where the leg's links run for joint angles q, body frame: entry j is where link j starts (its
// joint's axis; entry 0 the mount), entry joint_count the foot.
std::array<Vec3, kMaxJointsPerLeg + 1> LinkEnds(const LegModel& leg, const JointAngles& q);

// d p_BF / d q, a 3 x joint_count matrix (the unused columns of a 2-joint leg are zero).
Eigen::Matrix3d FootJacobian(const LegModel& leg, const JointAngles& q);

// The torque each servo spends holding the leg's own links up against gravity, with the body
// level and the foot free: what a joint load reads when the foot carries nothing. Each link's
// mass is at half its length (as the simulator places it).
JointAngles LegWeightTorques(const LegModel& leg, const JointAngles& q);

// Joint angles that put the foot at p_BF, on the leg's knee branch, within joint limits.
IkResult InverseKinematics(const LegModel& leg, const Vec3& p_BF);

// For 2-joint legs, which cannot place the foot anywhere in 3D: joint angles whose foot matches
// the target's body-frame x and z, letting y follow (the constraint behind the paper's eqs. 6-7).
// `q_seed` is the starting point of the Newton iterations (the current angles).
IkResult InverseKinematicsXZ(const LegModel& leg, const Vec3& p_BF, const JointAngles& q_seed);

// Clamps each angle into its joint's range; returns true if any was changed.
bool ClampToJointLimits(const LegModel& leg, JointAngles& q);

const char* ToString(IkStatus status);

}  // namespace terrapod
