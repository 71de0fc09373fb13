#include "terrapod/posture/posture_distance.h"

#include <cmath>

namespace terrapod {

Posture ReferencePosture(const RobotModel& robot) {
  Posture r;
  r.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) r.p_BF[i] = robot.legs[i].p_BF_reference;
  return r;
}

double Distance(const Posture& p, const Posture& q) {
  double d = 0.0;
  for (int i = 0; i < p.leg_count; ++i) d += (p.p_BF[i] - q.p_BF[i]).squaredNorm();
  return d;
}

double DistanceAfter(const Vec6& omega, const Posture& p, const Posture& r) {
  const Mat3 R = RotationOf(omega);
  double d = 0.0;
  for (int i = 0; i < p.leg_count; ++i) {
    d += (R * p.p_BF[i] + omega.head<3>() - r.p_BF[i]).squaredNorm();
  }
  return d;
}

Vec6 DistanceGradient(const Posture& p, const Posture& r) {
  Vec6 g = Vec6::Zero();
  for (int i = 0; i < p.leg_count; ++i) {
    const Vec3& pi = p.p_BF[i];
    const Vec3& ri = r.p_BF[i];
    g.head<3>() += pi - ri;
    g[kPhi] += ri.x() * pi.y() - ri.y() * pi.x();
    g[kTheta] += ri.z() * pi.x() - ri.x() * pi.z();
    g[kPsi] += ri.y() * pi.z() - ri.z() * pi.y();
  }
  return 2.0 * g;
}

Vec6 DistanceGradientXZ(const Posture& p, const Posture& r) {
  Vec6 g = Vec6::Zero();
  for (int i = 0; i < p.leg_count; ++i) {
    const Vec3& pi = p.p_BF[i];
    const Vec3& ri = r.p_BF[i];
    g[kX] += pi.x() - ri.x();
    g[kZ] += pi.z() - ri.z();
    g[kPhi] += ri.y() * (ri.x() - pi.x());
    g[kTheta] += ri.z() * pi.x() - ri.x() * pi.z();
    g[kPsi] += ri.y() * (pi.z() - ri.z());
  }
  return 2.0 * g;
}

JointAngleLevers LeversAtReference(const LegModel& leg) {
  const Mat3 J = FootJacobian(leg, leg.q_reference);
  JointAngleLevers l;
  l.l_alpha = std::abs(J(0, 0));
  l.l_beta = std::abs(J(2, 1));
  l.sign_alpha = J(0, 0) >= 0 ? 1.0 : -1.0;
  l.sign_beta = J(2, 1) >= 0 ? 1.0 : -1.0;
  return l;
}

Vec6 DistanceGradientJointAngles(const Posture& r, const std::array<double, kMaxLegs>& alpha,
                                 const std::array<double, kMaxLegs>& beta,
                                 const std::array<JointAngleLevers, kMaxLegs>& levers) {
  Vec6 g = Vec6::Zero();
  for (int i = 0; i < r.leg_count; ++i) {
    const Vec3& ri = r.p_BF[i];
    const double d = levers[i].l_alpha * alpha[i];  // eq. 11
    const double h = levers[i].l_beta * beta[i];
    g[kX] += d;
    g[kZ] += h;
    g[kPhi] -= ri.y() * d;
    g[kTheta] += ri.z() * d - ri.x() * h;
    g[kPsi] += ri.y() * h;
  }
  return 2.0 * g;
}

}  // namespace terrapod
