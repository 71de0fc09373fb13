#include "terrapod/posture/balances.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace terrapod {
namespace {

// foot displacement of gesture `step` under the 2-joint restriction (eqs. 7 and 13): x and z
// only, with the reference's y (and, for theta, the reference's x and z as in eq. 13)
Vec3 RestrictedDisplacement(const Vec6& step, const Vec3& p, const Vec3& r, bool eq13) {
  const double lever_x = eq13 ? r.z() : p.z();
  const double lever_z = eq13 ? r.x() : p.x();
  return Vec3(step[kX] + lever_x * step[kTheta] - r.y() * step[kPhi], 0.0,
              step[kZ] + r.y() * step[kPsi] - lever_z * step[kTheta]);
}

// How much of the pitch joint's foot motion is vertical: near 0 when the leg stands straight
// down, where that joint can neither raise the body nor read the leg's load
double PitchLeverVerticalShare(const LegModel& leg, const JointAngles& q) {
  const Vec3 lever = FootJacobian(leg, q).col(1);
  const double norm = lever.norm();
  return norm > 0.0 ? std::abs(lever.z()) / norm : 1.0;
}

// The joint-angle balances take no 2-joint leg further toward vertical once it is within about
// 11 degrees of it (sin 11 degrees): there its load can no longer be read (a tenth of the lever
// at 6 degrees, so friction swamps the reading) and it holds the body up by friction alone. It
// costs 2 mm of reach (docs/walking-experiments.md, "Eighteenth session").
constexpr double kMinPitchLeverVerticalShare = 0.19;

}  // namespace

Balances::Balances(const RobotModel& robot, const BalanceConfig& config)
    : robot_(robot), config_(config), method_(config.method), reference_(ReferencePosture(robot)) {
  if (method_ == BalanceMethod::kAuto) {
    method_ = robot.HasTwoJointLegs() ? BalanceMethod::kJointAngles : BalanceMethod::kFull;
  }
  for (int i = 0; i < robot.leg_count; ++i) {
    if (method_ != BalanceMethod::kFull && robot.legs[i].joint_count != 2) {
      throw std::invalid_argument("the 2-joint balance variants need every leg to have 2 joints");
    }
    if (method_ == BalanceMethod::kFull && robot.legs[i].joint_count != 3) {
      throw std::invalid_argument("the six full balances need every leg to have 3 joints");
    }
    if (method_ != BalanceMethod::kFull) levers_[i] = LeversAtReference(robot.legs[i]);
  }
  yaw_levers_ = config.yaw_per_step_group ? StepGroupYawLevers(robot) : WholeBodyYawLevers(robot);
}

void Balances::YawPerStepGroup(const std::array<double, kMaxLegs>& d, Vec6& g) const noexcept {
  for (int i = 0; i < robot_.leg_count; ++i) {
    g[kPhi] -= 2.0 * (yaw_levers_[i] - reference_.p_BF[i].y()) * d[i];
  }
}

Vec6 Balances::Gradient(const PostureCommand& command, const Vec6& bias,
                        const LegMask& height_free) const noexcept {
  // The bias displaces the target (the paper: "a displacement of the target position"): the
  // reference posture is moved by the inverse of the body displacement asked for, so the
  // balances settle exactly that far from the optimal posture.
  Posture target = reference_;
  const bool eq13 = method_ == BalanceMethod::kJointAngles;
  if (method_ == BalanceMethod::kFull) {
    const Mat3 R = RotationOf(bias);
    for (int i = 0; i < robot_.leg_count; ++i) {
      target.p_BF[i] = R.transpose() * (reference_.p_BF[i] - bias.head<3>());
    }
  } else {
    for (int i = 0; i < robot_.leg_count; ++i) {
      const Vec3& r = reference_.p_BF[i];
      target.p_BF[i] = r - RestrictedDisplacement(bias, r, r, eq13);
    }
  }
  std::array<double, kMaxLegs> d{};  // each foot's offset along x from its target
  if (!eq13) {
    Posture feet = command.feet;
    for (int i = 0; i < robot_.leg_count; ++i) {
      if (height_free[i]) feet.p_BF[i].z() = target.p_BF[i].z();
    }
    Vec6 g = method_ == BalanceMethod::kFull ? DistanceGradient(feet, target)
                                             : DistanceGradientXZ(feet, target);
    if (config_.yaw_per_step_group) {
      for (int i = 0; i < robot_.leg_count; ++i) d[i] = feet.p_BF[i].x() - target.p_BF[i].x();
      YawPerStepGroup(d, g);
    }
    return g;
  }
  // eq. 12, with each foot's offset from the displaced target: d = L alpha + (r - target)
  std::array<double, kMaxLegs> alpha{}, beta{};
  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    const JointAngleLevers& l = levers_[i];
    const Vec3 shift = reference_.p_BF[i] - target.p_BF[i];
    alpha[i] = l.sign_alpha * (command.q[i][0] - leg.q_reference[0]) + shift.x() / l.l_alpha;
    beta[i] = height_free[i]
                  ? 0.0
                  : l.sign_beta * (command.q[i][1] - leg.q_reference[1]) + shift.z() / l.l_beta;
  }
  Vec6 g = DistanceGradientJointAngles(reference_, alpha, beta, levers_);
  if (config_.yaw_per_step_group) {
    for (int i = 0; i < robot_.leg_count; ++i) d[i] = levers_[i].l_alpha * alpha[i];
    YawPerStepGroup(d, g);
  }
  return g;
}

