// Extreme situations (a body positioning mechanism): when a leg positioning mechanism drives a
// leg to an extreme, move the body so the leg reaches farther: a leg at its lowest without
// support makes the body descend. (A leg at its highest while skipping an obstacle makes it
// rise: that part comes with leg collision avoidance, in the movement issue.)
//
// Reads:  the legs' terrain modes.
// Writes: the extreme bias on z, ramped at extreme_rate toward -extreme_descent while some leg
//         searches or failed to find ground, and back to zero otherwise.
#pragma once

#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

void UpdateExtremeBias(int leg_count, const TerrainConfig& config, double dt,
                       TerrainState& state) noexcept;

}  // namespace terrapod
