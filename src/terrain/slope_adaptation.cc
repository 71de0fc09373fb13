#include "terrapod/terrain/slope_adaptation.h"

#include <algorithm>
#include <cmath>

#include "terrapod/robot_interface.h"

namespace terrapod {

Vec6 SlopeBias(const SensorFrame& frame, const Posture& feet, const TerrainConfig& config,
               const Vec6& previous, double dt) noexcept {
  double height = 0.0;  // of the body above the feet
  for (int i = 0; i < feet.leg_count; ++i) height -= feet.p_BF[i].z() / feet.leg_count;
  const double pitch = frame.has_pitch && std::isfinite(frame.pitch) ? frame.pitch : 0.0;
  const double roll = frame.has_roll && std::isfinite(frame.roll) ? frame.roll : 0.0;
  // the ground's tilt: what is measured, less what the bias itself turned
  const double ground_pitch = std::clamp(pitch - previous[kTheta], -1.2, 1.2);
  const double ground_roll = std::clamp(roll - previous[kPsi], -1.2, 1.2);
  const bool level = config.slope_mode == SlopeMode::kLevel;
  // the body's own tilt once the bias holds
  const double body_pitch = level ? 0.0 : ground_pitch;
  const double body_roll = level ? 0.0 : ground_roll;

  Vec6 wanted = Vec6::Zero();
  wanted[kX] = -height * std::tan(body_pitch);
  wanted[kY] = height * std::tan(body_roll);
  if (level) {
    wanted[kTheta] = -ground_pitch;
    wanted[kPsi] = -ground_roll;
  }
  // follow at slope_rate, so sensor noise and the robot's own rocking do not shake the body
  const double blend = std::clamp(config.slope_rate * dt, 0.0, 1.0);
  return previous + blend * (wanted - previous);
}

}  // namespace terrapod
