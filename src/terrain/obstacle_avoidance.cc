#include "terrapod/terrain/obstacle_avoidance.h"

#include "terrapod/robot_interface.h"

namespace terrapod {

void UpdateObstacleBias(const SensorFrame& frame, const TerrainConfig& config, double dt,
                        TerrainState& state) noexcept {
  if (!frame.has_body_contacts) return;
  const bool front = frame.bumper_contact || frame.belly_contact[2];
  const bool middle = frame.belly_contact[1];
  const bool rear = frame.belly_contact[0];
  if (front || middle || rear) {
    state.since_body_contact = 0.0;
    state.obstacle_bias.setZero();
    state.obstacle_bias[kZ] = config.obstacle_raise;
    // positive pitch is nose down: a contact in front lifts the nose, one behind the tail
    if (front && !rear) state.obstacle_bias[kTheta] = -config.obstacle_tilt;
    if (rear && !front) state.obstacle_bias[kTheta] = config.obstacle_tilt;
    return;
  }
  state.since_body_contact += dt;
  if (state.since_body_contact > config.obstacle_hold) state.obstacle_bias.setZero();
}

}  // namespace terrapod
