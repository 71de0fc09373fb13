// The robots shipped in robots/, loaded as users load them, and seeded random postures.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "terrapod/io/robot_file.h"
#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"

namespace terrapod::testing {

inline RobotModel ShippedRobot(const std::string& name) {
  return LoadRobotFile(ResolveRobotPath(name));
}

inline const std::vector<std::string>& ShippedRobotNames() {
  static const std::vector<std::string> names = {"genghis2", "hexapod3", "quadruped3"};
  return names;
}

// Joint angles drawn uniformly within `fraction` of each joint's range around the reference.
inline JointAngles RandomAnglesNearReference(const LegModel& leg, double fraction,
                                             std::mt19937& rng) {
  JointAngles q = leg.q_reference;
  for (int j = 0; j < leg.joint_count; ++j) {
    const double span = fraction * (leg.joints[j].max_angle - leg.joints[j].min_angle) / 2;
    std::uniform_real_distribution<double> offset(-span, span);
    q[j] = std::clamp(q[j] + offset(rng), leg.joints[j].min_angle, leg.joints[j].max_angle);
  }
  return q;
}

}  // namespace terrapod::testing
