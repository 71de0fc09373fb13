#include "terrapod/terrain/ground_accommodation.h"

#include <algorithm>

#include "terrapod/terrain/leg_motion.h"

namespace terrapod {

double DescentSpeed(const TerrainConfig& config, bool paused, const LegTerrainState& state,
                    const Vec3& p_BF, double dt) noexcept {
  if (!state.stepping || !paused) return config.descent_speed;
  const double speed = config.paused_step_descent_speed;
  const double above = p_BF.z() - (state.step_origin.z() + config.paused_step_descent_high_margin);
  if (!(above > 0.0) || !(dt > 0.0)) return speed;
  return std::max(speed, std::min(config.paused_step_descent_high_factor * speed, above / dt));
}

bool AccommodateLeg(const LegModel& leg, const JointAngleLevers& levers, double speed, double dt,
                    LegTerrainState& state, JointAngles& q, Vec3& p_BF) noexcept {
  if (state.support == Support::kLoaded) {
    state.mode = LegTerrainMode::kSupport;
    return false;
  }
  if (state.support == Support::kUnknown) return false;  // wait for a reading (the pause)
  state.mode = LegTerrainMode::kDescend;
  const double step = speed * dt;
  const Vec3 moved = MoveFoot(leg, levers, Vec3(0, 0, -step), q, p_BF);
  return moved.z() > -0.5 * step;  // it did not go down: the leg is as low as it gets
}

}  // namespace terrapod
