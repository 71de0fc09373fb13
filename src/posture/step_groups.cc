#include "terrapod/posture/step_groups.h"

#include <cmath>

namespace terrapod {

YawLevers WholeBodyYawLevers(const RobotModel& robot) {
  YawLevers levers{};
  for (int i = 0; i < robot.leg_count; ++i) levers[i] = robot.legs[i].p_BF_reference.y();
  return levers;
}

YawLevers StepGroupYawLevers(const RobotModel& robot) {
  YawLevers levers = WholeBodyYawLevers(robot);
  const int legs = robot.leg_count;
  if (legs < 4 || legs % 2 != 0) return levers;
  for (int group = 0; group < 2; ++group) {
    // the group's rigid motion d_i = x - r_y,i phi by least squares:
    //   [n  -s1] [x  ]   [sum d_i      ]
    //   [s1 -s2] [phi] = [sum r_y,i d_i]
    double n = 0.0, s1 = 0.0, s2 = 0.0;
    for (int k = group; k < legs; k += 2) {
      const double r_y = robot.legs[robot.neighbour_ring[k]].p_BF_reference.y();
      n += 1.0;
      s1 += r_y;
      s2 += r_y * r_y;
    }
    const double det = s1 * s1 - n * s2;  // <= 0; 0 when every foot has the same r_y
    if (!(std::abs(det) > 1e-9 * n * s2)) continue;
    for (int k = group; k < legs; k += 2) {
      const int leg = robot.neighbour_ring[k];
      const double r_y = robot.legs[leg].p_BF_reference.y();
      levers[leg] = s2 * (s1 - n * r_y) / det;  // -d(s2 phi)/d(d_leg)
    }
  }
  return levers;
}

}  // namespace terrapod
