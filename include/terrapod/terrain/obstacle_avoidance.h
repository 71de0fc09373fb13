// Obstacle avoidance (a body positioning mechanism): a contact on the front or the lower part
// of the body raises the body for a while, and tilts it up on the side of the contact (the
// front for the bumper and the front third of the belly, the rear for the rear third).
//
// Reads:  the body contact sensors, the time since the last contact.
// Writes: the obstacle bias (z and pitch) and that time.
#pragma once

#include "terrapod/posture/rigid_transform.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

void UpdateObstacleBias(const SensorFrame& frame, const TerrainConfig& config, double dt,
                        TerrainState& state) noexcept;

}  // namespace terrapod
