#include "terrapod/posture/rigid_transform.h"

#include <algorithm>
#include <cmath>

namespace terrapod {

Mat3 RotationOf(const Vec6& omega) {
  const double cz = std::cos(omega[kPhi]), sz = std::sin(omega[kPhi]);
  const double cy = std::cos(omega[kTheta]), sy = std::sin(omega[kTheta]);
  const double cx = std::cos(omega[kPsi]), sx = std::sin(omega[kPsi]);
  Mat3 R;  // Rz(phi) Ry(theta) Rx(psi), multiplied out
  R << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return R;
}

Vec3 Transform(const Vec6& omega, const Vec3& p) { return RotationOf(omega) * p + omega.head<3>(); }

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
