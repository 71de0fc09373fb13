// The five balances of a 2-joint robot (Genghis II): the paper's approximate conservative
// gestures, on the joint angles (eqs. 11-13) and in x-z (eqs. 6-7). A 2-joint foot moves on a
// sphere, so every gesture also drifts it sideways; these tests state how far that deforms the
// configuration polygon.
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "posture/posture_test_support.h"
#include "terrapod/posture/balances.h"

namespace terrapod {
namespace {

using testing::AllLegs;
using testing::PolygonDeformation;
using testing::RandomPosture;
using testing::ShippedRobot;

constexpr double kDt = 0.001;

// The x-z part of D: what the 2-joint balances can reduce.
double RestrictedDistance(const Posture& p, const Posture& r) {
  double d = 0.0;
  for (int i = 0; i < p.leg_count; ++i) {
    d += std::pow(p.p_BF[i].x() - r.p_BF[i].x(), 2) + std::pow(p.p_BF[i].z() - r.p_BF[i].z(), 2);
  }
  return d;
}

struct RunResult {
  Posture initial;
  Posture final;
  double deformation = 0.0;  // largest change of a foot-to-foot distance along the way, m
  Vec6 final_gradient = Vec6::Zero();
};

RunResult RunBalances(const Balances& balances, PostureCommand command, int ticks) {
  RunResult result;
  result.initial = command.feet;
  LegMask all{};
  for (int i = 0; i < command.feet.leg_count; ++i) all[i] = true;
  for (int tick = 0; tick < ticks; ++tick) {
    balances.Step(command, Vec6::Zero(), all, kDt);
    result.deformation =
        std::max(result.deformation, PolygonDeformation(result.initial, command.feet));
  }
  result.final = command.feet;
  result.final_gradient = balances.Gradient(command);
  return result;
}

// Every foot moved from the reference by `offset` along x (through the yaw joint) or z (pitch).
PostureCommand UniformOffset(const RobotModel& robot, double dx, double dz) {
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) {
    const JointAngleLevers levers = LeversAtReference(robot.legs[i]);
    q[i] = robot.legs[i].q_reference;
    q[i][0] += levers.sign_alpha * dx / levers.l_alpha;
    q[i][1] += levers.sign_beta * dz / levers.l_beta;
  }
  return testing::CommandFromAngles(robot, q);
}

using Variant = std::tuple<BalanceMethod, bool>;  // method, coupled

class TwoJointBalances : public ::testing::TestWithParam<Variant> {
 protected:
  TwoJointBalances() {
    config_.method = std::get<0>(GetParam());
    config_.coupled = std::get<1>(GetParam());
  }
  RobotModel robot_ = ShippedRobot("genghis2");
  BalanceConfig config_;
};

// A tripod (legs 1, 4, 5: two feet on the left, one on the right) offset 2 cm forward together,
// as the swinging tripod's feet are. The paper's sums read it as a yaw as well as an advance;
// read per step group, as an advance alone, as large as the paper's.
TEST(TwoJointBalancesPerStepGroup, ATripodOffsetTogetherReadsAsAnAdvanceAndNoYaw) {
  const RobotModel robot = ShippedRobot("genghis2");
  std::array<JointAngles, kMaxLegs> q{};
  for (int i = 0; i < robot.leg_count; ++i) {
    const JointAngleLevers levers = LeversAtReference(robot.legs[i]);
    q[i] = robot.legs[i].q_reference;
    if (i == 0 || i == 3 || i == 4) q[i][0] += levers.sign_alpha * 0.02 / levers.l_alpha;
  }
  const PostureCommand command = testing::CommandFromAngles(robot, q);
  BalanceConfig per_group;
  per_group.yaw_per_step_group = true;
  const Vec6 paper = Balances(robot, BalanceConfig{}).Gradient(command);
  const Vec6 fitted = Balances(robot, per_group).Gradient(command);
  EXPECT_GT(std::abs(paper[kPhi]), 1e-3);
  EXPECT_NEAR(fitted[kPhi], 0.0, 1e-12);
  EXPECT_NEAR(fitted[kX], paper[kX], 1e-12);
  EXPECT_GT(fitted[kX], 0.1);  // 2 * 3 feet * 2 cm
}

TEST(TwoJointBalancesSelection, GenghisUsesTheJointAngleApproximations) {
  const Balances balances(ShippedRobot("genghis2"), BalanceConfig{});
  EXPECT_EQ(balances.method(), BalanceMethod::kJointAngles);
}

TEST_P(TwoJointBalances, DriveTheirGradientToZeroAndApproachTheReference) {
  const Balances balances(robot_, config_);
  std::mt19937 rng(77);
  for (int sample = 0; sample < 20; ++sample) {
    const RunResult r = RunBalances(balances, RandomPosture(robot_, 0.25, rng), 4000);
    EXPECT_LT(RestrictedDistance(r.final, balances.reference()),
              RestrictedDistance(r.initial, balances.reference()))
        << "sample " << sample;
    for (int k = 0; k < kDofCount; ++k) {
      EXPECT_NEAR(r.final_gradient[k], 0.0, 1e-6) << "sample " << sample << " dof " << k;
    }
  }
}

// From every foot 2 cm ahead of (or above) the reference, the balances reach the reference
// posture itself. The polygon then changes by exactly what separates the two postures, the
// sideways drift of the feet on their spheres (5.3 mm for x, 45.7 mm for z on genghis2).
// Coupled balances never deform it more than that on the way; independent ones overshoot in
// pitch when correcting x (their x and theta balances pull on the same feet): stated bound,
// 3.5 times the unavoidable drift (measured 16.2 mm against 5.3 mm).
TEST_P(TwoJointBalances, UniformOffsetsReachTheReferenceWithTheUnavoidableDrift) {
  const Balances balances(robot_, config_);
  for (const auto& [dx, dz] : {std::pair{0.02, 0.0}, std::pair{0.0, 0.02}}) {
    const RunResult r = RunBalances(balances, UniformOffset(robot_, dx, dz), 4000);
    EXPECT_LT(Distance(r.final, balances.reference()), 1e-10) << dx << " " << dz;
    const double drift = PolygonDeformation(r.initial, balances.reference());
    const double allowed = config_.coupled ? 1.0 : 3.5;
    EXPECT_LE(r.deformation, allowed * drift + 1e-6) << dx << " " << dz;
  }
}

// Random postures, every joint up to a quarter of its half range off the reference (about 10
// degrees of yaw and 18 of pitch). Stated bounds on the largest change of a foot-to-foot
// distance while the balances run to equilibrium: 4 cm on the joint angles (measured 33.9 mm),
// 6 cm in x-z (measured 52.6 mm), mostly the sideways drift of the feet under the z and psi
// gestures and the missing y motion of the phi gesture.
TEST_P(TwoJointBalances, DeformThePolygonByAStatedBound) {
  const Balances balances(robot_, config_);
  std::mt19937 rng(78);
  double worst = 0.0;
  for (int sample = 0; sample < 20; ++sample) {
    worst =
        std::max(worst, RunBalances(balances, RandomPosture(robot_, 0.25, rng), 4000).deformation);
  }
  RecordProperty("worst_deformation_mm", std::to_string(worst * 1000));
  EXPECT_LT(worst, config_.method == BalanceMethod::kJointAngles ? 0.04 : 0.06);
}

// A 2-joint leg near straight down can neither raise the body (its pitch servo's lever on a
// vertical force is almost nil) nor read its load: no gesture takes it further toward vertical
// once its pitch lever is within about 11 degrees of horizontal. Every leg at -82 degrees (8
// off vertical) and a bias asking the body 5 cm up, beyond what straight legs give: no leg
// goes lower (without the bound they end at the joint limit, -100); a bias asking the body down
// is answered, and at the reference pitch one asking it up is.
TEST(TwoJointBalancesNearVertical, NoGestureTakesALegFurtherTowardVertical) {
  const RobotModel robot = ShippedRobot("genghis2");
  const Balances balances(robot, BalanceConfig{});
  const auto body_z_after = [&](double pitch_deg, double bias_z, double& lowest_pitch) {
    std::array<JointAngles, kMaxLegs> q{};
    for (int i = 0; i < robot.leg_count; ++i) {
      q[i] = robot.legs[i].q_reference;
      q[i][1] = pitch_deg * M_PI / 180.0;
    }
    PostureCommand command = testing::CommandFromAngles(robot, q);
    const Posture initial = command.feet;
    Vec6 bias = Vec6::Zero();
    bias[kZ] = bias_z;
    lowest_pitch = q[0][1];
    for (int tick = 0; tick < 3000; ++tick) {
      balances.Step(command, bias, AllLegs(robot), kDt);
      for (int i = 0; i < robot.leg_count; ++i) {
        lowest_pitch = std::min(lowest_pitch, command.q[i][1]);
      }
    }
    return testing::BodyPoseInWorld(initial, command.feet)[kZ];
  };
  double lowest = 0.0;
  body_z_after(-82.0, 0.05, lowest);  // a target beyond straight down
  EXPECT_GE(lowest, -82.0 * M_PI / 180.0 - 1e-9);
  EXPECT_LT(body_z_after(-82.0, -0.01, lowest), -0.005);  // away from vertical: allowed
  const double reference_deg = robot.legs[0].q_reference[1] * 180.0 / M_PI;
  EXPECT_GT(body_z_after(reference_deg, 0.01, lowest), 0.005);
}

INSTANTIATE_TEST_SUITE_P(Variants, TwoJointBalances,
                         ::testing::Combine(::testing::Values(BalanceMethod::kJointAngles,
                                                              BalanceMethod::kCartesianXZ),
                                            ::testing::Bool()),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return std::string(std::get<0>(info.param) == BalanceMethod::kJointAngles
                                                  ? "JointAngles"
                                                  : "CartesianXZ") +
                                  (std::get<1>(info.param) ? "Coupled" : "Independent");
                         });

}  // namespace
}  // namespace terrapod