Mat6 Balances::Hessian(const PostureCommand& command, const LegMask& moves) const noexcept {
  // Gauss-Newton: 2 sum_i D_i^T D_i, D_i the 3x6 map from a gesture to foot i's displacement
  Mat6 h = Mat6::Zero();
  if (method_ == BalanceMethod::kFull) {
    // D_i = [I | G(p_i)] with G's columns the rotation directions of eq. 5, so H needs only
    // the count, sum and second moments of the moving feet
    double n = 0.0;
    Vec3 sum = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (int i = 0; i < robot_.leg_count; ++i) {
      if (!moves[i]) continue;
      const Vec3& p = command.feet.p_BF[i];
      n += 1.0;
      sum += p;
      second.noalias() += p * p.transpose();
    }
    const double x = sum.x(), y = sum.y(), z = sum.z();
    const Mat3& S = second;
    h.topLeftCorner<3, 3>() = n * Mat3::Identity();
    h.topRightCorner<3, 3>() << -y, z, 0, x, 0, -z, 0, -x, y;
    h.bottomLeftCorner<3, 3>() = h.topRightCorner<3, 3>().transpose();
    h.bottomRightCorner<3, 3>() << S(0, 0) + S(1, 1), -S(1, 2), -S(0, 2),  //
        -S(1, 2), S(0, 0) + S(2, 2), -S(0, 1),                             //
        -S(0, 2), -S(0, 1), S(1, 1) + S(2, 2);
    for (int i = 0; config_.yaw_per_step_group && i < robot_.leg_count; ++i) {
      if (!moves[i]) continue;
      const Vec3& p = command.feet.p_BF[i];
      Vec6 x_row;  // the gesture's x displacement of foot i (eq. 5)
      x_row << 1, 0, 0, -p.y(), p.z(), 0;
      AddYawPerStepGroup(i, x_row, h);
    }
    return 2.0 * h;
  }
  // 2-joint variants: D_i has only an x row and a z row (eqs. 7 and 13)
  const bool eq13 = method_ == BalanceMethod::kJointAngles;
  for (int i = 0; i < robot_.leg_count; ++i) {
    if (!moves[i]) continue;
    const Vec3& p = command.feet.p_BF[i];
    const Vec3& r = reference_.p_BF[i];
    Vec6 x_row, z_row;
    x_row << 1, 0, 0, -r.y(), eq13 ? r.z() : p.z(), 0;
    z_row << 0, 0, 1, 0, -(eq13 ? r.x() : p.x()), r.y();
    h.noalias() += x_row * x_row.transpose() + z_row * z_row.transpose();
    if (config_.yaw_per_step_group) AddYawPerStepGroup(i, x_row, h);
  }
  return 2.0 * h;
}

void Balances::AddYawPerStepGroup(int leg, const Vec6& x_row, Mat6& h) const noexcept {
  h.row(kPhi) -= (yaw_levers_[leg] - reference_.p_BF[leg].y()) * x_row.transpose();
}

Vec3 Balances::FootDisplacement(const Vec6& step, int leg,
                                const PostureCommand& command) const noexcept {
  const Vec3& p = command.feet.p_BF[leg];
  if (method_ == BalanceMethod::kFull) {  // eq. 5, summed over the six directions
    const double phi = step[kPhi], theta = step[kTheta], psi = step[kPsi];
    return step.head<3>() + Vec3(p.z() * theta - p.y() * phi, p.x() * phi - p.z() * psi,
                                 p.y() * psi - p.x() * theta);
  }
  return RestrictedDisplacement(step, p, reference_.p_BF[leg],
                                method_ == BalanceMethod::kJointAngles);
}

