#include "terrapod/model/robot_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace terrapod {

std::array<int, 2> RobotModel::Neighbours(int leg) const {
  // position of leg on the ring, then its two ring neighbours
  int k = 0;
  while (k < leg_count && neighbour_ring[k] != leg) ++k;
  return {neighbour_ring[(k + leg_count - 1) % leg_count], neighbour_ring[(k + 1) % leg_count]};
}

double RobotModel::TotalMass() const {
  double mass = body.inertial.mass;
  for (int i = 0; i < leg_count; ++i) {
    for (int j = 0; j < legs[i].joint_count; ++j) mass += legs[i].links[j].inertial.mass;
  }
  return mass;
}

bool RobotModel::HasTwoJointLegs() const {
  for (int i = 0; i < leg_count; ++i) {
    if (legs[i].joint_count != 2) return false;
  }
  return leg_count > 0;
}

bool RobotModel::Leads(int leg, double direction) const {
  constexpr double kSameRow = 0.01;  // m: mounts this close in x are one row of legs
  double front = -1e9, rear = 1e9;
  for (int i = 0; i < leg_count; ++i) {
    front = std::max(front, legs[i].p_BM.x());
    rear = std::min(rear, legs[i].p_BM.x());
  }
  const double x = legs[leg].p_BM.x();
  return direction >= 0 ? x > front - kSameRow : x < rear + kSameRow;
}

void SetMountYaw(LegModel& leg, double yaw) {
  leg.mount_yaw = yaw;
  leg.cos_mount_yaw = std::cos(yaw);
  leg.sin_mount_yaw = std::sin(yaw);
}

std::array<int, kMaxLegs> RingFromGeometry(const RobotModel& robot) {
  std::array<int, kMaxLegs> ring{};
  std::iota(ring.begin(), ring.begin() + robot.leg_count, 0);
  auto bearing = [&](int i) {
    const double b = std::atan2(robot.legs[i].p_BM.y(), robot.legs[i].p_BM.x());
    return b < 0 ? b + 2 * M_PI : b;
  };
  // counter-clockwise from straight ahead: front left, middle left, ..., front right
  // (insertion sort: at most kMaxLegs entries)
  for (int a = 1; a < robot.leg_count; ++a) {
    for (int b = a; b > 0 && bearing(ring[b]) < bearing(ring[b - 1]); --b) {
      std::swap(ring[b], ring[b - 1]);
    }
  }
  return ring;
}

}  // namespace terrapod
