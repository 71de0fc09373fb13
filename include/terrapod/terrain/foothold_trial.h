// A leading leg's foothold found well below the one its step left (down a step, into a ditch, or
// at the bottom of the leg's reach beyond an edge) is on trial until it has carried the body
// while the leg's neighbours stepped. Meanwhile ground accommodation keeps the leg pressed down
// even as its neighbours step (elsewhere a supporting leg is left alone then): on firm ground a
// foot that lost its load finds it again within a few millimetres. A leg that reaches its lowest
// position so has a failed foothold, like a search that found no ground: the paper's cliff or
// "patch of non-rigid ground" (a shin resting on an edge, ground that gives way).
//
// Reads:  the leg's state, whether its neighbours are stepping.
// Writes: the leg's trial state; on a failure, its mode (kFailed, so the movement level takes
//         the foot back to the ground it stepped from, once no neighbour is in the air for a
//         step: awaits_lift_back), its failure count, and its neighbours' steps still in the
//         air, taken back the same way at once.
#pragma once

#include <span>

#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

// The leg's step has just ended with the foot supported at p_BF: a foothold more than `depth`
// below the step's origin goes on trial.
void BeginFootholdTrial(LegTerrainState& leg, const Vec3& p_BF, double depth) noexcept;

// Called every tick for the leg, before its terrain mode is acted on: the trial ends in
// success once the neighbours have stepped and are down again.
void UpdateFootholdTrial(LegTerrainState& leg, bool neighbour_stepping) noexcept;

// What a failed foothold does: counted as a failure, the leg's step taken back, and its
// neighbours' steps still in the air taken back too (onto ground known to bear them: where
// they are going may be beyond the same edge), so the body gets its support back on that side.
void OnFootholdFailed(LegTerrainState& leg, std::span<const int> neighbours,
                      std::span<LegTerrainState> legs) noexcept;

}  // namespace terrapod