bool Balances::Apply(const PostureCommand& from, const Vec6& step, const LegMask& moves, double dt,
                     PostureCommand& to) const noexcept {
  to = from;
  const Mat3 R = RotationOf(step);
  for (int i = 0; i < robot_.leg_count; ++i) {
    if (!moves[i]) continue;
    const LegModel& leg = robot_.legs[i];
    const Vec3& p = from.feet.p_BF[i];
    JointAngles q = from.q[i];
    Vec3 foot;
    switch (method_) {
      case BalanceMethod::kFull: {
        const IkResult ik = InverseKinematics(leg, R * p + step.head<3>());
        if (ik.status != IkStatus::kOk) return false;
        q = ik.q;
        foot = ik.p_BF;
        break;
      }
      case BalanceMethod::kCartesianXZ: {
        const Vec3 target = p + RestrictedDisplacement(step, p, reference_.p_BF[i], false);
        const IkResult ik = InverseKinematicsXZ(leg, target, q);
        if (ik.status != IkStatus::kOk) return false;
        q = ik.q;
        foot = ik.p_BF;
        break;
      }
      default: {
        // eq. 11 backwards: foot displacement d, h -> joint angle change alpha, beta
        const Vec3 d = RestrictedDisplacement(step, p, reference_.p_BF[i], true);
        q[0] += levers_[i].sign_alpha * d.x() / levers_[i].l_alpha;
        q[1] += levers_[i].sign_beta * d.z() / levers_[i].l_beta;
        JointAngles limited = q;
        if (ClampToJointLimits(leg, limited)) return false;
        const double share = PitchLeverVerticalShare(leg, q);
        if (share < kMinPitchLeverVerticalShare &&
            share < PitchLeverVerticalShare(leg, from.q[i])) {
          return false;
        }
        foot = ForwardKinematics(leg, q);
        break;
      }
    }
    for (int j = 0; j < leg.joint_count; ++j) {
      if (std::abs(q[j] - from.q[i][j]) > leg.joints[j].max_speed * dt) return false;
    }
    to.q[i] = q;
    to.feet.p_BF[i] = foot;
  }
  return true;
}

BalanceTick Balances::Step(PostureCommand& command, const Vec6& bias, const LegMask& moves,
                           double dt, const LegMask& height_free) const noexcept {
  BalanceTick tick;
  const Vec6 safe_bias = bias.allFinite() ? bias : Vec6::Zero();
  tick.gradient = Gradient(command, safe_bias, height_free);
  Mat6 hessian = Hessian(command, moves);
  for (int k = 0; k < kDofCount; ++k) {
    if (hessian(k, k) < 1e-12) {  // no moving foot can act along this direction
      hessian.row(k).setZero();
      hessian.col(k).setZero();
      hessian(k, k) = 1.0;
      tick.gradient[k] = 0.0;
    }
  }
  if (config_.coupled) {
    // not symmetric with the yaw fitted per step group: LU rather than LDL^T
    tick.step = -dt * config_.rate.cwiseProduct(hessian.partialPivLu().solve(tick.gradient));
  } else {
    tick.step = -dt * config_.rate.cwiseProduct(tick.gradient.cwiseQuotient(hessian.diagonal()));
  }
  if (!tick.step.allFinite()) tick.step.setZero();
  // one speed limit for the whole gesture, so that far from the optimum the balances keep
  // their proportions (a straight path) instead of the fastest one running ahead
  double fastest = 0.0;
  for (int i = 0; i < robot_.leg_count; ++i) {
    if (moves[i]) fastest = std::max(fastest, FootDisplacement(tick.step, i, command).norm());
  }
  if (fastest > config_.max_foot_speed * dt) tick.step *= config_.max_foot_speed * dt / fastest;
  // a step that would push a leg past a limit is halved until it fits ...
  PostureCommand moved;
  const Vec6 wanted = tick.step;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (Apply(command, tick.step, moves, dt, moved)) {
      command = moved;
      return tick;
    }
    tick.step *= 0.5;
    tick.status = BalanceStatus::kReduced;
  }
  // ... else each balance acts alone if it can, so one leg at its limit stops only the balances
  // that would push it further
  tick.step.setZero();
  for (int k = 0; k < kDofCount; ++k) {
    if (wanted[k] == 0.0) continue;
    Vec6 alone = Vec6::Zero();
    alone[k] = wanted[k];
    if (Apply(command, alone, moves, dt, moved)) {
      command = moved;
      tick.step[k] = wanted[k];
    }
  }
  if (tick.step.isZero()) tick.status = BalanceStatus::kBlocked;
  return tick;
}

const char* ToString(BalanceMethod method) {
  switch (method) {
    case BalanceMethod::kAuto:
      return "auto";
    case BalanceMethod::kFull:
      return "full";
    case BalanceMethod::kCartesianXZ:
      return "cartesian-xz";
    case BalanceMethod::kJointAngles:
      return "joint-angles";
  }
  return "?";
}

}  // namespace terrapod
