#include "terrapod/model/range_sensors.h"

namespace terrapod {

RangeSensorMount RangeSensor(const BodyModel& body, int k) {
  const Vec3 h = body.size / 2;
  RangeSensorMount mount;
  mount.side = k % 2 == 0 ? 1.0 : -1.0;
  mount.looks_down = k >= 2;
  mount.p_B = Vec3(h.x(), mount.side * h.y() * 0.5, 0.0);
  mount.direction_B =
      (mount.looks_down ? Vec3(1.0, mount.side * 0.2, -1.0) : Vec3(1.0, mount.side * 0.15, 0.0))
          .normalized();
  return mount;
}

}  // namespace terrapod
