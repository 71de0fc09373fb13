// The driving module on top of movement generation (the paper's "Implementation on a real
// robot"): it turns the external command into the speed and turn the movement level executes,
// with the paper's reflexes.
//
// Reads:  the external command (the course to hold), the whiskers, the down-looking range
//         sensors and the supporting feet, the terrain level's foothold failures per leg, and
//         the body's turn and advance as the balances made them (odometry).
// Writes: the speed and turn for the movement level; its own state (mode, timers, counts).
//
//   cruise    the external command, unchanged: by default straight ahead at full speed
//   avoid     one whisker touched: the stroke on the other side is shortened for a while, so
//             the robot turns away from the contact
//   blocked   both whiskers touch: the speed falls progressively; if it lasts, back off. One
//             still touching keeps it blocked (a whisker slips off a wall for a moment)
//   back off  walk backwards for a while, then (beyond the paper) turn away, still backing on
//             an arc, by back_off_turn as the odometry counts it, toward the side away from the
//             last single whisker contact (right if there was none), then cruise again. Straight
//             back and straight on, a robot facing a wall square meets it again where it was.
//   cliff     a leading leg's foothold failed repeatedly (its search found no ground, or the
//             ground it found gave way): a cliff or ground that does not bear weight; or, on a
//             robot with down-looking range sensors (beyond the paper), one of them sees the
//             ground ahead deeper below the feet than cliff_drop, beyond the legs' reach. Walk back
//             a distance, then turn away from the side of the failing leg by cliff_turn,
//             still backing (one side strokes back, the other holds: no foot steps toward the
//             edge), both counted by odometry, then cruise again. The paper turns about 90
//             degrees; the robot then walks along the edge, and any drift of its heading
//             toward it takes it over (the edge is beside it, where neither the range sensors
//             nor the leading legs look), so it turns farther, to walk away from the edge.
#pragma once

#include <array>

#include "terrapod/model/range_sensors.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/posture/posture.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod {

struct DriveConfig {
  double avoid_turn = 1.0;        // turn command away from a single whisker contact
  double avoid_hold = 2.0;        // s the turn lasts after the last contact
  double blocked_slowdown = 0.5;  // 1/s: the speed falls this fast while both whiskers touch
  double blocked_patience = 1.5;  // s of both whiskers before backing off
  double back_off_time = 3.0;     // s walking backwards
  // rad turned away after it (0: straight on, the paper's). About 90 degrees, as the paper's
  // cliff reflex turns: the robot then walks along the wall. After 0.8 (46 degrees) it met the
  // wall again at that angle, where the 3-joint robots' side feet reach it before the whiskers
  // and skip up its face (one of 45 wall runs turned away only 27 degrees, genghis2 fell in one).
  double back_off_turn = 1.57;
  // the turn command of that turn: at 1 the inner side holds (stroke 0), as at a cliff; at 0.5
  // it strokes back at half, so its legs step too and a foot hooked over the wall's top is lifted
  // off it (holding, one kept hexapod3 facing a wall 0.30 m ahead until the turn timed out)
  double back_off_turn_rate = 0.5;
  int cliff_failures = 2;             // failed footholds of leading legs that mean a cliff ...
  double cliff_window = 60.0;         // s: ... within this long of each other
  double cliff_back_distance = 0.10;  // m walked back from a cliff before turning ...
  double cliff_back_time = 30.0;      // s: ... or this long, if the odometry says less
  // rad turned after walking back, as the odometry counts it: 2.4 (137 degrees) left genghis2
  // 95 to 110 degrees from where it faced (its feet slip as it turns, and the odometry counts
  // what the balances did), the 3-joint robots 131 to 138; with genghis2's twenty-first
  // session walking defaults (the yaw per step group, held waiting legs) its feet slip more,
  // and 2.4 left it 84 degrees turned (89 after walking on), 2.7 leaves it 97 to 107. After
  // 1.57 (90) genghis2 fell off the edge beside it within 200 s at all three placements tried,
  // octopod3 at one.
  double cliff_turn = 2.7;
  double cliff_turn_timeout = 40.0;  // s: give up a turn, at a cliff or off a wall (a leg
                                     // stuck, the odometry lost)
  // A drop seen ahead (unless drop_sensing is off): ground more than cliff_drop (m) below the
  // lowest supporting foot where a down-looking range sensor looks (nothing within its reach
  // counts as a drop), for drop_confirm (s) in a row while walking forward, is a cliff; the
  // turn is away from that sensor's side. cliff_drop 0: from the robot, half again
  // as deep as its feet reach below their mounts (DeepestReach, model/reach.h; ground seen that
  // deep ahead is not walked down, a slope or stairs read less). Foothold searches find a cliff
  // only once a foot is over it, where a 2-joint leg's shin can rest on the edge and read as
  // support; the sensors see it a body height ahead of the front face.
  bool drop_sensing = true;
  double cliff_drop = 0.0;
  double drop_confirm = 0.1;
};

enum class DriveMode { kCruise, kAvoid, kBlocked, kBackOff, kBackOffTurn, kCliffBack, kCliffTurn };
const char* ToString(DriveMode mode);

struct DriveState {
  DriveMode mode = DriveMode::kCruise;
  double mode_time = 0.0;                     // s in this mode
  double avoid_left = 0.0;                    // s the avoiding turn still lasts
  double avoid_sign = 0.0;                    // +1 turns left (contact on the right), -1 right
  double speed_scale = 1.0;                   // falls while both whiskers touch
  double turned = 0.0;                        // rad turned since a turn began (odometry)
  double backed = 0.0;                        // m walked back since the cliff (odometry)
  double turn_sign = 1.0;                     // direction of the cliff or back-off turn
  std::array<int, kMaxLegs> failures_seen{};  // each leg's foothold failures, last tick
  int pending_failures = 0;                   // leading-leg failures not yet reacted to ...
  double since_failure = 0.0;                 // ... and the time since the last of them, s
  double drop_time = 0.0;                     // s a drop has been seen ahead, in a row
  // what the module has done, since the start
  int avoid_turns = 0;
  int back_offs = 0;
  int cliffs = 0;
  int drops = 0;  // of the cliffs, those the range sensors saw
};

class DriveLevel {
 public:
  explicit DriveLevel(const RobotModel& robot, const DriveConfig& config = {});

  // One tick. `feet` is the commanded posture (body frame); `body_turn` is how much the body
  // turned left in this tick (rad), and `body_advance` how far it moved forward (m), as the
  // balances moved it over the supporting feet.
  DriveCommand Step(const SensorFrame& frame, const DriveCommand& external, const Posture& feet,
                    const TerrainState& terrain, double body_turn, double body_advance, double dt,
                    DriveState& state) const noexcept;

  // The drop threshold in use (m): the configured one, or the robot's.
  double cliff_drop() const noexcept { return cliff_drop_; }

 private:
  // The largest drop a down-looking range sensor sees ahead (m; 0 if none can tell), and the
  // side of that sensor (+1 left, -1 right).
  double DropAhead(const SensorFrame& frame, const Posture& feet, const TerrainState& terrain,
                   double& side) const noexcept;

  RobotModel robot_;
  DriveConfig config_;
  double cliff_drop_ = 0.0;
  std::array<RangeSensorMount, kMaxRangeSensors> range_sensors_{};  // where each looks
};

}  // namespace terrapod
