// Kinematic test rig for the posture level: the feet stay where they are in the world while the
// balances move the body, exactly what conservative gestures promise.
#pragma once

#include <random>

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/balances.h"
#include "terrapod/posture/optimal_posture.h"
#include "test_robots.h"

namespace terrapod::testing {

inline PostureCommand CommandFromAngles(const RobotModel& robot,
                                        const std::array<JointAngles, kMaxLegs>& q) {
  PostureCommand command;
  command.q = q;
  command.feet.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) {
    command.feet.p_BF[i] = ForwardKinematics(robot.legs[i], q[i]);
  }
  return command;
}

// A random posture: every joint displaced from the reference by up to `fraction` of its half
// range. Its configuration polygon is not the reference's.
inline PostureCommand RandomPosture(const RobotModel& robot, double fraction, std::mt19937& rng) {
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) {
    q[i] = RandomAnglesNearReference(robot.legs[i], fraction, rng);
  }
  return CommandFromAngles(robot, q);
}

inline LegMask AllLegs(const RobotModel& robot) {
  LegMask mask{};
  for (int i = 0; i < robot.leg_count; ++i) mask[i] = true;
  return mask;
}

// Largest change of any distance between two feet, from `a` to `b`.
inline double PolygonDeformation(const Posture& a, const Posture& b) {
  double worst = 0.0;
  for (int i = 0; i < a.leg_count; ++i) {
    for (int j = i + 1; j < a.leg_count; ++j) {
      const double da = (a.p_BF[i] - a.p_BF[j]).norm();
      const double db = (b.p_BF[i] - b.p_BF[j]).norm();
      worst = std::max(worst, std::abs(da - db));
    }
  }
  return worst;
}

// Where the body is in the world (the initial body frame), given the feet fixed in the world at
// `initial` and now at `current` in the body frame: the rigid fit of current onto initial.
inline Vec6 BodyPoseInWorld(const Posture& initial, const Posture& current) {
  return SolveOptimalPosture(current, initial).omega;
}

}  // namespace terrapod::testing
