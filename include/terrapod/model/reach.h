// How far a robot's feet reach, from its kinematics alone: what terrain its geometry allows,
// before any controller is involved.
#pragma once

#include "terrapod/model/robot_model.h"

namespace terrapod {

// How far below its mount each leg can put its foot, the least of them (m): from the reference
// foot straight down until the leg cannot follow.
double DeepestReach(const RobotModel& robot);

// How far past the body's front face a front leg can put its foot at `height` (m) above the
// ground the other feet stand on, the body level at its reference height: the farthest of the
// front legs, searching forward from the mount, the foot as far out to the side as at the
// reference. Negative if the foot stays behind the face; NaN if no front leg reaches that
// height ahead of its mount at all.
double FrontReachPastBody(const RobotModel& robot, double height);

// How far every foot can move along x, ahead of and behind its reference foot, at the
// reference height (a 2-joint leg's foot following its arc): the least over the legs and the
// two directions (m). What bounds the default stroke (size_scaling.h).
double StrokeReach(const RobotModel& robot);

// The share of StrokeReach a foot is taken to comfortably reach: a margin for the body's sway as
// it walks. The default stroke is kept within it, and a step undone at an inversion goes back
// to its foothold only if that lies within it (movement_level.h).
inline constexpr double kStrokeReachFraction = 0.8;

}  // namespace terrapod
