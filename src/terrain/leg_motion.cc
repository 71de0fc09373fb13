#include "terrapod/terrain/leg_motion.h"

#include <algorithm>
#include <cmath>

namespace terrapod {

Vec3 MoveFoot(const LegModel& leg, const JointAngleLevers& levers, const Vec3& delta,
              JointAngles& q, Vec3& p_BF) noexcept {
  const Vec3 before = p_BF;
  if (leg.joint_count == 3) {
    const IkResult ik = InverseKinematics(leg, p_BF + delta);
    q = ik.q;  // the nearest reachable point when the target is not
    p_BF = ik.p_BF;
  } else {
    // through the yaw and pitch joints, with the leg's current lever arms (eq. 11 with the
    // lever of the moment), a joint turning at most kMaxTurn per call
    const Mat3 J = FootJacobian(leg, q);
    constexpr double kMaxTurn = 0.05;  // rad
    auto turn = [&](double d, double lever, double fallback) {
      const double l = std::abs(lever) > 0.2 * std::abs(fallback) ? lever : fallback;
      return std::clamp(d / l, -kMaxTurn, kMaxTurn);
    };
    q[0] += turn(delta.x(), J(0, 0), levers.sign_alpha * levers.l_alpha);
    q[1] += turn(delta.z(), J(2, 1), levers.sign_beta * levers.l_beta);
    ClampToJointLimits(leg, q);
    p_BF = ForwardKinematics(leg, q);
  }
  return p_BF - before;
}

}  // namespace terrapod
