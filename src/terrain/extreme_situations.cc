#include "terrapod/terrain/extreme_situations.h"

#include <algorithm>

namespace terrapod {

void UpdateExtremeBias(int leg_count, const TerrainConfig& config, double dt,
                       TerrainState& state) noexcept {
  bool reaching = false;
  for (int i = 0; i < leg_count; ++i) {
    const LegTerrainMode mode = state.legs[i].mode;
    reaching |= state.legs[i].searching || mode == LegTerrainMode::kFailed;
  }
  const double target = reaching ? -config.extreme_descent : 0.0;
  const double step = config.extreme_rate * dt;
  state.extreme_bias += std::clamp(target - state.extreme_bias, -step, step);
}

}  // namespace terrapod
