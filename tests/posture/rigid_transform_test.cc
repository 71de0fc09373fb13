#include "terrapod/posture/rigid_transform.h"

#include <gtest/gtest.h>

#include <random>

namespace terrapod {
namespace {

TEST(RigidTransform, OmegaRoundTrips) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int sample = 0; sample < 200; ++sample) {
    Vec6 omega;
    for (int k = 0; k < 6; ++k) omega[k] = u(rng);
    omega[kTheta] *= 1.5;  // keep within (-pi/2, pi/2)
    const Vec6 back = OmegaOf(RotationOf(omega), omega.head<3>());
    EXPECT_LT((back - omega).norm(), 1e-12);
  }
}

TEST(RigidTransform, RotationOrderIsZThenYThenX) {
  Vec6 omega = Vec6::Zero();
  omega[kPhi] = M_PI / 2;  // about z
  omega[kPsi] = M_PI / 2;  // about x, applied first
  // Rz(90) Rx(90) y = Rz(90) z = z
  EXPECT_LT((Transform(omega, Vec3::UnitY()) - Vec3::UnitZ()).norm(), 1e-12);
}

TEST(RigidTransform, GestureDirectionsAreTheDerivativesAtZero) {  // eq. 5
  const Vec3 p(0.12, -0.2, -0.07);
  const double h = 1e-7;
  for (int k = 0; k < kDofCount; ++k) {
    Vec6 plus = Vec6::Zero(), minus = Vec6::Zero();
    plus[k] = h;
    minus[k] = -h;
    const Vec3 numeric = (Transform(plus, p) - Transform(minus, p)) / (2 * h);
    EXPECT_LT((GestureDirection(k, p) - numeric).norm(), 1e-8) << "dof " << k;
  }
}

}  // namespace
}  // namespace terrapod
