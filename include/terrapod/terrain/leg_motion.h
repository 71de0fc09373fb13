// Moving one foot by itself, as the leg positioning mechanisms do: a displacement in the body
// frame, through the inverse kinematics of a 3-joint leg, or through the joint-angle levers of
// a 2-joint leg (which moves its foot in x and z only, as the paper's eq. 11).
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/posture_distance.h"

namespace terrapod {

// Moves the foot at q (whose forward kinematics is p_BF) by `delta` (body frame, m) as far as
// the leg's workspace and joint limits allow. Returns the displacement achieved.
Vec3 MoveFoot(const LegModel& leg, const JointAngleLevers& levers, const Vec3& delta,
              JointAngles& q, Vec3& p_BF) noexcept;

}  // namespace terrapod
