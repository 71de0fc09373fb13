#include "terrapod/terrain/ground_accommodation.h"

#include "terrapod/terrain/leg_motion.h"

namespace terrapod {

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
