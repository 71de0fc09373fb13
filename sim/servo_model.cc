#include "sim/servo_model.h"

#include <algorithm>
#include <cmath>

namespace terrapod::sim {

ServoModel::ServoModel(const World& world) : dt_(world.model()->opt.timestep) {
  const RobotModel& robot = world.robot();
  targets_.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) targets_.q[i] = world.release().q[i];
}

void ServoModel::SetTargets(const JointTargets& targets) {
  for (int i = 0; i < targets_.leg_count; ++i) targets_.q[i] = targets.q[i];
}

void ServoModel::Slew(World& world) {
  const RobotModel& robot = world.robot();
  const double dt = world.model()->opt.timestep;
  mjData* d = world.data();
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    for (int j = 0; j < leg.joint_count; ++j) {
      const JointModel& joint = leg.joints[j];
      double& ctrl = d->ctrl[world.leg(i).actuator[j]];
      const double target = std::clamp(targets_.q[i][j], joint.min_angle, joint.max_angle);
      if (!std::isfinite(target)) continue;  // hold the last good target
      const double step = joint.max_speed * dt;
      last_slew_[i][j] = std::clamp(target - ctrl, -step, step);
      ctrl += last_slew_[i][j];
    }
  }
}

bool ServoModel::Moving(int leg, int joint) const {
  return std::abs(last_slew_[leg][joint]) > kStillSpeed * dt_;
}

}  // namespace terrapod::sim
