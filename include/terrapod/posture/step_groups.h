// The yaw balance's lever on each foot's x offset, fitted step group by step group.
//
// The paper's yaw balance reads dD/dphi = -2 sum_i r_y,i d_i (eqs. 4 and 12), d_i a foot's
// offset along x from its target: the yaw of the least-squares rigid motion of all the feet. In
// a tripod gait the two step groups are half a stroke apart by design, and a hexapod's tripod
// has two feet on one side and one on the other, so a group whose feet are all offset by the
// same d reads as a yaw of the body. The body then yaws back and forth every half cycle (about
// 7 degrees peak to peak on genghis2) and each tripod's lone leg on its side is carried twice as
// far as its partners, which desynchronises the tripod and runs the lone legs out of reach
// first (docs/walking-experiments.md, "Twentieth session").
//
// Fitted per group (the legs every other one round the neighbour ring: the groups the token
// ring's default start makes step together), the measure is sum_G s_G phi_G, phi_G the rotation
// of the group's own least-squares rigid motion (x_G, phi_G) and s_G the sum of its feet's
// r_y^2: for a rigid motion of all the feet the same as the paper's, but blind to a group's
// common offset. It is linear in the offsets, so it comes down to a lever per leg. Where a
// group's feet stand symmetrically about the body's axis (a quadruped's diagonal pairs, an
// octopod's groups of four) the levers are the paper's r_y. The x balance keeps the paper's sum:
// fitting the advance as well made genghis2's feet chatter turning on the spot.
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"

namespace terrapod {

// Per leg, the lever l_i of the yaw balance's measure -2 sum_i l_i d_i.
using YawLevers = std::array<double, kMaxLegs>;

// The paper's: l_i = r_y of leg i's reference foot.
YawLevers WholeBodyYawLevers(const RobotModel& robot);

// Fitted per step group, for a robot with an even number of legs; the paper's otherwise, and
// for a group whose feet all stand at one lateral offset (it has no yaw of its own to fit).
YawLevers StepGroupYawLevers(const RobotModel& robot);

}  // namespace terrapod
