// Ground accommodation (the paper's first leg positioning mechanism): a leg whose sensed load is
// null or too low is lowered; the z balance keeps the body height, and the "rivalry" between
// leg and body movements settles with every foot on the ground.
//
// Reads:  the leg's support reading.
// Writes: the leg's mode (support or descend) and, while it descends, its commanded foot.
//
// Where loads are read from motor current (valid only while the joint is still), a leg lowered
// by one step has no valid reading until it stops, so it descends in small steps with pauses,
// as on Genghis II; with foot switches or continuously read loads it descends smoothly.
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/posture_distance.h"
#include "terrapod/terrain/terrain_config.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

// How fast a leg is lowered now (m/s): at descent_speed; a stepping one on a robot that pauses
// for every load reading (`paused`) at paused_step_descent_speed, and faster while its foot
// (`p_BF`) is well above the foothold its step left (TerrainConfig), never below that margin.
double DescentSpeed(const TerrainConfig& config, bool paused, const LegTerrainState& state,
                    const Vec3& p_BF, double dt) noexcept;

// One tick for one leg, descending at `speed` (m/s). Returns true if the leg is at its lowest
// position and still without support (the cue for the foothold search).
bool AccommodateLeg(const LegModel& leg, const JointAngleLevers& levers, double speed, double dt,
                    LegTerrainState& state, JointAngles& q, Vec3& p_BF) noexcept;

}  // namespace terrapod
