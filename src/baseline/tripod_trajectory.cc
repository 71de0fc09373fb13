#include "terrapod/baseline/tripod_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terrapod {
namespace {

constexpr int kSamples = 100;  // points per phase when checking reach and joint speeds

double Wrap(double u) { return u - std::floor(u); }

// cycle fraction of sample k of a phase
double PhaseSample(const TripodStep& step, bool transfer, int k) {
  const double w = static_cast<double>(k) / kSamples;
  return transfer ? step.duty + w * (1.0 - step.duty) : w * step.duty;
}

// every point of the leg's whole cycle is reachable within the joint limits
bool Reachable(const LegModel& leg, const TripodStep& step) {
  JointAngles q = leg.q_reference;
  for (bool transfer : {false, true}) {
    for (int k = 0; k <= kSamples; ++k) {
      const Vec3 p = TripodFoot(leg.p_BF_reference, step, PhaseSample(step, transfer, k));
      const IkResult ik = TripodLegIk(leg, p, q);
      if (ik.status != IkStatus::kOk) return false;
      q = ik.q;
    }
  }
  return true;
}

// the largest stroke that keeps two ring neighbours' feet kFootClearance apart: in the worst
// case they move towards each other along x by S / 2 each
double NeighbourStrokeLimit(const RobotModel& robot) {
  double limit = 2.0 * std::max(robot.body.size.x(), robot.body.size.y());  // nothing nearer
  for (int k = 0; k < robot.leg_count; ++k) {
    const Vec3& a = robot.legs[robot.neighbour_ring[k]].p_BF_reference;
    const Vec3& b = robot.legs[robot.neighbour_ring[(k + 1) % robot.leg_count]].p_BF_reference;
    const double dx = std::abs(a.x() - b.x());
    const double dy = std::abs(a.y() - b.y());
    if (dy >= kFootClearance) continue;
    limit = std::min(limit, dx - std::sqrt(kFootClearance * kFootClearance - dy * dy));
  }
  return std::max(limit, 0.0);
}

}  // namespace

Vec3 TripodFoot(const Vec3& p_neutral, const TripodStep& step, double u) {
  u = Wrap(u);
  Vec3 p = p_neutral;
  const double s = step.stroke;
  if (u < step.duty) {
    p.x() += s / 2 - s * u / step.duty;
  } else {
    const double w = (u - step.duty) / (1.0 - step.duty);
    p.x() += -s / 2 + s * (1.0 - std::cos(std::numbers::pi * w)) / 2;
    p.z() += step.step_height * std::sin(std::numbers::pi * w);
  }
  return p;
}

bool InTransfer(const TripodStep& step, double u) { return Wrap(u) >= step.duty; }

IkResult TripodLegIk(const LegModel& leg, const Vec3& p_BF, const JointAngles& q_seed) {
  return leg.joint_count == 2 ? InverseKinematicsXZ(leg, p_BF, q_seed)
                              : InverseKinematics(leg, p_BF);
}

double MinPhaseTime(const LegModel& leg, const TripodStep& step, bool transfer) {
  JointAngles q =
      TripodLegIk(leg, TripodFoot(leg.p_BF_reference, step, PhaseSample(step, transfer, 0)),
                  leg.q_reference)
          .q;
  double time = 0.0;
  for (int k = 1; k <= kSamples; ++k) {
    const Vec3 p = TripodFoot(leg.p_BF_reference, step, PhaseSample(step, transfer, k));
    const JointAngles next = TripodLegIk(leg, p, q).q;
    // a phase of duration D moves joint j by |dq| in D / kSamples
    for (int j = 0; j < leg.joint_count; ++j) {
      time = std::max(time, kSamples * std::abs(next[j] - q[j]) / leg.joints[j].max_speed);
    }
    q = next;
  }
  return time;
}

double MinPeriod(const RobotModel& robot, const TripodStep& step) {
  double period = 0.0;
  for (int i = 0; i < robot.leg_count; ++i) {
    period = std::max({period, MinPhaseTime(robot.legs[i], step, true) / (1.0 - step.duty),
                       MinPhaseTime(robot.legs[i], step, false) / step.duty});
  }
  return period;
}

TripodLimit ComputeTripodLimit(const RobotModel& robot, double duty, double step_height) {
  TripodLimit limit;
  auto all_reach = [&](double stroke) {
    const TripodStep step{stroke, step_height, duty};
    for (int i = 0; i < robot.leg_count; ++i) {
      if (!Reachable(robot.legs[i], step)) return false;
    }
    return true;
  };
  // bisection: reach shrinks as the stroke grows
  double lo = 0.0, hi = NeighbourStrokeLimit(robot);
  if (all_reach(hi)) {
    lo = hi;
  } else if (all_reach(0.0)) {
    while (hi - lo > 1e-5) {
      const double mid = (lo + hi) / 2;
      (all_reach(mid) ? lo : hi) = mid;
    }
  }
  limit.max_stroke = lo;
  for (int k = 1; k <= kLimitSamples; ++k) {
    const double stroke = limit.max_stroke * k / kLimitSamples;
    const double period = MinPeriod(robot, TripodStep{stroke, step_height, duty});
    const double speed = period > 0 ? stroke / (duty * period) : 0.0;
    if (speed > limit.speed) limit = {limit.max_stroke, stroke, period, speed};
  }
  return limit;
}

}  // namespace terrapod
