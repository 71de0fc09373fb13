// The transformation T(Omega) that a conservative gesture applies to the configuration polygon,
// with Omega = (x, y, z, phi, theta, psi) as in the paper:
//   T(Omega) = Tz(z) Ty(y) Tx(x) Rz(phi) Ry(theta) Rx(psi),   q = T(Omega) p.
// The paper's eq. 2 prints only the z rotation; this is the full transformation.
#pragma once

#include <Eigen/Core>

#include "terrapod/model/robot_model.h"

namespace terrapod {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// Index of each degree of freedom in Omega, in the paper's order.
enum Dof : int {
  kX = 0,      // translation along the body's x axis
  kY = 1,      // translation along y
  kZ = 2,      // translation along z
  kPhi = 3,    // rotation about z (yaw)
  kTheta = 4,  // rotation about y (pitch)
  kPsi = 5,    // rotation about x (roll)
};
inline constexpr int kDofCount = 6;

// Rz(phi) Ry(theta) Rx(psi).
Mat3 RotationOf(const Vec6& omega);
// T(Omega) p.
Vec3 Transform(const Vec6& omega, const Vec3& p);
// The Omega whose T is q = R p + t (R a rotation matrix), with theta in [-pi/2, pi/2].
Vec6 OmegaOf(const Mat3& R, const Vec3& t);
// d q / d Omega_k at Omega = 0 for a foot at p (the paper's eq. 5).
Vec3 GestureDirection(int dof, const Vec3& p);

}  // namespace terrapod
