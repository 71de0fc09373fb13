#include "terrapod/model/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_robots.h"

namespace terrapod {
namespace {

using testing::RandomAnglesNearReference;
using testing::ShippedRobot;

class LegKinematics : public ::testing::TestWithParam<std::string> {
 protected:
  RobotModel robot_ = ShippedRobot(GetParam());
};

// Angles whose foot the inverse kinematics must find again: on the leg's knee branch and with
// the foot off the yaw axis (where the yaw angle is undefined).
bool OnSolvableBranch(const LegModel& leg, const JointAngles& q) {
  if (leg.joint_count == 3 && q[2] * leg.joints[2].axis.y() * leg.knee_sign <= 1e-3) return false;
  const Vec3 p_L = ForwardKinematics(leg, q) - leg.p_BM;
  return std::hypot(p_L.x(), p_L.y()) > 1e-3;
}

TEST_P(LegKinematics, InverseOfForwardIsIdentityOverTheWorkspace) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    for (int sample = 0; sample < 400; ++sample) {
      const JointAngles q = RandomAnglesNearReference(leg, 1.0, rng);
      if (!OnSolvableBranch(leg, q)) continue;
      const Vec3 p = ForwardKinematics(leg, q);
      const IkResult ik = InverseKinematics(leg, p);
      ASSERT_EQ(ik.status, IkStatus::kOk) << leg.name << " sample " << sample;
      EXPECT_LT((ForwardKinematics(leg, ik.q) - p).norm(), 1e-9) << leg.name;
      ++checked;
    }
  }
  EXPECT_GT(checked, robot_.leg_count * 200);
}

TEST_P(LegKinematics, ReferenceFootIsReachable) {
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    EXPECT_LT((ForwardKinematics(leg, leg.q_reference) - leg.p_BF_reference).norm(), 1e-9);
    EXPECT_EQ(InverseKinematics(leg, leg.p_BF_reference).status, IkStatus::kOk);
  }
}

// The links run from the mount to the foot, each as long as the robot file says.
TEST_P(LegKinematics, LinkEndsRunFromTheMountToTheFootLinkByLink) {
  std::mt19937 rng(3);
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    for (int sample = 0; sample < 50; ++sample) {
      const JointAngles q = RandomAnglesNearReference(leg, 1.0, rng);
      const auto ends = LinkEnds(leg, q);
      EXPECT_LT((ends[0] - leg.p_BM).norm(), 1e-12) << leg.name;
      EXPECT_LT((ends[leg.joint_count] - ForwardKinematics(leg, q)).norm(), 1e-12) << leg.name;
      for (int j = 0; j < leg.joint_count; ++j) {
        EXPECT_NEAR((ends[j + 1] - ends[j]).norm(), leg.links[j].length, 1e-12) << leg.name;
      }
    }
  }
}

TEST_P(LegKinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    for (int sample = 0; sample < 50; ++sample) {
      const JointAngles q = RandomAnglesNearReference(leg, 0.9, rng);
      const Mat3 J = FootJacobian(leg, q);
      for (int j = 0; j < 3; ++j) {
        Vec3 numeric = Vec3::Zero();
        if (j < leg.joint_count) {
          JointAngles plus = q, minus = q;
          plus[j] += h;
          minus[j] -= h;
          numeric = (ForwardKinematics(leg, plus) - ForwardKinematics(leg, minus)) / (2 * h);
        }
        EXPECT_LT((J.col(j) - numeric).norm(), 1e-7) << leg.name << " joint " << j;
      }
    }
  }
}

TEST_P(LegKinematics, UnreachablePointGivesNearestSolutionNeverNaN) {
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    // far beyond the leg's reach, straight out along the reference direction
    const Vec3 out = leg.p_BM + 10.0 * (leg.p_BF_reference - leg.p_BM);
    for (const Vec3& target : {out, leg.p_BM, Vec3(NAN, 0, 0), Vec3(INFINITY, 1, 2)}) {
      const IkResult ik = InverseKinematics(leg, target);
      EXPECT_NE(ik.status, IkStatus::kOk) << leg.name;
      for (int j = 0; j < leg.joint_count; ++j) {
        EXPECT_TRUE(std::isfinite(ik.q[j]));
        EXPECT_GE(ik.q[j], leg.joints[j].min_angle);
        EXPECT_LE(ik.q[j], leg.joints[j].max_angle);
      }
      EXPECT_TRUE(ik.p_BF.allFinite());
      EXPECT_LT((ik.p_BF - ForwardKinematics(leg, ik.q)).norm(), 1e-12);
    }
    // no sampled configuration gets closer to the far target than the returned one
    const IkResult ik = InverseKinematics(leg, out);
    std::mt19937 rng(3);
    for (int sample = 0; sample < 300; ++sample) {
      const Vec3 p = ForwardKinematics(leg, RandomAnglesNearReference(leg, 1.0, rng));
      EXPECT_LE((ik.p_BF - out).norm(), (p - out).norm() + 1e-9) << leg.name;
    }
  }
}

TEST_P(LegKinematics, JointLimitsAreRespected) {
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    // the reference foot swung about the yaw axis past the yaw range: in reach, beyond the limit
    const double beyond = leg.joints[0].max_angle + 0.3;
    JointAngles q = leg.q_reference;
    q[0] = beyond;
    const IkResult ik = InverseKinematics(leg, ForwardKinematics(leg, q));
    EXPECT_EQ(ik.status, IkStatus::kJointLimit) << leg.name;
    for (int j = 0; j < leg.joint_count; ++j) {
      EXPECT_GE(ik.q[j], leg.joints[j].min_angle);
      EXPECT_LE(ik.q[j], leg.joints[j].max_angle);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, LegKinematics,
                         ::testing::ValuesIn(testing::ShippedRobotNames()));

TEST(LegKinematicsXZ, TwoJointLegReachesTargetXAndZ) {
  const RobotModel robot = ShippedRobot("genghis2");
  std::mt19937 rng(8);
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    for (int sample = 0; sample < 100; ++sample) {
      const Vec3 target = ForwardKinematics(leg, RandomAnglesNearReference(leg, 0.5, rng));
      // start from the reference, as the balances would from a nearby command
      const IkResult ik = InverseKinematicsXZ(leg, target, leg.q_reference);
      ASSERT_EQ(ik.status, IkStatus::kOk);
      EXPECT_NEAR(ik.p_BF.x(), target.x(), 1e-6);
      EXPECT_NEAR(ik.p_BF.z(), target.z(), 1e-6);
    }
  }
}

}  // namespace
}  // namespace terrapod
