#include "terrapod/posture/posture_distance.h"

#include <gtest/gtest.h>

#include <random>

#include "posture/posture_test_support.h"

namespace terrapod {
namespace {

using testing::RandomPosture;
using testing::ShippedRobot;

TEST(PostureDistance, IsSumOfSquaredFootDistances) {  // eq. 1
  Posture p, q;
  p.leg_count = q.leg_count = 2;
  p.p_BF[0] = Vec3(0, 0, 0);
  q.p_BF[0] = Vec3(3, 4, 0);
  p.p_BF[1] = Vec3(1, 1, 1);
  q.p_BF[1] = Vec3(1, 1, 2);
  EXPECT_DOUBLE_EQ(Distance(p, q), 26.0);
  EXPECT_DOUBLE_EQ(Distance(p, p), 0.0);
}

TEST(PostureDistance, GradientMatchesFiniteDifferencesOfD) {  // eq. 4 against eq. 3
  for (const std::string& name : testing::ShippedRobotNames()) {
    const RobotModel robot = ShippedRobot(name);
    const Posture r = ReferencePosture(robot);
    std::mt19937 rng(21);
    for (int sample = 0; sample < 30; ++sample) {
      const Posture p = RandomPosture(robot, 0.5, rng).feet;
      const Vec6 g = DistanceGradient(p, r);
      const double h = 1e-6;
      for (int k = 0; k < kDofCount; ++k) {
        Vec6 plus = Vec6::Zero(), minus = Vec6::Zero();
        plus[k] = h;
        minus[k] = -h;
        const double numeric = (DistanceAfter(plus, p, r) - DistanceAfter(minus, p, r)) / (2 * h);
        EXPECT_NEAR(g[k], numeric, 1e-8) << name << " dof " << k;
      }
    }
  }
}

TEST(PostureDistance, RestrictedGradientIsTheFullOneWhenFeetKeepTheirY) {  // eq. 6
  const RobotModel robot = ShippedRobot("hexapod3");
  const Posture r = ReferencePosture(robot);
  std::mt19937 rng(4);
  for (int sample = 0; sample < 20; ++sample) {
    Posture p = RandomPosture(robot, 0.5, rng).feet;
    for (int i = 0; i < p.leg_count; ++i) p.p_BF[i].y() = r.p_BF[i].y();
    const Vec6 full = DistanceGradient(p, r);
    const Vec6 xz = DistanceGradientXZ(p, r);
    EXPECT_DOUBLE_EQ(xz[kY], 0.0);
    for (int k : {kX, kZ, kPhi, kTheta, kPsi}) EXPECT_NEAR(xz[k], full[k], 1e-12) << k;
  }
}

TEST(PostureDistance, JointAngleGradientApproximatesTheRestrictedOne) {  // eq. 12 against eq. 6
  const RobotModel robot = ShippedRobot("genghis2");
  const Posture r = ReferencePosture(robot);
  std::array<JointAngleLevers, kMaxLegs> levers{};
  for (int i = 0; i < robot.leg_count; ++i) levers[i] = LeversAtReference(robot.legs[i]);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> small(-0.05, 0.05);  // rad
  for (int sample = 0; sample < 20; ++sample) {
    std::array<double, kMaxLegs> alpha{}, beta{};
    Posture p = r;
    for (int i = 0; i < robot.leg_count; ++i) {
      alpha[i] = small(rng);
      beta[i] = small(rng);
      JointAngles q = robot.legs[i].q_reference;
      q[0] += levers[i].sign_alpha * alpha[i];
      q[1] += levers[i].sign_beta * beta[i];
      p.p_BF[i] = ForwardKinematics(robot.legs[i], q);
    }
    const Vec6 exact = DistanceGradientXZ(p, r);
    const Vec6 approx = DistanceGradientJointAngles(r, alpha, beta, levers);
    // first order: errors of the order of L * angle^2 per leg, times the lever arms
    for (int k = 0; k < kDofCount; ++k) {
      EXPECT_NEAR(approx[k], exact[k], 2e-3) << "dof " << k;
    }
  }
}

}  // namespace
}  // namespace terrapod
