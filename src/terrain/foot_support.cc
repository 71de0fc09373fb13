#include "terrapod/terrain/foot_support.h"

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
  // what the servos spend on the ground's force: their load less the leg's own weight, which
  // would otherwise read as support on a leg with heavy links held in the air
  const JointAngles weight = LegWeightTorques(leg, q);
  // The force is taken as vertical: a vertical f_z gives each pitch servo tau_j = -J(z, j) f_z,
  // and f_z is their least-squares fit. The yaw servo does not feel it, and a full 3D inverse
  // would turn the small torques of a swinging leg into large phantom forces where the leg's
  // Jacobian is poorly conditioned.
  double num = 0.0, den = 0.0;
  for (int j = 1; j < leg.joint_count; ++j) {
    if (!load_valid[j]) return reading;
    num -= J(2, j) * (load[j] - weight[j]);
    den += J(2, j) * J(2, j);
  }
  if (den < 1e-12) return reading;  // the leg straight down: its servos feel no vertical force
  reading.vertical_force = num / den;
  if (!std::isfinite(reading.vertical_force)) return SupportReading{};
  reading.support = reading.vertical_force > threshold ? Support::kLoaded : Support::kUnloaded;
  return reading;
}

}  // namespace terrapod
