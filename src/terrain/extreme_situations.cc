#include "terrapod/terrain/extreme_situations.h"

#include <algorithm>
#include <cmath>

namespace terrapod {

void UpdateExtremeBias(const RobotModel& robot, const TerrainConfig& config, double dt,
                       TerrainState& state) noexcept {
  // where the reaching legs are, on average: the body goes down and leans that way
  Vec3 toward = Vec3::Zero();
  int reaching = 0;
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegTerrainState& leg = state.legs[i];
    if (!leg.searching && leg.mode != LegTerrainMode::kFailed) continue;
    toward += robot.legs[i].p_BM;
    ++reaching;
  }
  Vec6 target = Vec6::Zero();
  bool climbing = false;  // a leg skipping an obstacle is as high as it goes
  for (int i = 0; i < robot.leg_count; ++i) {
    climbing |= state.legs[i].mode == LegTerrainMode::kShift && state.legs[i].at_highest;
  }
  if (climbing) target[kZ] = config.extreme_descent;
  if (reaching > 0) {
    target[kZ] = -config.extreme_descent;
    // positive pitch is nose down, positive roll left side up
    const Vec3 mean = toward / reaching;
    if (std::abs(mean.x()) > 1e-6) target[kTheta] = std::copysign(config.extreme_tilt, mean.x());
    if (std::abs(mean.y()) > 1e-6) target[kPsi] = -std::copysign(config.extreme_tilt, mean.y());
  }
  const double step = config.extreme_rate * dt;
  for (int k = 0; k < kDofCount; ++k) {
    state.extreme_bias[k] += std::clamp(target[k] - state.extreme_bias[k], -step, step);
  }
}

}  // namespace terrapod
