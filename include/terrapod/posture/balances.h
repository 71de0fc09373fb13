// The six balances of the proprioceptive level (the paper's "Executing conservative gestures").
//
// Reads:  the commanded posture (joint angles and feet, body frame), the reference posture, and
//         a bias per degree of freedom from the levels above.
// Writes: new commanded joint angles and feet for the legs it is allowed to move (the
//         supporting legs), displaced by one small conservative gesture.
//
// Each balance watches one component g_k of the distance gradient and moves the feet a small
// step along its gesture direction, downhill. The step is g_k scaled by the balance's own
// curvature (a Jacobi-preconditioned gradient step, so `rate` is a rate in 1/s whatever the
// robot's size) and capped in foot speed: far from the optimum the feet move at their speed
// limit, as with the paper's sign-driven balances, and near it they slow down instead of
// chattering about it.
//
// Three variants, chosen from the robot unless configured:
//   kFull         six balances, eqs. 4-5, exact rigid gestures (3-joint legs)
//   kCartesianXZ  five balances, eqs. 6-7: feet move in x and z only (2-joint legs)
//   kJointAngles  five balances, eqs. 11-13, acting on the joint angles (Genghis II)
#pragma once

#include <array>

#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/posture/posture.h"
#include "terrapod/posture/posture_distance.h"
#include "terrapod/posture/rigid_transform.h"
#include "terrapod/posture/step_groups.h"

namespace terrapod {

enum class BalanceMethod { kAuto, kFull, kCartesianXZ, kJointAngles };

struct BalanceConfig {
  BalanceMethod method = BalanceMethod::kAuto;
  // Per balance, in Omega's order (x, y, z, phi, theta, psi): the fraction of its remaining
  // error removed per second near the optimum, 1/s.
  Vec6 rate = Vec6::Constant(8.0);
  // m/s: no foot moves faster than this under the balances; the whole gesture is scaled down
  // to keep it, so the balances keep their proportions far from the optimum.
  double max_foot_speed = 0.05;
  // false: six independent balances, each scaled by its own curvature (the paper's structure).
  // true: the balances' steps are solved together (a Gauss-Newton step), which removes the
  // cross-talk between x and pitch (feet below the body) and so the transient deformation of
  // the polygon on 2-joint legs.
  bool coupled = false;
  // true: the yaw balance reads each step group's own rotation (posture/step_groups.h), so a
  // tripod's feet offset together do not read as a yaw; false: the paper's sum over all feet,
  // whose optimum is the posture closest to the reference. The controller uses it only while
  // the movement level runs. Off by default: on genghis2 it steadies the tripod on smooth
  // ground but climbs steps worse (docs/walking-experiments.md, "Twentieth session").
  bool yaw_per_step_group = false;
};

using LegMask = std::array<bool, kMaxLegs>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// What the balances move: the commanded posture, as joint angles and as feet (kept consistent:
// p_BF[i] = ForwardKinematics(leg i, q[i])).
struct PostureCommand {
  std::array<JointAngles, kMaxLegs> q{};
  Posture feet;
};

enum class BalanceStatus {
  kMoved,    // the full step was taken
  kReduced,  // a leg would have left its workspace or exceeded a servo speed: a smaller step
  kBlocked,  // no step keeps every moving leg within its limits: nothing moved this tick
};

struct BalanceTick {
  Vec6 gradient = Vec6::Zero();  // dD/dOmega of the variant in use, toward the biased target
  Vec6 step = Vec6::Zero();      // the gesture applied to the moving feet (body frame)
  BalanceStatus status = BalanceStatus::kMoved;
};

class Balances {
 public:
  // Throws std::invalid_argument if the method cannot run on this robot (kFull on 2-joint legs).
  Balances(const RobotModel& robot, const BalanceConfig& config);

  // One tick of all balances. `bias` is, per degree of freedom, how far from the optimal
  // posture the levels above want the body (m or rad, body axes; +z raises the body, as an
  // upward force on the paper's springs would); a non-finite bias is ignored. `moves` marks the
  // legs the balances may move. `height_free` marks feet whose height says nothing about the
  // ground (a foot lifted for a step): they count in the distance as if at their target height,
  // so a step does not pump the body up and down.
  BalanceTick Step(PostureCommand& command, const Vec6& bias, const LegMask& moves, double dt,
                   const LegMask& height_free = LegMask{}) const noexcept;

  // The gradient the active variant descends for the posture in `command`, with the target
  // displaced by `bias` (as in Step).
  Vec6 Gradient(const PostureCommand& command, const Vec6& bias = Vec6::Zero(),
                const LegMask& height_free = LegMask{}) const noexcept;

  BalanceMethod method() const { return method_; }
  const Posture& reference() const { return reference_; }

 private:
  // the moved command for gesture `step`; false if a moving leg would break a limit
  bool Apply(const PostureCommand& from, const Vec6& step, const LegMask& moves, double dt,
             PostureCommand& to) const noexcept;
  // where foot `leg` goes under gesture `step`, to first order
  Vec3 FootDisplacement(const Vec6& step, int leg, const PostureCommand& command) const noexcept;
  // curvature of D with respect to the gesture, counting only the moving feet
  Mat6 Hessian(const PostureCommand& command, const LegMask& moves) const noexcept;
  // the yaw component of the gradient from the paper's levers to yaw_levers_, given each
  // foot's x offset d from its target
  void YawPerStepGroup(const std::array<double, kMaxLegs>& d, Vec6& g) const noexcept;
  // the same for the curvature: foot `leg` moves, x_row its x displacement per unit gesture
  void AddYawPerStepGroup(int leg, const Vec6& x_row, Mat6& h) const noexcept;

  RobotModel robot_;
  BalanceConfig config_;
  BalanceMethod method_;
  Posture reference_;
  std::array<JointAngleLevers, kMaxLegs> levers_{};
  YawLevers yaw_levers_{};  // the yaw balance's lever on each foot's x offset
};

const char* ToString(BalanceMethod method);

}  // namespace terrapod
