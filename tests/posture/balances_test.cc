// The six full balances on 3-joint robots (eqs. 4-5): they reach the exact optimal posture by
// conservative gestures alone.
#include "terrapod/posture/balances.h"

#include <gtest/gtest.h>

#include <random>

#include "posture/posture_test_support.h"

namespace terrapod {
namespace {

using testing::AllLegs;
using testing::PolygonDeformation;
using testing::RandomPosture;
using testing::ShippedRobot;

constexpr double kDt = 0.001;  // s
// Stated tolerances: every foot within 0.1 mm of the closed-form optimum after 5 s; the
// configuration polygon kept to within 1 micrometre all along.
constexpr double kOptimumTolerance = 1e-4;  // m
constexpr double kPolygonTolerance = 1e-6;  // m

class FullBalances : public ::testing::TestWithParam<std::string> {
 protected:
  RobotModel robot_ = ShippedRobot(GetParam());
  Balances balances_{robot_, BalanceConfig{}};
  Balances coupled_{robot_, [] {
                      BalanceConfig config;
                      config.coupled = true;
                      return config;
                    }()};
};

TEST_P(FullBalances, SelectedForThreeJointLegs) {
  EXPECT_EQ(balances_.method(), BalanceMethod::kFull);
}

TEST_P(FullBalances, ConvergeToTheClosedFormOptimumKeepingThePolygon) {
  for (const Balances* balances : {&balances_, &coupled_}) {
    std::mt19937 rng(2024);
    for (int sample = 0; sample < 25; ++sample) {
      // every joint up to a fifth of its half range off the reference: feet several cm away
      PostureCommand command = RandomPosture(robot_, 0.2, rng);
      const Posture initial = command.feet;
      const OptimalPosture oracle = SolveOptimalPosture(initial, balances_.reference());
      double previous_distance = Distance(command.feet, balances_.reference());
      double worst_deformation = 0.0;
      bool blocked = false;
      for (int tick = 0; tick < 5000; ++tick) {
        const BalanceTick t = balances->Step(command, Vec6::Zero(), AllLegs(robot_), kDt);
        blocked |= t.status == BalanceStatus::kBlocked;
        const double distance = Distance(command.feet, balances_.reference());
        ASSERT_LE(distance, previous_distance + 1e-12) << "D went up at tick " << tick;
        previous_distance = distance;
        worst_deformation = std::max(worst_deformation, PolygonDeformation(initial, command.feet));
      }
      EXPECT_LT(worst_deformation, kPolygonTolerance) << "sample " << sample;
      EXPECT_FALSE(blocked) << "sample " << sample;
      for (int i = 0; i < robot_.leg_count; ++i) {
        EXPECT_LT((command.feet.p_BF[i] - oracle.posture.p_BF[i]).norm(), kOptimumTolerance)
            << "sample " << sample << " leg " << i + 1;
      }
      EXPECT_NEAR(Distance(command.feet, balances_.reference()), oracle.distance, 1e-8);
    }
  }
}

TEST_P(FullBalances, ConstantBiasOnXMovesTheBodySteadilyForward) {
  PostureCommand command = testing::CommandFromAngles(robot_, [&] {
    std::array<JointAngles, kMaxLegs> q{};
    for (int i = 0; i < robot_.leg_count; ++i) q[i] = robot_.legs[i].q_reference;
    return q;
  }());
  const Posture initial = command.feet;
  Vec6 bias = Vec6::Zero();
  bias[kX] = 0.01;  // ask for the body 1 cm ahead of its optimal posture
  double previous_x = 0.0;
  for (int tick = 0; tick < 3000; ++tick) {
    balances_.Step(command, bias, AllLegs(robot_), kDt);
    const Vec6 body = testing::BodyPoseInWorld(initial, command.feet);
    ASSERT_GE(body[kX], previous_x - 1e-12) << "the body went back at tick " << tick;
    previous_x = body[kX];
  }
  const Vec6 body = testing::BodyPoseInWorld(initial, command.feet);
  EXPECT_NEAR(body[kX], 0.01, 1e-5);
  for (int k : {kY, kZ, kPhi, kTheta, kPsi}) EXPECT_NEAR(body[k], 0.0, 1e-6) << k;
}

TEST_P(FullBalances, BiasOnZRaisesTheBody) {
  PostureCommand command = testing::CommandFromAngles(robot_, [&] {
    std::array<JointAngles, kMaxLegs> q{};
    for (int i = 0; i < robot_.leg_count; ++i) q[i] = robot_.legs[i].q_reference;
    return q;
  }());
  const Posture initial = command.feet;
  Vec6 bias = Vec6::Zero();
  bias[kZ] = 0.01;
  for (int tick = 0; tick < 3000; ++tick) balances_.Step(command, bias, AllLegs(robot_), kDt);
  EXPECT_NEAR(testing::BodyPoseInWorld(initial, command.feet)[kZ], 0.01, 1e-5);
}

TEST_P(FullBalances, LegsNotSupportingAreLeftAlone) {
  std::mt19937 rng(6);
  PostureCommand command = RandomPosture(robot_, 0.3, rng);
  const PostureCommand before = command;
  LegMask moves = AllLegs(robot_);
  moves[0] = false;
  for (int tick = 0; tick < 200; ++tick) balances_.Step(command, Vec6::Zero(), moves, kDt);
  EXPECT_EQ(command.q[0], before.q[0]);
  EXPECT_GT((command.feet.p_BF[1] - before.feet.p_BF[1]).norm(), 1e-4);
}

TEST_P(FullBalances, StepsRespectServoSpeedAndJointLimits) {
  std::mt19937 rng(12);
  PostureCommand command = RandomPosture(robot_, 0.6, rng);
  for (int tick = 0; tick < 2000; ++tick) {
    const PostureCommand before = command;
    balances_.Step(command, Vec6::Zero(), AllLegs(robot_), kDt);
    for (int i = 0; i < robot_.leg_count; ++i) {
      const LegModel& leg = robot_.legs[i];
      for (int j = 0; j < leg.joint_count; ++j) {
        ASSERT_LE(std::abs(command.q[i][j] - before.q[i][j]),
                  leg.joints[j].max_speed * kDt + 1e-12);
        ASSERT_GE(command.q[i][j], leg.joints[j].min_angle);
        ASSERT_LE(command.q[i][j], leg.joints[j].max_angle);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeJointRobots, FullBalances,
                         ::testing::Values("hexapod3", "quadruped3"));

// The full balances read per step group: hexapod3's tripod 1, 4, 5 offset 2 cm forward
// together reads as an advance and no yaw (the paper's sums: a yaw too); a rigid yaw of all the
// feet reads as the paper's does.
TEST(FullBalancesPerStepGroup, ATripodOffsetTogetherReadsAsNoYawARigidYawAsThePapers) {
  const RobotModel robot = ShippedRobot("hexapod3");
  BalanceConfig per_group;
  per_group.yaw_per_step_group = true;
  const Balances paper(robot, BalanceConfig{});
  const Balances fitted(robot, per_group);
  PostureCommand tripod, yawed;
  tripod.feet = yawed.feet = paper.reference();
  for (int i : {0, 3, 4}) tripod.feet.p_BF[i].x() += 0.02;
  const Mat3 R = RotationOf((Vec6() << 0, 0, 0, 0.05, 0, 0).finished());
  for (int i = 0; i < robot.leg_count; ++i) yawed.feet.p_BF[i] = R * yawed.feet.p_BF[i];
  EXPECT_GT(std::abs(paper.Gradient(tripod)[kPhi]), 1e-3);
  EXPECT_NEAR(fitted.Gradient(tripod)[kPhi], 0.0, 1e-12);
  EXPECT_NEAR(fitted.Gradient(tripod)[kX], paper.Gradient(tripod)[kX], 1e-12);
  EXPECT_NEAR(fitted.Gradient(yawed)[kPhi], paper.Gradient(yawed)[kPhi], 1e-9);
  EXPECT_GT(std::abs(paper.Gradient(yawed)[kPhi]), 1e-3);
}

TEST(Balances, FullVariantRefusesTwoJointLegs) {
  BalanceConfig config;
  config.method = BalanceMethod::kFull;
  EXPECT_THROW(Balances(ShippedRobot("genghis2"), config), std::invalid_argument);
}

}  // namespace
}  // namespace terrapod
