#include "terrapod/baseline/fixed_tripod.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace terrapod {
namespace {

// the reference feet's least depth below their mounts
double StandingDepth(const RobotModel& robot) {
  double depth = INFINITY;
  for (int i = 0; i < robot.leg_count; ++i) {
    depth = std::min(depth, robot.legs[i].p_BM.z() - robot.legs[i].p_BF_reference.z());
  }
  return depth;
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("fixed-tripod: " + what);
}

}  // namespace

TripodGait TunedTripodGait(const RobotModel& robot, const FixedTripodConfig& config) {
  Require(config.duty >= 0.5 && config.duty < 1.0,
          "duty must be in [0.5, 1): below 0.5 both tripods would be up at once");
  TripodGait gait;
  gait.duty = config.duty;
  gait.levelling = config.levelling;
  gait.step_height = config.step_height.value_or(kTunedStepHeightFraction * StandingDepth(robot));
  Require(gait.step_height > 0.0, "the step height must be > 0");
  if (config.stroke) {
    gait.stroke = *config.stroke;
  } else {
    gait.stroke =
        kTunedStrokeFraction * ComputeTripodLimit(robot, gait.duty, gait.step_height).stroke;
  }
  Require(gait.stroke >= 0.0, "the stroke must be >= 0");
  const double fastest = MinPeriod(robot, TripodStep{gait.stroke, gait.step_height, gait.duty});
  gait.period = config.period.value_or(kTunedPeriodFactor * fastest);
  Require(gait.period > 0.0, "the period must be > 0");
  return gait;
}

FixedTripod::FixedTripod(const RobotModel& robot, const FixedTripodConfig& config)
    : robot_(robot), gait_(TunedTripodGait(robot, config)) {
  for (int k = 0; k < robot_.leg_count; ++k) tripod_[robot_.neighbour_ring[k]] = k % 2;
  Reset();
}

void FixedTripod::Reset() noexcept {
  state_ = FixedTripodState{};
  for (int i = 0; i < robot_.leg_count; ++i) {
    state_.q[i] = robot_.legs[i].q_reference;
    state_.p_BF[i] = robot_.legs[i].p_BF_reference;
  }
}

JointTargets FixedTripod::Step(const SensorFrame& frame, const DriveCommand& command,
                               double dt) noexcept {
  JointTargets targets;
  targets.leg_count = robot_.leg_count;
  if (!(dt > 0.0) || !std::isfinite(dt)) {  // a bad tick moves nothing
    targets.q = state_.q;
    return targets;
  }
  FixedTripodState& s = state_;
  s.time += dt;

  // levelling: integrate the measured tilt into a counter-tilt of the feet
  if (gait_.levelling) {
    auto integrate = [&](bool has, double angle, double& correction) {
      if (!has || !std::isfinite(angle)) return;
      correction =
          std::clamp(correction + kLevellingRate * dt * angle, -kMaxLevelling, kMaxLevelling);
    };
    integrate(robot_.sensors.pitch_inclinometer && frame.has_pitch, frame.pitch, s.level_pitch);
    integrate(robot_.sensors.roll_inclinometer && frame.has_roll, frame.roll, s.level_roll);
  }

  // per-side strokes, slewed so a full reversal takes one cycle
  const bool walking = s.time > kStartDelay;
  double left = std::isfinite(command.speed - command.turn) ? command.speed - command.turn : 0.0;
  double right = std::isfinite(command.speed + command.turn) ? command.speed + command.turn : 0.0;
  const double largest = std::max({1.0, std::abs(left), std::abs(right)});
  left /= largest;
  right /= largest;
  const double slew = 2.0 * gait_.stroke * dt / gait_.period;
  const std::array<double, 2> wanted{walking ? left * gait_.stroke : 0.0,
                                     walking ? right * gait_.stroke : 0.0};
  for (int side = 0; side < 2; ++side) {
    s.stroke[side] += std::clamp(wanted[side] - s.stroke[side], -slew, slew);
  }
  if (walking) s.cycle = std::fmod(s.cycle + dt / gait_.period, 1.0);

  for (int i = 0; i < robot_.leg_count; ++i) {
    const LegModel& leg = robot_.legs[i];
    const TripodStep step{s.stroke[leg.p_BM.y() > 0.0 ? 0 : 1], gait_.step_height, gait_.duty};
    const double u = s.cycle + 0.5 * tripod_[i];
    Vec3 p = walking ? TripodFoot(leg.p_BF_reference, step, u) : leg.p_BF_reference;
    // nose down (pitch > 0): front feet reach lower; left side up (roll > 0): left feet higher
    p.z() += -leg.p_BF_reference.x() * std::tan(s.level_pitch) +
             leg.p_BF_reference.y() * std::tan(s.level_roll);
    const bool transfer = walking && InTransfer(step, u);
    if (transfer && !s.transfer[i]) ++s.steps[i];
    s.transfer[i] = transfer;
    const IkResult ik = TripodLegIk(leg, p, s.q[i]);
    s.q[i] = ik.q;
    s.p_BF[i] = p;
    s.unreachable[i] = ik.status != IkStatus::kOk;
  }
  targets.q = s.q;
  return targets;
}

}  // namespace terrapod
