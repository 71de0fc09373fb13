// A posture (the paper's Definition 2): where each foot is with respect to the body.
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"

namespace terrapod {

struct Posture {
  int leg_count = 0;
  std::array<Vec3, kMaxLegs> p_BF{};  // foot positions in the body frame
};

// The robot's reference posture (Definition 6), from its file.
Posture ReferencePosture(const RobotModel& robot);

}  // namespace terrapod
