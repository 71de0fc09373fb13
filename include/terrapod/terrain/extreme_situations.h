// Extreme situations (a body positioning mechanism): when a leg positioning mechanism drives a
// leg to an extreme, move the body so the leg reaches farther: a leg at its lowest without
// support makes the body descend; a leg at its highest while skipping an obstacle makes it
// rise.
//
// Reads:  the legs' terrain modes and where they are mounted.
// Writes: the extreme bias, ramped at extreme_rate (m/s, and the same in rad/s for the tilt)
//         toward a descent of extreme_descent and a tilt of extreme_tilt down toward the legs
//         that search or failed to find ground; toward a rise of extreme_descent while a
//         skipping leg is at its highest; back to zero when neither.
#pragma once

#include "terrapod/model/robot_model.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

void UpdateExtremeBias(const RobotModel& robot, const TerrainConfig& config, double dt,
                       TerrainState& state) noexcept;

}  // namespace terrapod
