#include "terrapod/drive/drive_level.h"

#include <algorithm>
#include <cmath>

#include "terrapod/model/reach.h"

namespace terrapod {

namespace {
// The default drop that is a cliff, in DeepestReach. Ground seen as deep as DeepestReach below
// the feet can still be walked down: the sensors look 10 to 20 cm ahead, and there a 20 degree
// slope, two 5 cm stairs or a hole read 10 cm deep for genghis2 on the course (and at 1 times
// it turned away from all three). A cliff reads far deeper.
constexpr double kDropFactor = 1.5;
}  // namespace

DriveLevel::DriveLevel(const RobotModel& robot, const DriveConfig& config)
    : robot_(robot),
      config_(config),
      cliff_drop_(config.cliff_drop > 0.0 ? config.cliff_drop : kDropFactor * DeepestReach(robot)) {
  for (int k = 0; k < kMaxRangeSensors; ++k) range_sensors_[k] = RangeSensor(robot.body, k);
}

double DriveLevel::DropAhead(const SensorFrame& frame, const Posture& feet,
                             const TerrainState& terrain, double& side) const noexcept {
  // heights along the vertical, from the inclinometer (what it does not measure is taken as
  // level), so a body pitched up at an obstacle does not take the ground far ahead for a drop
  const double pitch = frame.has_pitch && std::isfinite(frame.pitch) ? frame.pitch : 0.0;
  const double roll = frame.has_roll && std::isfinite(frame.roll) ? frame.roll : 0.0;
  const auto height = [&](const Vec3& v) {  // body frame to up, about the body's origin
    return -std::sin(pitch) * v.x() +
           std::cos(pitch) * (std::sin(roll) * v.y() + std::cos(roll) * v.z());
  };
  // the ground it stands on: the lowest supporting foot (one may be up on an obstacle)
  double ground = 1e9;
  for (int i = 0; i < robot_.leg_count; ++i) {
    if (terrain.legs[i].mode != LegTerrainMode::kSupport || !feet.p_BF[i].allFinite()) continue;
    ground = std::min(ground, height(feet.p_BF[i]));
  }
  side = 0.0;
  if (ground > 1e8) return 0.0;
  double largest = 0.0;
  const int sensors = std::min({frame.range_count, robot_.sensors.range_sensors, kMaxRangeSensors});
  for (int k = 0; k < sensors; ++k) {
    const RangeSensorMount& mount = range_sensors_[k];
    const double r = frame.range[k];
    if (!mount.looks_down || std::isnan(r) || r < 0.0) continue;
    // nothing within reach: the ground is at least as far as the sensor reads
    const Vec3 hit = mount.p_B + std::min(r, robot_.sensors.range_max) * mount.direction_B;
    const double drop = ground - height(hit);
    if (drop > largest) {
      largest = drop;
      side = mount.side;
    }
  }
  return largest;
}

DriveCommand DriveLevel::Step(const SensorFrame& frame, const DriveCommand& external,
                              const Posture& feet, const TerrainState& terrain, double body_turn,
                              double body_advance, double dt, DriveState& state) const noexcept {
  DriveCommand course = external;
  if (!std::isfinite(course.speed)) course.speed = 0.0;
  if (!std::isfinite(course.turn)) course.turn = 0.0;
  if (!std::isfinite(body_turn)) body_turn = 0.0;
  if (!std::isfinite(body_advance)) body_advance = 0.0;
  const double direction = course.speed < 0 ? -1.0 : 1.0;
  const auto enter = [&state](DriveMode mode) {
    state.mode = mode;
    state.mode_time = 0.0;
  };
  state.mode_time += dt;
  // A turn away while still backing, at a cliff or off a wall, until the odometry has counted
  // `angle`: a turn on the spot would swing the leading feet on one side forward, toward the
  // edge or into the wall. False once it is done (or given up: a leg stuck, the odometry lost).
  DriveCommand turning{-direction * std::abs(course.speed), 0.0};
  const auto turn_backing = [&](double angle, double rate = 1.0) {
    state.turned += body_turn * state.turn_sign;
    turning.turn = state.turn_sign * rate;
    return state.turned < angle && state.mode_time < config_.cliff_turn_timeout;
  };

  // new foothold failures of the leading legs; the side of the last one sets the turn
  double failing_side = 0.0;
  for (int i = 0; i < robot_.leg_count; ++i) {
    const int failures = terrain.legs[i].foothold_failures;
    if (failures > state.failures_seen[i] && robot_.Leads(i, direction)) {
      state.pending_failures += failures - state.failures_seen[i];
      state.since_failure = 0.0;
      failing_side = robot_.legs[i].p_BM.y() > 0 ? 1.0 : -1.0;
    }
    state.failures_seen[i] = failures;
  }
  state.since_failure += dt;
  if (state.since_failure > config_.cliff_window) state.pending_failures = 0;

  const bool left = frame.has_whiskers && frame.whisker[0];
  const bool right = frame.has_whiskers && frame.whisker[1];

  // a cliff overrides everything but the answer to an earlier one
  const bool answering_cliff =
      state.mode == DriveMode::kCliffBack || state.mode == DriveMode::kCliffTurn;
  // a drop ahead, while the robot walks toward it (backing off a wall, it looks away from
  // where it goes)
  double drop_side = 0.0;
  const bool walking_ahead = config_.drop_sensing && course.speed > 0.0 && !answering_cliff &&
                             state.mode != DriveMode::kBackOff &&
                             state.mode != DriveMode::kBackOffTurn;
  const bool drop = walking_ahead && DropAhead(frame, feet, terrain, drop_side) > cliff_drop_;
  state.drop_time = drop ? state.drop_time + dt : 0.0;
  const bool drop_seen = state.drop_time >= config_.drop_confirm;
  if (!answering_cliff && (drop_seen || state.pending_failures >= config_.cliff_failures)) {
    state.pending_failures = 0;
    state.drop_time = 0.0;
    ++state.cliffs;
    if (drop_seen) ++state.drops;
    // turn away from the side that found no ground (right if unknown)
    const double side = drop_seen ? drop_side : failing_side;
    state.turn_sign = side < 0 ? 1.0 : -1.0;
    state.backed = 0.0;
    enter(DriveMode::kCliffBack);
  }

  switch (state.mode) {
    case DriveMode::kCliffBack:
      state.backed -= body_advance * direction;
      if (state.backed < config_.cliff_back_distance && state.mode_time < config_.cliff_back_time) {
        return {-direction * std::abs(course.speed), 0};
      }
      state.turned = 0.0;
      enter(DriveMode::kCliffTurn);
      [[fallthrough]];
    case DriveMode::kCliffTurn:
      if (turn_backing(config_.cliff_turn)) return turning;
      enter(DriveMode::kCruise);
      break;
    case DriveMode::kBackOff:
      if (state.mode_time < config_.back_off_time) return {-direction * std::abs(course.speed), 0};
      state.speed_scale = 1.0;
      state.turned = 0.0;
      state.turn_sign = state.avoid_sign != 0.0 ? state.avoid_sign : -1.0;
      enter(DriveMode::kBackOffTurn);
      [[fallthrough]];
    case DriveMode::kBackOffTurn:
      if (turn_backing(config_.back_off_turn, config_.back_off_turn_rate)) return turning;
      enter(DriveMode::kCruise);
      break;
    default:
      break;
  }

  // whiskers: both is an obstacle straight ahead, one is an obstacle on that side. Blocked, one
  // still touching keeps it blocked: a whisker that slips off the wall for a moment would
  // otherwise restart the patience while the front feet climb the wall's face.
  if ((left && right) || (state.mode == DriveMode::kBlocked && (left || right))) {
    if (left != right) state.avoid_sign = left ? -1.0 : 1.0;  // away from the one still touching
    if (state.mode != DriveMode::kBlocked) {
      enter(DriveMode::kBlocked);
      state.avoid_left = 0.0;  // the back-off's turn takes over from a single whisker's
    }
    state.speed_scale = std::max(0.0, state.speed_scale - config_.blocked_slowdown * dt);
    if (state.mode_time >= config_.blocked_patience) {
      ++state.back_offs;
      enter(DriveMode::kBackOff);
      return {-direction * std::abs(course.speed), 0};
    }
    return {course.speed * state.speed_scale, course.turn};
  }
  state.speed_scale = std::min(1.0, state.speed_scale + config_.blocked_slowdown * dt);
  if (left || right) {
    if (state.avoid_left <= 0.0) ++state.avoid_turns;
    state.avoid_sign = left ? -1.0 : 1.0;  // away from the contact
    state.avoid_left = config_.avoid_hold;
  }
  if (state.avoid_left > 0.0) {
    state.avoid_left -= dt;
    if (state.mode != DriveMode::kAvoid) enter(DriveMode::kAvoid);
    return {course.speed * state.speed_scale, state.avoid_sign * config_.avoid_turn};
  }
  if (state.mode != DriveMode::kCruise) enter(DriveMode::kCruise);
  return {course.speed * state.speed_scale, course.turn};
}

const char* ToString(DriveMode mode) {
  switch (mode) {
    case DriveMode::kCruise:
      return "cruise";
    case DriveMode::kAvoid:
      return "avoid";
    case DriveMode::kBlocked:
      return "blocked";
    case DriveMode::kBackOff:
      return "back-off";
    case DriveMode::kBackOffTurn:
      return "back-off-turn";
    case DriveMode::kCliffBack:
      return "cliff-back";
    case DriveMode::kCliffTurn:
      return "cliff-turn";
  }
  return "?";
}

}  // namespace terrapod
