// The start of the terrain level's unit tests: a robot at its reference posture, on foot
// switches that all read closed.
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/posture/balances.h"
#include "terrapod/robot_interface.h"

namespace terrapod::testing {

struct StandingOnSwitches {
  PostureCommand command;
  SensorFrame frame;
};

inline StandingOnSwitches StandAtReference(const RobotModel& robot) {
  StandingOnSwitches s;
  s.command.feet.leg_count = robot.leg_count;
  s.frame.leg_count = robot.leg_count;
  s.frame.has_foot_contacts = true;
  for (int i = 0; i < robot.leg_count; ++i) {
    s.command.q[i] = s.frame.q[i] = robot.legs[i].q_reference;
    s.command.feet.p_BF[i] = ForwardKinematics(robot.legs[i], s.command.q[i]);
    s.frame.foot_contact[i] = true;
  }
  return s;
}

}  // namespace terrapod::testing
