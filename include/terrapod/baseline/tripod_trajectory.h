// The foot trajectory of a fixed periodic gait, and the fastest such gait a robot's joints and
// servos allow (its kinematic limit, from the paper's eq. 8, V = S / (beta T)).
//
// One cycle of a leg, cycle fraction u in [0, 1): support for u < beta, the foot sliding
// backwards in the body frame at constant speed from x0 + S/2 to x0 - S/2 at the neutral height;
// then transfer, the foot lifted by a half sine of height h while it swings forward on a cosine
// ease (vertical lift-off and touch-down, no jump in speed at either end).
// Feet are in the body frame; x0 and the neutral height are those of the reference foot.
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"

namespace terrapod {

struct TripodStep {
  double stroke = 0.0;       // S, m (negative walks backwards)
  double step_height = 0.0;  // h, m
  double duty = 0.5;         // beta, fraction of the cycle in support
};

// Where the foot of a leg whose neutral foot is p_neutral is at cycle fraction u.
Vec3 TripodFoot(const Vec3& p_neutral, const TripodStep& step, double u);
// True while the foot is in transfer at cycle fraction u.
bool InTransfer(const TripodStep& step, double u);

// Joint angles of one leg for a body-frame foot: full inverse kinematics for 3-joint legs; for
// 2-joint legs the foot's x and z, y following (the only freedom such a leg has), from q_seed.
IkResult TripodLegIk(const LegModel& leg, const Vec3& p_BF, const JointAngles& q_seed);

// The fastest fixed periodic gait the robot's geometry and servos allow. A longer stroke needs
// a longer period (the legs near the edge of their workspace turn their joints faster for the
// same foot speed), so the fastest gait is the stroke S that maximizes S / (beta T_min(S)).
struct TripodLimit {
  double max_stroke = 0.0;  // m: every foot reaches its whole stroke and transfer arc
  double stroke = 0.0;      // m: the stroke of the fastest gait
  double period = 0.0;      // s: its period, the least the servos' speeds allow (MinPeriod)
  double speed = 0.0;       // m/s: eq. 8, stroke / (beta period)
};

// The limit at duty factor `duty` and step height `step_height`. max_stroke is the largest for
// which every point of every leg's cycle is reachable within the joint limits, and which keeps
// neighbouring feet (on the neighbour ring) at least kFootClearance apart horizontally; the
// fastest stroke is searched in steps of max_stroke / kLimitSamples.
TripodLimit ComputeTripodLimit(const RobotModel& robot, double duty, double step_height);

inline constexpr int kLimitSamples = 100;

// The shortest time, s, in which one leg can follow its support stroke (transfer false) or its
// transfer arc (true) without any joint beyond its servo's max_speed.
double MinPhaseTime(const LegModel& leg, const TripodStep& step, bool transfer);
// The shortest period in which every leg follows `step`: max(transfer / (1 - beta),
// support / beta) over the legs.
double MinPeriod(const RobotModel& robot, const TripodStep& step);

inline constexpr double kFootClearance = 0.03;  // m, between neighbouring feet

}  // namespace terrapod
