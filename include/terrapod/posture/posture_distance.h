// The distance between postures (eq. 1) and its gradient with respect to the conservative
// gesture Omega (eq. 4), plus the restricted forms the paper uses for 2-joint legs (eqs. 6, 12).
#pragma once

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/posture/posture.h"
#include "terrapod/posture/rigid_transform.h"

namespace terrapod {

// D_{P,Q} = sum_i |p_i - q_i|^2 (eq. 1).
double Distance(const Posture& p, const Posture& q);

// D(Omega) = sum_i |T(Omega) p_i - r_i|^2 (eq. 3): the distance to the reference r after the
// gesture Omega is applied to p.
double DistanceAfter(const Vec6& omega, const Posture& p, const Posture& r);

// dD/dOmega at Omega = 0 (eq. 4). It vanishes at the optimal posture.
Vec6 DistanceGradient(const Posture& p, const Posture& r);

// Eq. 6: the gradient when feet move only in x and z (p_y held at r_y), as for 2-joint legs.
// The y component is zero.
Vec6 DistanceGradientXZ(const Posture& p, const Posture& r);

// One leg's lever arms for the joint-angle approximations of eq. 11 (d = L_alpha alpha,
// h = L_beta beta): L_alpha = |dp_x/dq_yaw| and L_beta = |dp_z/dq_pitch| at the reference
// posture, and the signs that make alpha positive forward and beta positive upward. The paper
// takes one L (legs nearly horizontal and orthogonal); these are its exact first-order values.
struct JointAngleLevers {
  double l_alpha = 0.0;
  double l_beta = 0.0;
  double sign_alpha = 1.0;
  double sign_beta = 1.0;
};
JointAngleLevers LeversAtReference(const LegModel& leg);

// Eq. 12: the gradient from joint-angle offsets alone, alpha_i, beta_i being the paper's angles
// (zero in the reference posture). Note: the paper prints the phi component as
// +2L sum r_y alpha; substituting eq. 11 into eq. 6 gives -2L sum r_y alpha, used here.
Vec6 DistanceGradientJointAngles(const Posture& r, const std::array<double, kMaxLegs>& alpha,
                                 const std::array<double, kMaxLegs>& beta,
                                 const std::array<JointAngleLevers, kMaxLegs>& levers);

}  // namespace terrapod
