#include "terrapod/terrain/foothold_trial.h"

namespace terrapod {

void BeginFootholdTrial(LegTerrainState& leg, const Vec3& p_BF, double depth) noexcept {
  leg.on_trial = p_BF.z() < leg.step_origin.z() - depth;
  leg.trial_neighbours_lifted = false;
}

void UpdateFootholdTrial(LegTerrainState& leg, bool neighbour_stepping) noexcept {
  if (!leg.on_trial) return;
  if (neighbour_stepping) {
    leg.trial_neighbours_lifted = true;
  } else if (leg.trial_neighbours_lifted) {
    leg.on_trial = false;  // the neighbours have stepped and are down again: it bore the body
  }
}

void OnFootholdFailed(LegTerrainState& leg, std::span<const int> neighbours,
                      std::span<LegTerrainState> legs) noexcept {
  leg.on_trial = false;
  leg.searching = false;
  ++leg.foothold_failures;
  leg.mode = LegTerrainMode::kFailed;
  leg.stepping = true;  // the movement level undoes the step, onto its origin
  leg.awaits_lift_back = true;
  for (int j : neighbours) {
    LegTerrainState& other = legs[j];
    if (!other.stepping || other.mode != LegTerrainMode::kShift) continue;
    other.mode = LegTerrainMode::kFailed;  // not counted: their ground did not fail them
    other.lifting = false;
  }
}

}  // namespace terrapod
