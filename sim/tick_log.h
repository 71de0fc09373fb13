// The CSV log of a run, one row per control tick: time, body pose (world frame, m and rad, yaw
// pitch roll as Rz Ry Rx), then per leg its phase, whether its foot touches the ground, its
// foot target (body frame, m), its joint angles (rad) and loads (N m), the support the terrain
// level read and where the foot really is (world frame), the terrain level's mode of the leg,
// its search position and foothold state, and whether a link of the leg, not its foot, touches
// the ground. Then the terrain level's body biases, and last the holder of each token of the
// movement level's ring. Columns in docs/results.md.
#pragma once

#include <fstream>
#include <string>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

class TickLog {
 public:
  // Opens `path` and writes the header; throws InputError naming the file if it cannot.
  TickLog(const std::string& path, const RobotModel& robot);
  void Write(const TickView& tick);

 private:
  std::string path_;
  std::ofstream out_;
  int leg_count_ = 0;
};

}  // namespace terrapod::sim
