// Where the robot's infrared range sensors are and where they look, from the body's size: the
// same layout for the simulator that casts their rays and for the controller that reads them.
//
// Up to four, on the body's front face, half-way out to each side: the first two look ahead
// (left, right), the next two ahead and down at 45 degrees, a little outward (left, right), to
// see the ground about a body height ahead of the front face.
#pragma once

#include "terrapod/model/robot_model.h"

namespace terrapod {

inline constexpr int kMaxRangeSensors = 4;

struct RangeSensorMount {
  Vec3 p_B = Vec3::Zero();           // body frame, m
  Vec3 direction_B = Vec3::UnitX();  // unit vector, body frame
  bool looks_down = false;
  double side = 0.0;  // +1 left, -1 right
};

// The mount of sensor k (0 <= k < kMaxRangeSensors).
RangeSensorMount RangeSensor(const BodyModel& body, int k);

}  // namespace terrapod
