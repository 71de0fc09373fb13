#include "terrapod/io/scenario_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "expectation_reader.h"
#include "input_file.h"
#include "number_range.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/size_scaling.h"
#include "yaml_reader.h"

namespace terrapod {

namespace {

using Type = TerrainFeature::Type;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMultipleTolerance = 1e-9;  // s, control_period against a whole multiple
constexpr int kMaxStairs = 100;
constexpr int kTypeCount = static_cast<int>(Type::kSoft) + 1;

// ranges (number_range.h)

constexpr Range kDuration{.lo = 0, .hi = 3600, .open_lo = true};
constexpr Range kTime{.lo = 0};
constexpr Range kUnit{.lo = -1, .hi = 1};  // speed and turn
constexpr Range kRate{.lo = 0, .hi = 1};
constexpr Range kNoise{.lo = 0};
constexpr Range kTimestep{.lo = 1e-4, .hi = 0.01};
constexpr double kMaxTimeconst = 0.1;  // s; the lower end is 2 timesteps
constexpr Range kControlPeriod{.lo = 0, .hi = 0.1, .open_lo = true};
constexpr Range kFriction{.lo = 0, .hi = 5, .open_lo = true};
constexpr Range kDampRatio{.lo = 0, .hi = 10, .open_lo = true};
constexpr Range kResolution{.lo = 0.002, .hi = 0.1};
constexpr Range kStepHeight{.lo = -1, .hi = 1, .nonzero = true};
constexpr Range kHeight{.lo = 0, .hi = 2, .open_lo = true};  // box and wall height, depths
constexpr Range kDitchWidth{.lo = 0, .hi = 5, .open_lo = true};
constexpr Range kSlopeLength{.lo = 0, .hi = 20, .open_lo = true};
constexpr Range kSlopeAngle{.lo = -45, .hi = 45, .nonzero = true};
constexpr Range kAmplitude{.lo = 0, .hi = 0.5, .open_lo = true};
constexpr Range kCell{.lo = 0.005, .hi = 1};
constexpr Range kRise{.lo = -0.5, .hi = 0.5, .nonzero = true};
constexpr Range kRun{.lo = 0, .hi = 2, .open_lo = true};
constexpr Range kSink{.lo = 0, .hi = 0.5, .open_lo = true};
constexpr Range kTile{.lo = 0.01, .hi = 10};
constexpr Range kBalanceRate{.lo = 0.1, .hi = 100.0};  // 1/s
constexpr Range kSupportFraction{.lo = 0, .hi = 1, .open_lo = true};
constexpr Range kSearchStep{.lo = 0, .hi = 0.2, .open_lo = true};
constexpr Range kExtremeDescent{.lo = 0, .hi = 0.2};
constexpr Range kExtremeTilt{.lo = 0, .hi = 0.5};
constexpr Range kExtremeRate{.lo = 0, .hi = 1, .open_lo = true};  // m/s and rad/s
constexpr Range kObstacleHold{.lo = 0, .hi = 60};
constexpr Range kCollisionLag{.lo = 0.002, .hi = 0.05};
constexpr Range kSkipPatience{.lo = 0.1, .hi = 600};
constexpr Range kTrialDepth{.lo = 0.01, .hi = 1};  // 1 m: no foothold is ever on trial
constexpr Range kSinkDepth{.lo = 0, .hi = 1};      // 0: no foothold is watched for sinking
constexpr Range kCliffDrop{.lo = 0.01, .hi = 2};
constexpr Range kBackOffTurn{.lo = 0, .hi = 3.15};
constexpr int kMaxSearchPositions = 64;
constexpr int kMaxDeepFootholdReadings = 100;
constexpr Range kPeriod{.lo = 0.05, .hi = 60};
constexpr Range kDuty{.lo = 0.5, .hi = 1, .open_hi = true};
constexpr int kMaxDifficulty = 5;

// An optional whole number in [lo, hi]: `fallback` when the key is absent or empty.
int CheckedInt(const YamlReader& map, std::string_view key, int lo, int hi, int fallback) {
  const YamlReader value = map[key];
  if (!value.present()) return fallback;
  const int v = value.AsInt();
  if (v < lo || v > hi) {
    value.Fail("a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

Eigen::Vector2d Size(const YamlReader& value) {
  const Eigen::Vector2d size = value.AsVec2();
  if (!(size.minCoeff() > 0.0)) value.Fail("2 numbers > 0 (m)");
  return size;
}

Eigen::Vector2d Interval(const YamlReader& value) {
  const std::array<double, 2> interval = value.AsInterval();
  return Eigen::Vector2d(interval[0], interval[1]);
}

// robot: a file relative to the scenario's folder, or the name of a shipped robot

std::string ShippedRobots() {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(TERRAPOD_SOURCE_DIR) / "robots", error)) {
    if (entry.path().extension() == ".yaml") names.insert(entry.path().stem().string());
  }
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none found" : text;
}

std::string ReadRobot(const YamlReader& value, const std::string& base_dir) {
  const std::string name = value.AsString();
  std::error_code error;
  const std::filesystem::path path = std::filesystem::path(base_dir) / name;
  if (!name.empty() && std::filesystem::is_regular_file(path, error)) {
    return path.lexically_normal().string();
  }
  if (!name.empty() && name.find('/') == std::string::npos) {
    try {
      return ResolveRobotPath(name);
    } catch (const InputError&) {
      // reported below, with the line
    }
  }
  value.Fail("a robot file (relative to the scenario's folder) or a shipped robot (" +
             ShippedRobots() + ")");
}

// terrain

Type ReadType(const YamlReader& value) {
  const std::string name = value.AsString();
  std::string known;
  for (int i = 0; i < kTypeCount; ++i) {
    const Type type = static_cast<Type>(i);
    if (name == ToString(type)) return type;
    known += (known.empty() ? "" : ", ") + std::string(ToString(type));
  }
  value.Fail("a terrain type: one of " + known);
}

TerrainFeature ReadFeature(const YamlReader& entry) {
  TerrainFeature f;
  f.line = entry.line();
  f.type = ReadType(entry["type"]);
  switch (f.type) {
    case Type::kFlat:
      entry.ExpectKeys({"type"});
      break;
    case Type::kStep:
      entry.ExpectKeys({"type", "x", "height"});
      f.x = entry.Double("x");
      f.height = Checked(entry["height"], kStepHeight, "m");
      break;
    case Type::kBox:
      entry.ExpectKeys({"type", "center", "size", "height"});
      f.center = entry["center"].AsVec2();
      f.size = Size(entry["size"]);
      f.height = Checked(entry["height"], kHeight, "m");
      break;
    case Type::kHole:
      entry.ExpectKeys({"type", "center", "size", "depth"});
      f.center = entry["center"].AsVec2();
      f.size = Size(entry["size"]);
      f.depth = Checked(entry["depth"], kHeight, "m");
      break;
    case Type::kDitch:
      entry.ExpectKeys({"type", "x", "width", "depth"});
      f.x = entry.Double("x");
      f.width = Checked(entry["width"], kDitchWidth, "m");
      f.depth = Checked(entry["depth"], kHeight, "m");
      break;
    case Type::kWall:
      entry.ExpectKeys({"type", "x", "height"});
      f.x = entry.Double("x");
      f.height = Checked(entry["height"], kHeight, "m");
      break;
    case Type::kCliff:
      entry.ExpectKeys({"type", "x"});
      f.x = entry.Double("x");
      break;
    case Type::kSlope:
      entry.ExpectKeys({"type", "x", "length", "angle_deg"});
      f.x = entry.Double("x");
      f.length = Checked(entry["length"], kSlopeLength, "m");
      f.angle = Checked(entry["angle_deg"], kSlopeAngle, "deg") * kRadPerDeg;
      break;
    case Type::kRough:
      entry.ExpectKeys({"type", "x", "y", "amplitude", "cell"});
      f.x_range = Interval(entry["x"]);
      if (entry["y"].present()) f.y_range = Interval(entry["y"]);
      f.amplitude = Checked(entry["amplitude"], kAmplitude, "m");
      f.cell = Checked(entry["cell"], kCell, "m");
      if (RoughCellGrid(f).prod() > kMaxRoughCells) {
        entry["cell"].Fail("a cell giving at most 10^7 cells over the x and y ranges (without y, " +
                           std::to_string(static_cast<int>(2 * kRoughHalfWidth)) + " m wide)");
      }
      break;
    case Type::kStairs: {
      entry.ExpectKeys({"type", "x", "count", "rise", "run"});
      f.x = entry.Double("x");
      const YamlReader count = entry["count"];
      f.count = count.AsInt();
      if (f.count < 1 || f.count > kMaxStairs) {
        count.Fail("a whole number in [1, " + std::to_string(kMaxStairs) + "]");
      }
      f.rise = Checked(entry["rise"], kRise, "m");
      f.run = Checked(entry["run"], kRun, "m");
      break;
    }
    case Type::kSoft:
      entry.ExpectKeys({"type", "center", "size", "sink", "tile"});
      f.center = entry["center"].AsVec2();
      f.size = Size(entry["size"]);
      f.sink = Checked(entry["sink"], kSink, "m");
      if (entry["tile"].present()) {
        f.tile = Checked(entry["tile"], kTile, "m");
        if (SoftTileGrid(f).prod() > kMaxSoftTiles) {
          entry["tile"].Fail("a tile cutting the patch into at most " +
                             std::to_string(kMaxSoftTiles) + " tiles");
        }
      }
      break;
  }
  return f;
}

// the rest of the top level

std::vector<ScenarioCommand> ReadCommands(const YamlReader& list) {
  std::vector<ScenarioCommand> commands;
  if (list.present()) {
    for (const YamlReader& entry : list.AsList()) {
      entry.ExpectKeys({"t", "speed", "turn"});
      ScenarioCommand command;
      const YamlReader t = entry["t"];
      command.t = Checked(t, kTime, "s");
      if (!commands.empty() && !(command.t > commands.back().t)) {
        t.Fail("a time after " + FormatNumber(commands.back().t) +
               " s, the t of the command before");
      }
      command.speed = Checked(entry["speed"], kUnit, "");
      command.turn = Checked(entry["turn"], kUnit, "");
      commands.push_back(command);
    }
  }
  if (commands.empty() || commands.front().t > 0.0)
    commands.insert(commands.begin(), ScenarioCommand{});
  return commands;
}

Levels ReadLevels(const YamlReader& map) {
  map.ExpectKeys({"posture", "terrain", "movement", "drive"});
  Levels levels;
  levels.posture = map.OptionalBool("posture").value_or(levels.posture);
  levels.terrain = map.OptionalBool("terrain").value_or(levels.terrain);
  levels.movement = map.OptionalBool("movement").value_or(levels.movement);
  levels.drive = map.OptionalBool("drive").value_or(levels.drive);
  return levels;
}

Faults ReadFaults(const YamlReader& map) {
  map.ExpectKeys({"missed_contact_rate", "load_noise", "angle_noise"});
  Faults faults;
  faults.missed_contact_rate = Checked(map, "missed_contact_rate", kRate, "", 0.0);
  faults.load_noise = Checked(map, "load_noise", kNoise, "N m", 0.0);
  faults.angle_noise = Checked(map, "angle_noise", kNoise, "rad", 0.0);
  return faults;
}

Goal ReadGoal(const YamlReader& value) {
  const std::string expected = "none or a map with exactly one of x, y, yaw_deg";
  Goal goal;
  if (!value.present()) return goal;
  if (!value.IsMap()) {
    if (!value.IsScalar() || value.AsString() != "none") value.Fail(expected);
    return goal;
  }
  value.ExpectKeys({"x", "y", "yaw_deg"});
  const auto entries = value.AsEntries();
  if (entries.size() != 1) value.Fail(expected);
  const auto& [key, number] = entries.front();
  goal.value = number.AsDouble();
  if (key == "x") {
    goal.kind = Goal::Kind::kX;
  } else if (key == "y") {
    goal.kind = Goal::Kind::kY;
  } else {
    goal.kind = Goal::Kind::kYaw;
    goal.value *= kRadPerDeg;
  }
  return goal;
}

PhysicsSettings ReadPhysics(const YamlReader& map, PhysicsSettings p) {
  map.ExpectKeys({"timestep", "control_period", "friction", "contact_timeconst",
                  "contact_dampratio", "terrain_resolution"});
  const YamlReader timestep = map["timestep"];
  p.timestep = Checked(map, "timestep", kTimestep, "s", p.timestep);
  p.friction = Checked(map, "friction", kFriction, "", p.friction);
  p.contact_dampratio = Checked(map, "contact_dampratio", kDampRatio, "", p.contact_dampratio);
  p.terrain_resolution = Checked(map, "terrain_resolution", kResolution, "m", p.terrain_resolution);

  // the control period and the contact time constant depend on the timestep; a default that does
  // not fit is the timestep's fault
  auto whole_multiple = [&](double period) {
    const double steps = std::round(period / p.timestep);
    return steps >= 1.0 && std::abs(period - steps * p.timestep) <= kMultipleTolerance;
  };
  const YamlReader period = map["control_period"];
  if (period.present()) {
    p.control_period = Checked(period, kControlPeriod, "s");
    if (!whole_multiple(p.control_period)) {
      period.Fail("a whole multiple of the timestep " + FormatNumber(p.timestep) + " s");
    }
  } else if (!whole_multiple(p.control_period)) {
    timestep.Fail("a timestep that divides the control_period " + FormatNumber(p.control_period) +
                  " s");
  }
  const YamlReader timeconst = map["contact_timeconst"];
  if (timeconst.present()) {
    const Range range{.lo = 2.0 * p.timestep, .hi = kMaxTimeconst};
    p.contact_timeconst = Checked(timeconst, range, "s, at least 2 timesteps for MuJoCo");
  } else if (p.contact_timeconst < 2.0 * p.timestep) {
    timestep.Fail("a timestep at most half the contact_timeconst " +
                  FormatNumber(p.contact_timeconst) + " s, as MuJoCo needs");
  }
  return p;
}

// pushes on single legs, for the leg collision avoidance experiments
std::vector<LegMove> ReadLegMoves(const YamlReader& list, int leg_count) {
  std::vector<LegMove> moves;
  for (const YamlReader& entry : list.AsList()) {
    entry.ExpectKeys({"t", "leg", "dx", "dy"});
    LegMove move;
    move.t = entry.Double("t");
    if (move.t < 0.0) entry["t"].Fail("a time >= 0 (s)");
    if (!moves.empty() && move.t < moves.back().t) entry["t"].Fail("times in increasing order");
    const int leg = entry.Int("leg");
    if (leg < 1 || leg > leg_count) {
      entry["leg"].Fail("a leg number from 1 to " + std::to_string(leg_count));
    }
    move.leg = leg - 1;
    move.dx = entry.OptionalDouble("dx").value_or(0.0);
    move.dy = entry.OptionalDouble("dy").value_or(0.0);
    if (std::hypot(move.dx, move.dy) > 0.5) entry.Fail("a move of at most 0.5 m");
    moves.push_back(move);
  }
  return moves;
}

// how fast the balances may move the feet, how fast they close on the optimum, whether they
// are solved together and how the yaw balance reads the feet
BalanceConfig ReadPostureLevel(const YamlReader& map, BalanceConfig config) {
  map.ExpectKeys({"max_foot_speed", "rate", "coupled", "yaw_per_step_group"});
  config.max_foot_speed =
      Checked(map, "max_foot_speed", kMaxFootSpeed, "m/s", config.max_foot_speed);
  if (map["rate"].present()) config.rate.setConstant(Checked(map["rate"], kBalanceRate, "1/s"));
  config.coupled = map.BoolOr("coupled", config.coupled);
  config.yaw_per_step_group = map.BoolOr("yaw_per_step_group", config.yaw_per_step_group);
  return config;
}

void ApplyWalkingDefaults(const WalkingDefaults& walking, Scenario& scenario) {
  if (walking.stroke) scenario.movement.stroke = *walking.stroke;
  if (walking.turn_stroke) scenario.movement.turn_stroke = *walking.turn_stroke;
  if (walking.step_speed) scenario.movement.step_speed = *walking.step_speed;
  if (walking.step_height) scenario.movement.step_height = *walking.step_height;
  if (walking.lift_before_swing) {
    scenario.movement.lift_before_swing = *walking.lift_before_swing;
  }
  if (walking.max_foot_speed) scenario.posture_level.max_foot_speed = *walking.max_foot_speed;
  if (walking.paused_step_descent_speed) {
    scenario.terrain_level.paused_step_descent_speed = *walking.paused_step_descent_speed;
  }
  if (walking.paused_step_descent_high_factor) {
    scenario.terrain_level.paused_step_descent_high_factor =
        *walking.paused_step_descent_high_factor;
  }
  if (walking.yaw_per_step_group) {
    scenario.posture_level.yaw_per_step_group = *walking.yaw_per_step_group;
  }
  if (walking.hold_waiting_legs) scenario.movement.hold_waiting_legs = *walking.hold_waiting_legs;
}

// which terrain mechanisms run, the slope mode, and the numbers most worth varying
TerrainConfig ReadTerrainLevel(const YamlReader& map, TerrainConfig config) {
  // clang-format off
  map.ExpectKeys({"ground_accommodation", "foothold_search", "leg_collision_avoidance",
                  "slope_adaptation", "slope_mode", "obstacle_avoidance", "extreme_situations",
                  "support_fraction", "descent_speed", "search_step", "search_positions",
                  "extreme_descent", "extreme_tilt", "collision_lag", "paused_step_descent_speed",
                  "paused_step_descent_high_factor", "trial_depth", "sink_depth",
                  "deep_foothold_readings", "skip_patience", "extreme_rate", "obstacle_raise",
                  "obstacle_tilt", "obstacle_hold"});
  // clang-format on
  config.support_fraction =
      Checked(map, "support_fraction", kSupportFraction, "", config.support_fraction);
  config.descent_speed = Checked(map, "descent_speed", kLegSpeed, "m/s", config.descent_speed);
  config.paused_step_descent_speed =
      Checked(map, "paused_step_descent_speed", kLegSpeed, "m/s", config.paused_step_descent_speed);
  config.paused_step_descent_high_factor =
      Checked(map, "paused_step_descent_high_factor", kDescentFactor, "",
              config.paused_step_descent_high_factor);
  config.search_step = Checked(map, "search_step", kSearchStep, "m", config.search_step);
  config.search_positions =
      CheckedInt(map, "search_positions", 0, kMaxSearchPositions, config.search_positions);
  config.extreme_descent =
      Checked(map, "extreme_descent", kExtremeDescent, "m", config.extreme_descent);
  config.extreme_tilt = Checked(map, "extreme_tilt", kExtremeTilt, "rad", config.extreme_tilt);
  config.extreme_rate = Checked(map, "extreme_rate", kExtremeRate, "m/s", config.extreme_rate);
  // a body contact's raise and tilt are a body displacement as the extreme situations' are
  config.obstacle_raise =
      Checked(map, "obstacle_raise", kExtremeDescent, "m", config.obstacle_raise);
  config.obstacle_tilt = Checked(map, "obstacle_tilt", kExtremeTilt, "rad", config.obstacle_tilt);
  config.obstacle_hold = Checked(map, "obstacle_hold", kObstacleHold, "s", config.obstacle_hold);
  config.collision_lag = Checked(map, "collision_lag", kCollisionLag, "m", config.collision_lag);
  config.trial_depth = Checked(map, "trial_depth", kTrialDepth, "m", config.trial_depth);
  config.sink_depth = Checked(map, "sink_depth", kSinkDepth, "m", config.sink_depth);
  config.skip_patience = Checked(map, "skip_patience", kSkipPatience, "s", config.skip_patience);
  // at least the two readings any landing needs
  config.deep_foothold_readings = CheckedInt(
      map, "deep_foothold_readings", 2, kMaxDeepFootholdReadings, config.deep_foothold_readings);
  for (auto [key, value] : {std::pair{"ground_accommodation", &config.ground_accommodation},
                            {"foothold_search", &config.foothold_search},
                            {"leg_collision_avoidance", &config.leg_collision_avoidance},
                            {"slope_adaptation", &config.slope_adaptation},
                            {"obstacle_avoidance", &config.obstacle_avoidance},
                            {"extreme_situations", &config.extreme_situations}}) {
    *value = map.BoolOr(key, *value);
  }
  if (auto mode = map.OptionalString("slope_mode")) {
    if (*mode == "parallel") {
      config.slope_mode = SlopeMode::kParallel;
    } else if (*mode == "level") {
      config.slope_mode = SlopeMode::kLevel;
    } else {
      map["slope_mode"].Fail("parallel or level");
    }
  }
  return config;
}

// the driving module's drop sensing (on or off, and its threshold, else the robot's) and the
// turn after backing off a wall
DriveConfig ReadDriveLevel(const YamlReader& map) {
  map.ExpectKeys({"drop_sensing", "cliff_drop", "back_off_turn"});
  DriveConfig config;
  config.drop_sensing = map.BoolOr("drop_sensing", config.drop_sensing);
  if (map["cliff_drop"].present()) config.cliff_drop = Checked(map["cliff_drop"], kCliffDrop, "m");
  config.back_off_turn = Checked(map, "back_off_turn", kBackOffTurn, "rad", config.back_off_turn);
  return config;
}

// the controller, and the baseline's gait
ControllerKind ReadController(const YamlReader& value) {
  const std::string name = value.AsString();
  if (auto kind = ControllerKindNamed(name)) return *kind;
  std::string known;
  for (ControllerKind kind : kControllerKinds)
    known += (known.empty() ? "" : " or ") + std::string(ToString(kind));
  value.Fail(known);
}

FixedTripodConfig ReadFixedTripod(const YamlReader& map) {
  map.ExpectKeys({"stroke", "step_height", "period", "duty", "levelling"});
  FixedTripodConfig config;
  if (map["stroke"].present()) config.stroke = Checked(map["stroke"], kStroke, "m");
  if (map["step_height"].present()) {
    config.step_height = Checked(map["step_height"], kStepLift, "m");
  }
  if (map["period"].present()) config.period = Checked(map["period"], kPeriod, "s");
  config.duty = Checked(map, "duty", kDuty, "", config.duty);
  config.levelling = map.BoolOr("levelling", config.levelling);
  return config;
}

// the movement level's start tokens and imposed step order (1-based legs, as in the paper);
// they are checked against the robot's neighbour ring, so the robot file is read for them

// The ring as the robot file numbers its legs: "1-3-5-6-4-2".
std::string RingText(const RobotModel& robot) {
  std::string text;
  for (int k = 0; k < robot.leg_count; ++k) {
    text += (k > 0 ? "-" : "") + std::to_string(robot.neighbour_ring[k] + 1);
  }
  return text;
}

// a 1-based leg number in the file, 0-based in the result
int ReadLeg(const YamlReader& value, int leg_count) {
  const int leg = value.AsInt();
  if (leg < 1 || leg > leg_count) {
    value.Fail("a leg number from 1 to " + std::to_string(leg_count));
  }
  return leg - 1;
}

// start_both_tokens: the legs that start holding both their tokens, as the holder of each token
std::array<int, kMaxLegs> ReadBothTokens(const YamlReader& list, const RobotModel& robot) {
  const int n = robot.leg_count;
  const std::array<int, kMaxLegs>& ring = robot.neighbour_ring;
  std::array<int, kMaxLegs> position{};  // of each leg on the ring
  for (int k = 0; k < n; ++k) position[ring[k]] = k;
  std::array<int, kMaxLegs> holders{};
  std::array<bool, kMaxLegs> listed{}, given{};  // per leg, per token
  for (const YamlReader& entry : list.AsList()) {
    const int leg = ReadLeg(entry, n);
    if (listed[leg]) entry.Fail("a leg not listed before");
    const int k = position[leg];  // its tokens are k - 1 and k
    for (int neighbour : {ring[(k + n - 1) % n], ring[(k + 1) % n]}) {
      if (listed[neighbour]) {
        entry.Fail("a leg that is no ring neighbour of leg " + std::to_string(neighbour + 1) +
                   " (ring " + RingText(robot) + "; neighbours cannot both hold both tokens)");
      }
    }
    listed[leg] = true;
    for (int token : {(k + n - 1) % n, k}) {
      given[token] = true;
      holders[token] = leg;
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!given[k]) {
      list.Fail("legs that between them hold every token (every other leg round the ring " +
                RingText(robot) +
                (n % 2 == 1 ? "; an odd ring has none, give start_token_holders)" : ")"));
    }
  }
  return holders;
}

// start_token_holders: for each token round the ring, the leg holding it
std::array<int, kMaxLegs> ReadTokenHolders(const YamlReader& list, const RobotModel& robot) {
  const int n = robot.leg_count;
  const std::array<int, kMaxLegs>& ring = robot.neighbour_ring;
  const std::vector<YamlReader> entries = list.AsList();
  if (static_cast<int>(entries.size()) != n) {
    list.Fail("a list of " + std::to_string(n) + " legs, the holder of each token round the ring " +
              RingText(robot) + " (first the token of legs " + std::to_string(ring[0] + 1) +
              " and " + std::to_string(ring[1 % n] + 1) + ")");
  }
  std::array<int, kMaxLegs> holders{};
  int with_later_leg = 0;
  for (int k = 0; k < n; ++k) {
    const int earlier = ring[k], later = ring[(k + 1) % n];
    holders[k] = ReadLeg(entries[k], n);
    if (holders[k] != earlier && holders[k] != later) {
      entries[k].Fail("leg " + std::to_string(earlier + 1) + " or " + std::to_string(later + 1) +
                      ", the two legs sharing this token");
    }
    with_later_leg += holders[k] == later;
  }
  if (with_later_leg == 0 || with_later_leg == n) {
    list.Fail(
        "a distribution in which some leg holds both its tokens (every token held the "
        "same way round the ring is a deadlock)");
  }
  return holders;
}

// step_order: the legs in the order imposed on the steps, repeated
StepOrder ReadStepOrder(const YamlReader& list, const RobotModel& robot) {
  const int n = robot.leg_count;
  const std::vector<YamlReader> entries = list.AsList();
  if (entries.size() > static_cast<std::size_t>(kMaxStepOrder)) {
    list.Fail("a list of at most " + std::to_string(kMaxStepOrder) + " legs");
  }
  StepOrder order;
  std::array<bool, kMaxLegs> listed{};
  for (const YamlReader& entry : entries) {
    const int leg = ReadLeg(entry, n);
    listed[leg] = true;
    order.legs[order.length++] = leg;
  }
  for (int i = 0; i < n; ++i) {
    if (!listed[i]) {
      list.Fail("a list in which every leg from 1 to " + std::to_string(n) + " appears (leg " +
                std::to_string(i + 1) + " would never step)");
    }
  }
  return order;
}

MovementConfig ReadMovement(const YamlReader& map, const RobotModel& robot, MovementConfig config) {
  map.ExpectKeys({"start_both_tokens", "start_token_holders", "step_order", "stroke", "turn_stroke",
                  "step_height", "lift_before_swing", "step_speed", "latch_support",
                  "hold_waiting_legs"});
  config.stroke = Checked(map, "stroke", kStroke, "m", config.stroke);
  if (map["turn_stroke"].present()) {
    config.turn_stroke = Checked(map["turn_stroke"], kStroke, "m");
  }
  config.step_height = Checked(map, "step_height", kStepLift, "m", config.step_height);
  config.step_speed = Checked(map, "step_speed", kLegSpeed, "m/s", config.step_speed);
  config.lift_before_swing =
      Checked(map, "lift_before_swing", kFraction, "", config.lift_before_swing);
  config.latch_support = map.BoolOr("latch_support", config.latch_support);
  config.hold_waiting_legs = map.BoolOr("hold_waiting_legs", config.hold_waiting_legs);
  const YamlReader both = map["start_both_tokens"];
  const YamlReader holders = map["start_token_holders"];
  const YamlReader order = map["step_order"];
  if (both.present() && holders.present()) {
    holders.Fail("at most one of start_both_tokens and start_token_holders", "both");
  }
  if (both.present()) config.start_token_holders = ReadBothTokens(both, robot);
  if (holders.present()) config.start_token_holders = ReadTokenHolders(holders, robot);
  if (order.present()) config.step_order = ReadStepOrder(order, robot);
  return config;
}

}  // namespace

Scenario ParseScenarioYaml(const std::string& text, const std::string& file_name,
                           const std::string& base_dir) {
  const YamlReader root = YamlReader::Parse(text, file_name);
  root.ExpectKeys({"name",       "robot",         "duration",      "seed",        "start",
                   "levels",     "terrain",       "commands",      "faults",      "goal",
                   "physics",    "terrain_level", "leg_moves",     "controller",  "fixed_tripod",
                   "difficulty", "movement",      "posture_level", "drive_level", "expect"});
  Scenario scenario;
  scenario.file = file_name;
  const YamlReader name = root["name"];
  scenario.name = name.AsString();
  if (scenario.name.empty()) name.Fail("a non-empty name");
  scenario.robot_file = ReadRobot(root["robot"], base_dir);
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  scenario.duration = Checked(root, "duration", kDuration, "s", scenario.duration);
  if (root["seed"].present()) scenario.seed = root["seed"].AsUnsigned();

  const YamlReader start = root["start"];
  if (start.present()) {
    start.ExpectKeys({"x", "y", "yaw_deg"});
    scenario.start_x = start.OptionalDouble("x").value_or(0.0);
    scenario.start_y = start.OptionalDouble("y").value_or(0.0);
    scenario.start_yaw = start.OptionalDouble("yaw_deg").value_or(0.0) * kRadPerDeg;
  }
  if (root["levels"].present()) scenario.levels = ReadLevels(root["levels"]);
  // the controller's defaults scaled to the robot's size (the stroke within its reach), then the
  // robot's own walking defaults, in a scenario that walks; the scenario's own keys below
  // override both
  FitDefaultsToRobot(robot, scenario.posture_level, scenario.terrain_level, scenario.movement,
                     scenario.drive_level);
  if (scenario.levels.movement) ApplyWalkingDefaults(robot.walking, scenario);
  const YamlReader terrain = root["terrain"];
  if (terrain.present()) {
    for (const YamlReader& entry : terrain.AsList()) scenario.terrain.push_back(ReadFeature(entry));
  }
  scenario.commands = ReadCommands(root["commands"]);
  if (root["faults"].present()) scenario.faults = ReadFaults(root["faults"]);
  scenario.goal = ReadGoal(root["goal"]);
  // a robot smaller than those the defaults were tuned on gets a finer height field as well, so
  // that a vertical face stays as steep next to its feet (it is a slope one grid step wide)
  scenario.physics.terrain_resolution = std::max(
      kResolution.lo, scenario.physics.terrain_resolution * std::min(1.0, SizeScale(robot)));
  if (root["physics"].present()) {
    scenario.physics = ReadPhysics(root["physics"], scenario.physics);
  }
  if (root["posture_level"].present()) {
    scenario.posture_level = ReadPostureLevel(root["posture_level"], scenario.posture_level);
  }
  if (root["terrain_level"].present()) {
    scenario.terrain_level = ReadTerrainLevel(root["terrain_level"], scenario.terrain_level);
  }
  if (root["drive_level"].present()) scenario.drive_level = ReadDriveLevel(root["drive_level"]);
  if (root["leg_moves"].present()) {
    scenario.leg_moves = ReadLegMoves(root["leg_moves"], kMaxLegs);
  }
  if (root["movement"].present()) {
    scenario.movement = ReadMovement(root["movement"], robot, scenario.movement);
  }
  if (root["controller"].present()) scenario.controller = ReadController(root["controller"]);
  if (root["fixed_tripod"].present()) {
    scenario.fixed_tripod = ReadFixedTripod(root["fixed_tripod"]);
  }
  const YamlReader difficulty = root["difficulty"];
  if (difficulty.present()) {
    scenario.difficulty = difficulty.AsInt();
    if (*scenario.difficulty < 1 || *scenario.difficulty > kMaxDifficulty) {
      difficulty.Fail("a whole number in [1, " + std::to_string(kMaxDifficulty) + "]");
    }
  }
  if (root["expect"].present()) scenario.expect = ReadExpectations(root["expect"], robot.leg_count);
  return scenario;
}

Scenario LoadScenarioFile(const std::string& path) {
  return ParseScenarioYaml(ReadInputFile(path), path,
                           std::filesystem::path(path).parent_path().string());
}

}  // namespace terrapod
