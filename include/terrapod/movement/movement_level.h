// The task-driven level: movement generation (the paper's "Gait generation" and "Speed and
// heading control").
//
// Reads:  the drive command (speed, turn), which legs are supported (from the terrain level),
//         the commanded feet.
// Writes: steps: for a supported leg that Rules 1 and 2 let step (TokenRing), a horizontal move
//         of its foot to the front of its stroke, lifted by step_height, carried out by the
//         terrain level (which skips obstacles and lowers the foot until it finds support);
//         the token ring; step and inversion counts. A step whose foothold search fails is
//         withdrawn: the foot goes back to its reference foothold.
//
// The body's advance is not commanded here: the x balance moves the supporting feet back as the
// stepping feet move forward. A four-legged robot follows a stricter rule: one
// leg at a time, each step after the body is shifted over the triangle of the other feet.
// Speed comes from the stroke length (eq. 8), turning from
// different strokes on the two sides (eqs. 9, 10), walking backwards from a reversed stroke, and
// a sudden inversion of direction from exchanging every token.
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"
#include "terrapod/movement/token_ring.h"
#include "terrapod/posture/posture.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

struct MovementConfig {
  double stroke = 0.06;        // m, stroke length S at full speed
  double step_height = 0.025;  // m, how high a stepping foot is lifted
  double step_speed = 0.25;    // m/s, how fast it is lifted and carried forward
  // Quadrupeds: how far inside the triangle of the other three feet the body must be before a
  // leg lifts (m).
  double quadruped_margin = 0.015;
};

struct MovementState {
  TokenRing ring;
  double last_direction = 0.0;  // sign of the last non-zero speed
  std::array<int, kMaxLegs> steps{};
  int direction_inversions = 0;
  // bias on the balances (x, y) shifting the body over the other feet before a quadruped's step
  Vec6 body_shift = Vec6::Zero();
};

class MovementLevel {
 public:
  MovementLevel(const RobotModel& robot, const MovementConfig& config);

  // The state to start from: tokens in a distribution of zero winding, from which a tripod gait
  // emerges (every other leg round the ring holds both its tokens: legs 1, 4, 5 of a hexapod).
  MovementState InitialState() const noexcept;

  // One tick: starts the steps the rules allow. `terrain` is the terrain level's state (a step
  // is a kShift move there).
  void Step(const DriveCommand& command, const Posture& feet, MovementState& state,
            TerrainState& terrain) const noexcept;

  // The stroke of one leg for a command: per side, so that turning shortens one side.
  double StrokeOf(int leg, const DriveCommand& command) const noexcept;

 private:
  RobotModel robot_;
  MovementConfig config_;
};

}  // namespace terrapod
