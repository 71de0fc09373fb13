#include "terrapod/terrain/foot_support.h"

#include <Eigen/LU>
#include <cmath>

namespace terrapod {

SupportReading ReadSupport(const LegModel& leg, const JointAngles& q, const JointAngles& load,
                           const std::array<bool, kMaxJointsPerLeg>& load_valid, bool has_switch,
                           bool foot_switch, double threshold) noexcept {
  SupportReading reading;
  if (has_switch) {
    reading.support = foot_switch ? Support::kLoaded : Support::kUnloaded;
    return reading;
  }
  const Mat3 J = FootJacobian(leg, q);
  if (leg.joint_count == 2) {
    // a vertical force f_z gives the pitch servo tau = -J(z, pitch) f_z
    if (!load_valid[1] || std::abs(J(2, 1)) < 1e-6) return reading;
    reading.vertical_force = -load[1] / J(2, 1);
  } else {
    for (int j = 0; j < 3; ++j) {
      if (!load_valid[j]) return reading;
    }
    const Vec3 tau(load[0], load[1], load[2]);
    const Eigen::FullPivLU<Mat3> lu(J.transpose());
    if (!lu.isInvertible()) return reading;
    reading.vertical_force = -lu.solve(tau).z();
  }
  if (!std::isfinite(reading.vertical_force)) return SupportReading{};
  reading.support = reading.vertical_force > threshold ? Support::kLoaded : Support::kUnloaded;
  return reading;
}

}  // namespace terrapod
