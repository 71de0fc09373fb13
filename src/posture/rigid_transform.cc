#include "terrapod/posture/rigid_transform.h"

#include <cmath>

#include <Eigen/Geometry>

namespace terrapod {

Mat3 RotationOf(const Vec6& omega) {
  return (Eigen::AngleAxisd(omega[kPhi], Vec3::UnitZ()) *
          Eigen::AngleAxisd(omega[kTheta], Vec3::UnitY()) *
          Eigen::AngleAxisd(omega[kPsi], Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 Transform(const Vec6& omega, const Vec3& p) {
  return RotationOf(omega) * p + omega.head<3>();
}

Vec6 OmegaOf(const Mat3& R, const Vec3& t) {
  Vec6 omega;
  omega.head<3>() = t;
  omega[kTheta] = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  omega[kPhi] = std::atan2(R(1, 0), R(0, 0));
  omega[kPsi] = std::atan2(R(2, 1), R(2, 2));
  return omega;
}

Vec3 GestureDirection(int dof, const Vec3& p) {
  switch (dof) {
    case kX:
      return Vec3::UnitX();
    case kY:
      return Vec3::UnitY();
    case kZ:
      return Vec3::UnitZ();
    case kPhi:
      return Vec3(-p.y(), p.x(), 0.0);
    case kTheta:
      return Vec3(p.z(), 0.0, -p.x());
    case kPsi:
      return Vec3(0.0, -p.z(), p.y());
  }
  return Vec3::Zero();
}

}  // namespace terrapod
