#include "terrapod/model/reach.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terrapod/model/leg_kinematics.h"

namespace terrapod {
namespace {

constexpr double kProbe = 0.002;   // m, the step of every search
constexpr double kFarthest = 1.0;  // m: no leg reaches farther

bool Reaches(const LegModel& leg, const Vec3& target) {
  const IkResult ik = leg.joint_count == 3 ? InverseKinematics(leg, target)
                                           : InverseKinematicsXZ(leg, target, leg.q_reference);
  return ik.status == IkStatus::kOk;
}

}  // namespace

double DeepestReach(const RobotModel& robot) {
  double least = kFarthest;
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    double depth = 0.0;
    while (depth + kProbe < kFarthest) {
      Vec3 target = leg.p_BF_reference;
      target.z() -= depth + kProbe;
      if (!Reaches(leg, target)) break;
      depth += kProbe;
    }
    least = std::min(least, leg.p_BM.z() - leg.p_BF_reference.z() + depth);
  }
  return least;
}

double FrontReachPastBody(const RobotModel& robot, double height) {
  double farthest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < robot.leg_count; ++i) {
    if (!robot.Leads(i, 1.0)) continue;
    const LegModel& leg = robot.legs[i];
    // the ground is where the reference foot stands; the foot keeps the reference's distance
    // out to the side (a 2-joint leg's follows its arc) and goes forward from the mount
    const double y = leg.p_BF_reference.y(), z = leg.p_BF_reference.z() + height;
    for (double x = leg.p_BM.x(); x < leg.p_BM.x() + kFarthest; x += kProbe) {
      if (Reaches(leg, Vec3(x, y, z))) farthest = std::max(farthest, x);
    }
  }
  if (!std::isfinite(farthest)) return std::numeric_limits<double>::quiet_NaN();
  return farthest - robot.body.size.x() / 2;
}

double StrokeReach(const RobotModel& robot) {
  double least = kFarthest;
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    for (const double direction : {1.0, -1.0}) {
      double reach = 0.0;
      while (reach < least &&
             Reaches(leg, leg.p_BF_reference + Vec3(direction * (reach + kProbe), 0.0, 0.0))) {
        reach += kProbe;
      }
      least = std::min(least, reach);
    }
  }
  return least;
}

}  // namespace terrapod
