// Foothold searching (the paper's second leg positioning mechanism): a leg that reaches its
// lowest position without support searches around that position with progressively wider
// horizontal movements until it finds ground, and after a bounded search reports failure.
//
// Reads:  the leg's state (where the search began, how far it got), where the foot really is.
// Writes: the leg's commanded foot, lifted and moved to the next exploratory position, from
//         which ground accommodation lowers it again; the failure count.
//
// Exploratory positions alternate forward and back (and, for 3-joint legs, outward), each
// search_step farther than the one before: +1, -1, out 1, +2, -2, out 2, ... steps. One the
// foot is stopped on the way to (the face below a cliff's edge, a riser) counts as tried.
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/posture_distance.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

// The k-th exploratory offset (k = 1, 2, ...) from the search origin, body frame.
Vec3 SearchOffset(const LegModel& leg, const TerrainConfig& config, int k) noexcept;

// Starts a search from where the foot hangs now.
void BeginSearch(const LegModel& leg, const TerrainConfig& config, LegTerrainState& state,
                 const Vec3& p_BF) noexcept;

// Called when a search descent reached the lowest position again: go on to the next position,
// or give up (mode kFailed, failure counted) when all have been tried.
void NextSearchPosition(const LegModel& leg, const TerrainConfig& config,
                        LegTerrainState& state) noexcept;

// One tick of moving toward the current exploratory position; when there, the leg descends
// again (mode kDescend, searching). `measured` is where the foot is (body frame, from the joint
// sensors): a foot that lags its command across by more than search_lag has met something,
// and the position is given up for the next one. Either way the command is brought back over
// the real foot before the descent, so the foot does not press against what stopped it.
void MoveToSearchPosition(const LegModel& leg, const JointAngleLevers& levers,
                          const TerrainConfig& config, double dt, const Vec3& measured,
                          LegTerrainState& state, JointAngles& q, Vec3& p_BF) noexcept;

}  // namespace terrapod
