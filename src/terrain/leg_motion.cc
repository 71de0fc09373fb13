#include "terrapod/terrain/leg_motion.h"

namespace terrapod {

Vec3 MoveFoot(const LegModel& leg, const JointAngleLevers& levers, const Vec3& delta,
              JointAngles& q, Vec3& p_BF) noexcept {
  const Vec3 before = p_BF;
  if (leg.joint_count == 3) {
    const IkResult ik = InverseKinematics(leg, p_BF + delta);
    q = ik.q;  // the nearest reachable point when the target is not
    p_BF = ik.p_BF;
  } else {
    q[0] += levers.sign_alpha * delta.x() / levers.l_alpha;
    q[1] += levers.sign_beta * delta.z() / levers.l_beta;
    ClampToJointLimits(leg, q);
    p_BF = ForwardKinematics(leg, q);
  }
  return p_BF - before;
}

}  // namespace terrapod
