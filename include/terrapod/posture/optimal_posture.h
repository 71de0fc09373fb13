// The exact optimal posture (Definition 7) in closed form: the rigid transformation of the
// current configuration polygon that brings it closest to the reference posture, found by
// least-squares rigid registration (Kabsch). The oracle the balances are tested against, and a
// tool for users. Not for the real-time path (it uses an SVD).
#pragma once

#include "terrapod/posture/posture.h"
#include "terrapod/posture/rigid_transform.h"

namespace terrapod {

struct OptimalPosture {
  Posture posture;  // the feet of the optimal posture, body frame: R p_i + t
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec6 omega = Vec6::Zero();  // T(omega) = (R, t): the conservative gesture that reaches it
  double distance = 0.0;      // to the reference posture, m^2
};

OptimalPosture SolveOptimalPosture(const Posture& current, const Posture& reference);

}  // namespace terrapod
