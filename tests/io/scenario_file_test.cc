// Scenario files: the documented example loads with every field right, the shipped scenarios all
// load, and every kind of bad input is stopped with an InputError naming the file, the line and
// the field.
#include "terrapod/io/scenario_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/model/reach.h"
#include "terrapod/size_scaling.h"

namespace terrapod {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kSourceDir = TERRAPOD_SOURCE_DIR;

// Every key and every terrain type; the line numbers below refer to it.
const std::string kExample = R"(name: step-up-10cm
robot: genghis2
duration: 90
seed: 7
start: {x: 0.1, y: -0.2, yaw_deg: 90}
levels: {posture: true, terrain: true, movement: true, drive: true}
terrain:
  - {type: step, x: 0.6, height: 0.10}
  - {type: box, center: [1.0, 0.2], size: [0.3, 0.4], height: 0.05}
  - {type: hole, center: [1.5, -0.2], size: [0.2, 0.25], depth: 0.1}
  - {type: ditch, x: 2.0, width: 0.15, depth: 0.3}
  - {type: wall, x: 3.0, height: 0.5}
  - {type: cliff, x: 4.0}
  - {type: slope, x: 2.5, length: 1.0, angle_deg: -20}
  - {type: rough, x: [0.5, 1.5], y: [-1, 1], amplitude: 0.02, cell: 0.05}
  - {type: stairs, x: 3.5, count: 4, rise: -0.05, run: 0.2}
  - {type: soft, center: [0.3, 0], size: [1, 2], sink: 0.02, tile: 0.25}
  - type: flat
commands:
  - {t: 2, speed: 1, turn: 0}
  - {t: 30, speed: 0.5, turn: -0.25}
faults: {missed_contact_rate: 0.1, load_noise: 0.05, angle_noise: 0.01}
goal: {x: 1.5}
physics:
  timestep: 0.002
  control_period: 0.02
  friction: 0.8
  contact_timeconst: 0.01
  contact_dampratio: 0.7
  terrain_resolution: 0.005
)";

const std::string kMinimal = "name: minimal\nrobot: genghis2\n";

// `text` with its single occurrence of `from` replaced by `to`.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the YAML: " << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "more than once in the YAML: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Scenario Parse(const std::string& yaml) { return ParseScenarioYaml(yaml, "test.yaml", ""); }

// The message of the InputError that parsing `yaml` throws; "" if it loads. Any other exception
// escapes and fails the test.
std::string RejectionOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Success when parsing `yaml` throws "test.yaml:LINE: FIELD: expected ..., got ..." on one line.
::testing::AssertionResult RejectsAt(const std::string& yaml, int line, const std::string& field) {
  const std::string message = RejectionOf(yaml);
  if (message.empty()) return ::testing::AssertionFailure() << "the scenario loaded";
  const std::string prefix = "test.yaml:" + std::to_string(line) + ": " + field + ": expected ";
  if (message.rfind(prefix, 0) != 0 || message.find(", got ") == std::string::npos ||
      message.find('\n') != std::string::npos) {
    return ::testing::AssertionFailure()
           << "\"" << message << "\" is not \"" << prefix << "..., got ...\"";
  }
  return ::testing::AssertionSuccess() << message;
}

// One edit of kExample and where it must be reported.
struct Case {
  std::string from, to;
  int line;
  std::string field;
};

void ExpectRejections(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    EXPECT_TRUE(RejectsAt(Replaced(kExample, c.from, c.to), c.line, c.field)) << c.to;
  }
}

// loading

TEST(ScenarioFile, TheExampleLoadsWithEveryField) {
  const Scenario s = Parse(kExample);
  EXPECT_EQ(s.name, "step-up-10cm");
  EXPECT_EQ(s.file, "test.yaml");
  EXPECT_TRUE(s.robot_file.ends_with("robots/genghis2.yaml")) << s.robot_file;
  EXPECT_EQ(s.duration, 90.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.start_x, 0.1);
  EXPECT_EQ(s.start_y, -0.2);
  EXPECT_NEAR(s.start_yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_TRUE(s.levels.posture && s.levels.terrain && s.levels.movement && s.levels.drive);

  ASSERT_EQ(s.terrain.size(), 11u);
  using Type = TerrainFeature::Type;
  const std::vector<Type> types = {Type::kStep,   Type::kBox,   Type::kHole,  Type::kDitch,
                                   Type::kWall,   Type::kCliff, Type::kSlope, Type::kRough,
                                   Type::kStairs, Type::kSoft,  Type::kFlat};
  for (std::size_t i = 0; i < types.size(); ++i) {
    EXPECT_EQ(s.terrain[i].type, types[i]) << i;
    EXPECT_EQ(s.terrain[i].line, static_cast<int>(8 + i)) << i;
  }
  const auto& t = s.terrain;
  EXPECT_EQ(t[0].x, 0.6);
  EXPECT_EQ(t[0].height, 0.10);
  EXPECT_EQ(t[1].center, Eigen::Vector2d(1.0, 0.2));
  EXPECT_EQ(t[1].size, Eigen::Vector2d(0.3, 0.4));
  EXPECT_EQ(t[1].height, 0.05);
  EXPECT_EQ(t[2].center, Eigen::Vector2d(1.5, -0.2));
  EXPECT_EQ(t[2].size, Eigen::Vector2d(0.2, 0.25));
  EXPECT_EQ(t[2].depth, 0.1);
  EXPECT_EQ(t[3].x, 2.0);
  EXPECT_EQ(t[3].width, 0.15);
  EXPECT_EQ(t[3].depth, 0.3);
  EXPECT_EQ(t[4].x, 3.0);
  EXPECT_EQ(t[4].height, 0.5);
  EXPECT_EQ(t[5].x, 4.0);
  EXPECT_EQ(t[6].x, 2.5);
  EXPECT_EQ(t[6].length, 1.0);
  EXPECT_NEAR(t[6].angle, -20 * kDeg, 1e-12);
  EXPECT_EQ(t[7].x_range, Eigen::Vector2d(0.5, 1.5));
  ASSERT_TRUE(t[7].y_range.has_value());
  EXPECT_EQ(*t[7].y_range, Eigen::Vector2d(-1, 1));
  EXPECT_EQ(t[7].amplitude, 0.02);
  EXPECT_EQ(t[7].cell, 0.05);
  EXPECT_EQ(t[8].x, 3.5);
  EXPECT_EQ(t[8].count, 4);
  EXPECT_EQ(t[8].rise, -0.05);
  EXPECT_EQ(t[8].run, 0.2);
  EXPECT_EQ(t[9].center, Eigen::Vector2d(0.3, 0));
  EXPECT_EQ(t[9].size, Eigen::Vector2d(1, 2));
  EXPECT_EQ(t[9].sink, 0.02);
  EXPECT_EQ(t[9].tile, 0.25);

  // the first command is at t = 2, so a stop at t = 0 comes before it
  ASSERT_EQ(s.commands.size(), 3u);
  EXPECT_EQ(s.commands[0].t, 0.0);
  EXPECT_EQ(s.commands[0].speed, 0.0);
  EXPECT_EQ(s.commands[0].turn, 0.0);
  EXPECT_EQ(s.commands[1].t, 2.0);
  EXPECT_EQ(s.commands[1].speed, 1.0);
  EXPECT_EQ(s.commands[2].t, 30.0);
  EXPECT_EQ(s.commands[2].speed, 0.5);
  EXPECT_EQ(s.commands[2].turn, -0.25);

  EXPECT_EQ(s.faults.missed_contact_rate, 0.1);
  EXPECT_EQ(s.faults.load_noise, 0.05);
  EXPECT_EQ(s.faults.angle_noise, 0.01);
  EXPECT_EQ(s.goal.kind, Goal::Kind::kX);
  EXPECT_EQ(s.goal.value, 1.5);
  EXPECT_EQ(s.physics.timestep, 0.002);
  EXPECT_EQ(s.physics.control_period, 0.02);
  EXPECT_EQ(s.physics.friction, 0.8);
  EXPECT_EQ(s.physics.contact_timeconst, 0.01);
  EXPECT_EQ(s.physics.contact_dampratio, 0.7);
  EXPECT_EQ(s.physics.terrain_resolution, 0.005);
}

TEST(ScenarioFile, AMinimalFileTakesTheDefaults) {
  const Scenario s = Parse(kMinimal);
  const PhysicsSettings physics;
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.duration, 10.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.start_x, 0.0);
  EXPECT_EQ(s.start_y, 0.0);
  EXPECT_EQ(s.start_yaw, 0.0);
  EXPECT_TRUE(s.levels.posture);
  EXPECT_FALSE(s.levels.terrain || s.levels.movement || s.levels.drive);
  EXPECT_TRUE(s.terrain.empty());
  ASSERT_EQ(s.commands.size(), 1u);
  EXPECT_EQ(s.commands[0].t, 0.0);
  EXPECT_EQ(s.commands[0].speed, 0.0);
  EXPECT_EQ(s.commands[0].turn, 0.0);
  EXPECT_EQ(s.faults.missed_contact_rate, 0.0);
  EXPECT_EQ(s.faults.load_noise, 0.0);
  EXPECT_EQ(s.faults.angle_noise, 0.0);
  EXPECT_EQ(s.goal.kind, Goal::Kind::kNone);
  EXPECT_EQ(s.physics.timestep, physics.timestep);
  EXPECT_EQ(s.physics.control_period, physics.control_period);
  EXPECT_EQ(s.physics.friction, physics.friction);
  EXPECT_EQ(s.physics.contact_timeconst, physics.contact_timeconst);
  EXPECT_EQ(s.physics.contact_dampratio, physics.contact_dampratio);
  EXPECT_EQ(s.physics.terrain_resolution, physics.terrain_resolution);
}

TEST(ScenarioFile, PartialMapsKeepTheirOtherDefaults) {
  const Scenario s = Parse(kMinimal +
                           "start: {yaw_deg: -45}\nlevels: {terrain: true}\n"
                           "faults: {load_noise: 0.2}\nphysics: {friction: 2}\n"
                           "commands: [{t: 0, speed: -1, turn: 1}, {t: 0.5, speed: 0, turn: 0}]\n"
                           "terrain: [{type: rough, x: [0, 1], amplitude: 0.5, cell: 1}]\n");
  EXPECT_EQ(s.start_x, 0.0);
  EXPECT_NEAR(s.start_yaw, -std::numbers::pi / 4, 1e-12);
  EXPECT_TRUE(s.levels.posture && s.levels.terrain);
  EXPECT_FALSE(s.levels.movement || s.levels.drive);
  EXPECT_EQ(s.faults.load_noise, 0.2);
  EXPECT_EQ(s.faults.missed_contact_rate, 0.0);
  EXPECT_EQ(s.physics.friction, 2.0);
  EXPECT_EQ(s.physics.timestep, PhysicsSettings().timestep);
  // a command at t = 0 is kept as it is, with nothing implied before it
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_EQ(s.commands[0].speed, -1.0);
  EXPECT_EQ(s.commands[0].turn, 1.0);
  ASSERT_EQ(s.terrain.size(), 1u);
  EXPECT_FALSE(s.terrain[0].y_range.has_value());
}

TEST(ScenarioFile, ThePostureLevelSetsTheBalancesSpeedLimitAndRate) {
  const BalanceConfig defaults;
  const Scenario plain = Parse(kMinimal);
  EXPECT_EQ(plain.posture_level.max_foot_speed, defaults.max_foot_speed);
  EXPECT_EQ(plain.posture_level.rate, defaults.rate);
  const Scenario both = Parse(kMinimal + "posture_level: {max_foot_speed: 0.15, rate: 6}\n");
  EXPECT_EQ(both.posture_level.max_foot_speed, 0.15);
  EXPECT_EQ(both.posture_level.rate, Vec6::Constant(6.0));  // all six balances
  const Scenario one = Parse(kMinimal + "posture_level: {rate: 4}\n");
  EXPECT_EQ(one.posture_level.max_foot_speed, defaults.max_foot_speed);
  EXPECT_EQ(one.posture_level.method, defaults.method);
  EXPECT_FALSE(one.posture_level.coupled);
  EXPECT_FALSE(one.posture_level.yaw_per_step_group);
  const Scenario set =
      Parse(kMinimal + "posture_level: {coupled: true, yaw_per_step_group: true}\n");
  EXPECT_TRUE(set.posture_level.coupled);
  EXPECT_TRUE(set.posture_level.yaw_per_step_group);
}

TEST(ScenarioFileRejects, APostureLevelOutOfRangeOrUnknown) {
  for (const std::string bad : {"{max_foot_speed: 0}", "{max_foot_speed: 1.5}",
                                "{max_foot_speed: .nan}", "{max_foot_speed: fast}"}) {
    EXPECT_TRUE(
        RejectsAt(kMinimal + "posture_level: " + bad + "\n", 3, "posture_level.max_foot_speed"));
  }
  for (const std::string bad : {"{rate: 0}", "{rate: 101}", "{rate: -.inf}"}) {
    EXPECT_TRUE(RejectsAt(kMinimal + "posture_level: " + bad + "\n", 3, "posture_level.rate"));
  }
  EXPECT_TRUE(RejectsAt(kMinimal + "posture_level: {coupled: 1}\n", 3, "posture_level.coupled"));
  EXPECT_TRUE(RejectsAt(kMinimal + "posture_level: {method: full}\n", 3, "posture_level.method"));
}

TEST(ScenarioFile, TheTerrainLevelAndMovementNumbersAreRead) {
  const Scenario s =
      Parse(kMinimal +
            "terrain_level: {support_fraction: 0.4, descent_speed: 0.1, "
            "search_step: 0.03, search_positions: 4, extreme_descent: 0, "
            "extreme_tilt: 0.12, collision_lag: 0.01, paused_step_descent_speed: 0.06, "
            "paused_step_descent_high_factor: 1.5, trial_depth: 0.08, "
            "deep_foothold_readings: 5, skip_patience: 5, sink_depth: 0.05, extreme_rate: 0.04, "
            "obstacle_raise: 0.035, obstacle_tilt: 0.15, obstacle_hold: 4}\n"
            "movement: {stroke: 0.08, turn_stroke: 0.03, step_height: 0.04, "
            "lift_before_swing: 0.25, step_speed: 0.5, latch_support: false, "
            "hold_waiting_legs: true}\n");
  EXPECT_EQ(s.terrain_level.support_fraction, 0.4);
  EXPECT_EQ(s.terrain_level.descent_speed, 0.1);
  EXPECT_EQ(s.terrain_level.search_step, 0.03);
  EXPECT_EQ(s.terrain_level.search_positions, 4);
  EXPECT_EQ(s.terrain_level.extreme_descent, 0.0);
  EXPECT_EQ(s.terrain_level.extreme_tilt, 0.12);
  EXPECT_EQ(s.terrain_level.collision_lag, 0.01);
  EXPECT_EQ(s.terrain_level.paused_step_descent_speed, 0.06);
  EXPECT_EQ(s.terrain_level.paused_step_descent_high_factor, 1.5);
  EXPECT_EQ(s.terrain_level.trial_depth, 0.08);
  EXPECT_EQ(s.terrain_level.deep_foothold_readings, 5);
  EXPECT_EQ(s.terrain_level.skip_patience, 5.0);
  EXPECT_EQ(s.terrain_level.sink_depth, 0.05);
  EXPECT_EQ(s.terrain_level.extreme_rate, 0.04);
  EXPECT_EQ(s.terrain_level.obstacle_raise, 0.035);
  EXPECT_EQ(s.terrain_level.obstacle_tilt, 0.15);
  EXPECT_EQ(s.terrain_level.obstacle_hold, 4.0);
  EXPECT_TRUE(s.terrain_level.foothold_search);  // the switches keep their defaults
  EXPECT_EQ(s.movement.stroke, 0.08);
  EXPECT_EQ(s.movement.turn_stroke, 0.03);
  EXPECT_EQ(s.movement.step_height, 0.04);
  EXPECT_EQ(s.movement.lift_before_swing, 0.25);
  EXPECT_EQ(s.movement.step_speed, 0.5);
  EXPECT_FALSE(s.movement.latch_support);
  EXPECT_TRUE(s.movement.hold_waiting_legs);
  EXPECT_EQ(s.movement.step_order.length, 0);
  EXPECT_FALSE(s.movement.start_token_holders.has_value());
  const Scenario plain = Parse(kMinimal);
  EXPECT_EQ(plain.terrain_level.descent_speed, TerrainConfig().descent_speed);
  // genghis2's feet reach 4.8 cm ahead and behind: its default stroke is kept within that
  EXPECT_NEAR(plain.movement.stroke, kStrokeReachFraction * 0.0482, 0.002);
  EXPECT_TRUE(plain.movement.latch_support);
  EXPECT_FALSE(plain.movement.hold_waiting_legs);
  EXPECT_EQ(plain.movement.lift_before_swing, 1.0);      // straight up first
  EXPECT_FALSE(plain.movement.turn_stroke.has_value());  // the stroke
}

// A robot file's walking defaults (octopod3, genghis2 and genghis2-contacts have them) are a
// walking scenario's unless it sets its own; a scenario that does not walk (the movement level
// off), and a robot without them (quadruped3), keep the controller's defaults.
TEST(ScenarioFile, TheRobotsWalkingDefaultsApplyWhenItWalksUnlessTheScenarioSetsItsOwn) {
  const std::string walks = "levels: {posture: true, terrain: true, movement: true}\n";
  const std::string octopod = "name: t\nrobot: octopod3\n" + walks;
  const Scenario plain = Parse(octopod);
  EXPECT_EQ(plain.movement.stroke, 0.07);
  EXPECT_EQ(plain.posture_level.max_foot_speed, 0.2);
  EXPECT_EQ(plain.movement.lift_before_swing, 0.2);
  const Scenario own = Parse(octopod + "movement: {stroke: 0.05}\nposture_level: {rate: 4}\n");
  EXPECT_EQ(own.movement.stroke, 0.05);
  EXPECT_EQ(own.posture_level.max_foot_speed, 0.2);  // not set there: the robot's
  EXPECT_EQ(own.posture_level.rate[0], 4.0);
  const Scenario standing = Parse("name: t\nrobot: octopod3\nlevels: {terrain: true}\n");
  EXPECT_EQ(standing.movement.stroke, MovementConfig().stroke);
  EXPECT_EQ(standing.posture_level.max_foot_speed, BalanceConfig().max_foot_speed);
  const Scenario genghis = Parse("name: t\nrobot: genghis2\n" + walks);
  EXPECT_EQ(genghis.movement.step_speed, 0.15);
  EXPECT_EQ(genghis.movement.stroke, 0.055);
  EXPECT_EQ(genghis.movement.turn_stroke, 0.0385);
  EXPECT_EQ(genghis.terrain_level.paused_step_descent_speed, 0.15);
  EXPECT_EQ(genghis.movement.lift_before_swing, 1.0);  // straight up first: see its robot file
  const Scenario own_descent =
      Parse("name: t\nrobot: genghis2\n" + walks + "terrain_level: {search_step: 0.03}\n");
  EXPECT_EQ(own_descent.terrain_level.paused_step_descent_speed, 0.15);  // the robot's, still
  EXPECT_EQ(own_descent.terrain_level.search_step, 0.03);
  const Scenario switches = Parse("name: t\nrobot: genghis2-contacts\n" + walks);
  EXPECT_EQ(switches.movement.stroke, 0.055);
  EXPECT_TRUE(switches.posture_level.yaw_per_step_group);
  EXPECT_EQ(switches.movement.lift_before_swing, 0.2);
  EXPECT_EQ(switches.terrain_level.paused_step_descent_speed,  // its file does not set it
            TerrainConfig().paused_step_descent_speed);
  const Scenario quadruped = Parse("name: t\nrobot: quadruped3\n" + walks);
  EXPECT_EQ(quadruped.movement.stroke, MovementConfig().stroke);  // within its 9 cm reach
  EXPECT_EQ(quadruped.movement.step_speed, MovementConfig().step_speed);
  EXPECT_FALSE(quadruped.movement.turn_stroke.has_value());
  EXPECT_EQ(quadruped.posture_level.max_foot_speed, BalanceConfig().max_foot_speed);
}

TEST(ScenarioFileRejects, TerrainLevelAndMovementNumbersOutOfRange) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"terrain_level: {support_fraction: 0}", "terrain_level.support_fraction"},
      {"terrain_level: {support_fraction: 1.5}", "terrain_level.support_fraction"},
      {"terrain_level: {descent_speed: 0}", "terrain_level.descent_speed"},
      {"terrain_level: {descent_speed: .nan}", "terrain_level.descent_speed"},
      {"terrain_level: {search_step: 0.5}", "terrain_level.search_step"},
      {"terrain_level: {search_positions: -1}", "terrain_level.search_positions"},
      {"terrain_level: {search_positions: 65}", "terrain_level.search_positions"},
      {"terrain_level: {search_positions: 2.5}", "terrain_level.search_positions"},
      {"terrain_level: {extreme_descent: -0.01}", "terrain_level.extreme_descent"},
      {"terrain_level: {extreme_tilt: 0.6}", "terrain_level.extreme_tilt"},
      {"terrain_level: {extreme_tilt: -0.1}", "terrain_level.extreme_tilt"},
      {"terrain_level: {collision_lag: 0.001}", "terrain_level.collision_lag"},
      {"terrain_level: {collision_lag: 0.1}", "terrain_level.collision_lag"},
      {"terrain_level: {paused_step_descent_speed: 0}", "terrain_level.paused_step_descent_speed"},
      {"terrain_level: {paused_step_descent_high_factor: 0.5}",
       "terrain_level.paused_step_descent_high_factor"},
      {"terrain_level: {trial_depth: 0}", "terrain_level.trial_depth"},
      {"terrain_level: {skip_patience: 0}", "terrain_level.skip_patience"},
      {"terrain_level: {skip_patience: .inf}", "terrain_level.skip_patience"},
      {"terrain_level: {trial_depth: 2}", "terrain_level.trial_depth"},
      {"terrain_level: {sink_depth: -0.01}", "terrain_level.sink_depth"},
      {"terrain_level: {sink_depth: .nan}", "terrain_level.sink_depth"},
      {"terrain_level: {extreme_rate: 0}", "terrain_level.extreme_rate"},
      {"terrain_level: {obstacle_raise: 0.3}", "terrain_level.obstacle_raise"},
      {"terrain_level: {obstacle_tilt: -0.1}", "terrain_level.obstacle_tilt"},
      {"terrain_level: {obstacle_hold: .inf}", "terrain_level.obstacle_hold"},
      {"terrain_level: {deep_foothold_readings: 1}", "terrain_level.deep_foothold_readings"},
      {"terrain_level: {deep_foothold_readings: 101}", "terrain_level.deep_foothold_readings"},
      {"terrain_level: {deep_foothold_readings: 3.5}", "terrain_level.deep_foothold_readings"},
      {"movement: {stroke: 0.6}", "movement.stroke"},
      {"movement: {turn_stroke: -0.01}", "movement.turn_stroke"},
      {"movement: {turn_stroke: .nan}", "movement.turn_stroke"},
      {"movement: {step_height: 0}", "movement.step_height"},
      {"movement: {lift_before_swing: -0.1}", "movement.lift_before_swing"},
      {"movement: {lift_before_swing: 1.5}", "movement.lift_before_swing"},
      {"movement: {step_speed: .inf}", "movement.step_speed"},
      {"movement: {step_speed: fast}", "movement.step_speed"},
      {"movement: {latch_support: 1}", "movement.latch_support"},
  };
  for (const auto& [yaml, field] : cases) {
    EXPECT_TRUE(RejectsAt(kMinimal + yaml + "\n", 3, field)) << yaml;
  }
}

TEST(ScenarioFile, TheDriveLevelsDropSensingIsRead) {
  const Scenario s =
      Parse(kMinimal + "drive_level: {drop_sensing: false, cliff_drop: 0.2, back_off_turn: 0}\n");
  EXPECT_FALSE(s.drive_level.drop_sensing);
  EXPECT_EQ(s.drive_level.cliff_drop, 0.2);
  EXPECT_EQ(s.drive_level.back_off_turn, 0.0);
  const Scenario plain = Parse(kMinimal);
  EXPECT_TRUE(plain.drive_level.drop_sensing);
  EXPECT_EQ(plain.drive_level.cliff_drop, 0.0);  // from the robot
  EXPECT_EQ(plain.drive_level.back_off_turn, DriveConfig{}.back_off_turn);
  for (const auto& [yaml, field] : std::vector<std::pair<std::string, std::string>>{
           {"drive_level: {cliff_drop: 0}", "drive_level.cliff_drop"},
           {"drive_level: {cliff_drop: 3}", "drive_level.cliff_drop"},
           {"drive_level: {cliff_drop: .nan}", "drive_level.cliff_drop"},
           {"drive_level: {drop_sensing: maybe}", "drive_level.drop_sensing"},
           {"drive_level: {back_off_turn: -0.1}", "drive_level.back_off_turn"},
           {"drive_level: {back_off_turn: 4}", "drive_level.back_off_turn"},
           {"drive_level: {whiskers: false}", "drive_level.whiskers"}}) {
    EXPECT_TRUE(RejectsAt(kMinimal + yaml + "\n", 3, field)) << yaml;
  }
}

TEST(ScenarioFile, GoalsInEachForm) {
  EXPECT_EQ(Parse(kMinimal + "goal: none\n").goal.kind, Goal::Kind::kNone);
  EXPECT_EQ(Parse(kMinimal + "goal:\n").goal.kind, Goal::Kind::kNone);
  const Goal y = Parse(kMinimal + "goal: {y: -2}\n").goal;
  EXPECT_EQ(y.kind, Goal::Kind::kY);
  EXPECT_EQ(y.value, -2.0);
  const Goal yaw = Parse(kMinimal + "goal: {yaw_deg: 180}\n").goal;
  EXPECT_EQ(yaw.kind, Goal::Kind::kYaw);
  EXPECT_NEAR(yaw.value, std::numbers::pi, 1e-12);
}

TEST(ScenarioFile, ARobotPathIsRelativeToTheScenarioFolder) {
  const Scenario s = ParseScenarioYaml("name: x\nrobot: ../robots/hexapod3.yaml\n", "x.yaml",
                                       kSourceDir + "/scenarios");
  EXPECT_TRUE(std::filesystem::equivalent(s.robot_file, kSourceDir + "/robots/hexapod3.yaml"))
      << s.robot_file;
  const Scenario by_name = Parse("name: x\nrobot: quadruped3\n");
  EXPECT_TRUE(by_name.robot_file.ends_with("robots/quadruped3.yaml")) << by_name.robot_file;
}

TEST(ScenarioFile, TheExampleInTheDocsLoads) {
  std::ifstream in(kSourceDir + "/docs/scenarios.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::size_t begin = text.find("```yaml\n", text.find("## Example"));
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = text.find("```", begin + 8);
  const Scenario s = Parse(text.substr(begin + 8, end - begin - 8));
  EXPECT_EQ(s.name, "step-up-10cm");
  EXPECT_EQ(s.terrain.size(), 2u);
  EXPECT_EQ(s.commands.size(), 2u);
}

TEST(ScenarioFile, TerrainTypesHaveTheirFileNames) {
  EXPECT_STREQ(ToString(TerrainFeature::Type::kFlat), "flat");
  EXPECT_STREQ(ToString(TerrainFeature::Type::kStairs), "stairs");
  EXPECT_STREQ(ToString(TerrainFeature::Type::kSoft), "soft");
}

// A robot outside the sizes the defaults were tuned on gets them scaled (size_scaling.h) and,
// if smaller, a finer height field; what the scenario or the robot file sets is taken as written.
TEST(ScenarioFile, ScalesTheDefaultsToTheRobotsSize) {
  const Scenario small = Parse(
      "name: x\nrobot: hexapod3-small\nlevels: {posture: true, terrain: true, movement: true}\n");
  // the stroke scaled too, and kept within the feet's reach (4.4 cm either way)
  const RobotModel small_robot = LoadRobotFile(ResolveRobotPath("hexapod3-small"));
  EXPECT_DOUBLE_EQ(
      small.movement.stroke,
      std::min(0.625 * MovementConfig{}.stroke, kStrokeReachFraction * StrokeReach(small_robot)));
  EXPECT_DOUBLE_EQ(small.movement.step_height, 0.625 * MovementConfig{}.step_height);
  EXPECT_DOUBLE_EQ(small.terrain_level.descent_speed, 0.625 * TerrainConfig{}.descent_speed);
  EXPECT_DOUBLE_EQ(small.posture_level.max_foot_speed, 0.625 * BalanceConfig{}.max_foot_speed);
  EXPECT_DOUBLE_EQ(small.physics.terrain_resolution, 0.625 * PhysicsSettings{}.terrain_resolution);

  const Scenario set = Parse(
      "name: x\nrobot: hexapod3-small\nlevels: {posture: true, terrain: true, movement: true}\n"
      "movement: {step_height: 0.02}\nphysics: {terrain_resolution: 0.03}\n");
  EXPECT_DOUBLE_EQ(set.movement.step_height, 0.02);
  EXPECT_DOUBLE_EQ(set.physics.terrain_resolution, 0.03);

  // larger: scaled by 2, the height field as it is; hexapod3 itself: the defaults, and its
  // robot file's walking section
  const Scenario large = Parse("name: x\nrobot: hexapod3-large\n");
  EXPECT_DOUBLE_EQ(large.terrain_level.trial_depth, 2 * TerrainConfig{}.trial_depth);
  EXPECT_DOUBLE_EQ(large.terrain_level.sink_depth, 2 * TerrainConfig{}.sink_depth);
  EXPECT_DOUBLE_EQ(large.physics.terrain_resolution, PhysicsSettings{}.terrain_resolution);
  const Scenario tuned =
      Parse("name: x\nrobot: hexapod3\nlevels: {posture: true, terrain: true, movement: true}\n");
  EXPECT_EQ(tuned.movement.step_height, MovementConfig{}.step_height);
  EXPECT_EQ(tuned.movement.stroke, 0.07);
  EXPECT_EQ(tuned.physics.terrain_resolution, PhysicsSettings{}.terrain_resolution);
}

// the shipped scenarios

std::vector<std::filesystem::path> ShippedScenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(kSourceDir + "/scenarios")) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  return files;
}

TEST(ShippedScenarios, EveryFileUnderScenariosLoads) {
  const std::vector<std::filesystem::path> files = ShippedScenarios();
  EXPECT_GE(files.size(), 13u);
  for (const std::filesystem::path& file : files) {
    try {
      const Scenario s = LoadScenarioFile(file.string());
      EXPECT_EQ(s.name, file.parent_path().filename() == "terrain"
                            ? "terrain-" + file.stem().string()
                            : file.stem().string());
      EXPECT_TRUE(std::filesystem::is_regular_file(s.robot_file)) << s.robot_file;
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(ShippedScenarios, EachTerrainFileHoldsOneFeatureOfItsType) {
  int count = 0;
  for (const std::filesystem::path& file : ShippedScenarios()) {
    if (file.parent_path().filename() != "terrain") continue;
    ++count;
    const Scenario s = LoadScenarioFile(file.string());
    ASSERT_EQ(s.terrain.size(), 1u) << file;
    EXPECT_EQ(ToString(s.terrain[0].type), file.stem().string());
    EXPECT_EQ(s.duration, 5.0) << file;
    EXPECT_TRUE(s.levels.posture) << file;
    EXPECT_FALSE(s.levels.terrain || s.levels.movement || s.levels.drive) << file;
    EXPECT_TRUE(s.robot_file.ends_with("robots/genghis2.yaml")) << file;
  }
  EXPECT_EQ(count, 11);
}

TEST(ShippedScenarios, StandFlatIsGenghisStandingOnFlatGround) {
  const Scenario s = LoadScenarioFile(kSourceDir + "/scenarios/stand-flat.yaml");
  EXPECT_TRUE(s.robot_file.ends_with("robots/genghis2.yaml")) << s.robot_file;
  EXPECT_TRUE(s.terrain.empty());
  EXPECT_EQ(s.duration, 5.0);
  EXPECT_EQ(s.goal.kind, Goal::Kind::kNone);
  EXPECT_TRUE(s.levels.posture);
  EXPECT_FALSE(s.levels.terrain || s.levels.movement || s.levels.drive);
}

// rejections: each names the file, the line and the field

TEST(ScenarioFileRejects, UnknownTopLevelKey) {
  const std::string yaml = kExample + "gravity: 9.81\n";
  EXPECT_TRUE(RejectsAt(yaml, 31, "gravity"));
  EXPECT_NE(RejectionOf(yaml).find("name, robot, duration"), std::string::npos);
}

TEST(ScenarioFileRejects, DuplicateKey) {
  EXPECT_TRUE(RejectsAt(kExample + "seed: 8\n", 31, "seed"));
}

TEST(ScenarioFileRejects, UnknownKeyInAFeatureOrAMap) {
  ExpectRejections({
      {"{type: wall, x: 3.0, height: 0.5}", "{type: wall, x: 3.0, height: 0.5, width: 1}", 12,
       "terrain[4].width"},
      {"  - type: flat\n", "  - type: flat\n    x: 2\n", 19, "terrain[10].x"},
      {"yaw_deg: 90}", "yaw_deg: 90, z: 1}", 5, "start.z"},
      {"drive: true}", "drive: true, walk: true}", 6, "levels.walk"},
      {"turn: -0.25}", "turn: -0.25, lift: 1}", 21, "commands[1].lift"},
      {"angle_noise: 0.01}", "angle_noise: 0.01, drift: 1}", 22, "faults.drift"},
      {"  terrain_resolution: 0.005\n", "  terrain_resolution: 0.005\n  gravity: 9.8\n", 31,
       "physics.gravity"},
  });
}

TEST(ScenarioFileRejects, UnknownTerrainTypeListsTheKnownOnes) {
  const std::string yaml = Replaced(kExample, "type: cliff", "type: chasm");
  EXPECT_TRUE(RejectsAt(yaml, 13, "terrain[5].type"));
  EXPECT_NE(RejectionOf(yaml).find(
                "flat, step, box, hole, ditch, wall, cliff, slope, rough, stairs, soft, got chasm"),
            std::string::npos)
      << RejectionOf(yaml);
}

TEST(ScenarioFileRejects, MissingKey) {
  ExpectRejections({
      {"{type: step, x: 0.6, height: 0.10}", "{type: step, x: 0.6}", 8, "terrain[0].height"},
      {"{type: box, center: [1.0, 0.2], ", "{type: box, ", 9, "terrain[1].center"},
      {"{type: cliff, x: 4.0}", "{x: 4.0}", 13, "terrain[5].type"},
      {"count: 4, ", "", 16, "terrain[8].count"},
      {"{t: 30, speed: 0.5, turn: -0.25}", "{t: 30, speed: 0.5}", 21, "commands[1].turn"},
  });
  EXPECT_NE(RejectionOf(Replaced(kExample, "count: 4, ", "")).find("missing"), std::string::npos);
  EXPECT_TRUE(RejectsAt("robot: genghis2\n", 1, "name"));
  EXPECT_TRUE(RejectsAt("name: x\nduration: 5\n", 1, "robot"));
}

TEST(ScenarioFileRejects, WrongType) {
  ExpectRejections({
      {"duration: 90", "duration: long", 3, "duration"},
      {"duration: 90", "duration: \"90\"", 3, "duration"},
      {"duration: 90", "duration: [90]", 3, "duration"},
      {"seed: 7", "seed: -7", 4, "seed"},
      {"seed: 7", "seed: 7.5", 4, "seed"},
      {"movement: true", "movement: yes please", 6, "levels.movement"},
      {"center: [1.0, 0.2]", "center: [1.0]", 9, "terrain[1].center"},
      {"center: [1.0, 0.2]", "center: {x: 1}", 9, "terrain[1].center"},
      {"size: [1, 2]", "size: [1, wide]", 17, "terrain[9].size[1]"},
      {"count: 4", "count: 4.5", 16, "terrain[8].count"},
      {"start: {x: 0.1,", "start: {x: near,", 5, "start.x"},
      {"name: step-up-10cm", "name: {a: b}", 1, "name"},
      {"goal: {x: 1.5}", "goal: [1.5]", 23, "goal"},
      {"goal: {x: 1.5}", "goal: somewhere", 23, "goal"},
  });
  EXPECT_TRUE(RejectsAt(kMinimal + "terrain: {type: flat}\n", 3, "terrain"));
  EXPECT_TRUE(RejectsAt(kMinimal + "commands: {t: 0, speed: 0, turn: 0}\n", 3, "commands"));
  EXPECT_EQ(RejectionOf("- name: x\n").rfind("test.yaml:1: expected a map, got ", 0), 0u)
      << RejectionOf("- name: x\n");
}

TEST(ScenarioFileRejects, OutOfRange) {
  ExpectRejections({
      {"duration: 90", "duration: 0", 3, "duration"},
      {"duration: 90", "duration: 3601", 3, "duration"},
      {"{t: 2, speed: 1,", "{t: 2, speed: 1.5,", 20, "commands[0].speed"},
      {"turn: -0.25", "turn: -1.01", 21, "commands[1].turn"},
      {"{t: 2,", "{t: -1,", 20, "commands[0].t"},
      {"missed_contact_rate: 0.1", "missed_contact_rate: 1.1", 22, "faults.missed_contact_rate"},
      {"load_noise: 0.05", "load_noise: -0.05", 22, "faults.load_noise"},
      {"angle_noise: 0.01", "angle_noise: -1", 22, "faults.angle_noise"},
      {"height: 0.10}", "height: 0}", 8, "terrain[0].height"},
      {"height: 0.10}", "height: 1.5}", 8, "terrain[0].height"},
      {"size: [0.3, 0.4]", "size: [0.3, 0]", 9, "terrain[1].size"},
      {"height: 0.05}", "height: 2.5}", 9, "terrain[1].height"},
      {"depth: 0.1}", "depth: 0}", 10, "terrain[2].depth"},
      {"width: 0.15", "width: 6", 11, "terrain[3].width"},
      {"depth: 0.3}", "depth: -0.3}", 11, "terrain[3].depth"},
      {"height: 0.5}", "height: -0.5}", 12, "terrain[4].height"},
      {"length: 1.0", "length: 0", 14, "terrain[6].length"},
      {"angle_deg: -20", "angle_deg: 46", 14, "terrain[6].angle_deg"},
      {"angle_deg: -20", "angle_deg: 0", 14, "terrain[6].angle_deg"},
      {"x: [0.5, 1.5]", "x: [1.5, 0.5]", 15, "terrain[7].x"},
      {"y: [-1, 1]", "y: [1, 1]", 15, "terrain[7].y"},
      {"amplitude: 0.02", "amplitude: 0.6", 15, "terrain[7].amplitude"},
      {"cell: 0.05", "cell: 0.001", 15, "terrain[7].cell"},
      {"count: 4", "count: 0", 16, "terrain[8].count"},
      {"count: 4", "count: 101", 16, "terrain[8].count"},
      {"rise: -0.05", "rise: 0.6", 16, "terrain[8].rise"},
      {"run: 0.2", "run: 0", 16, "terrain[8].run"},
      {"sink: 0.02", "sink: 0.51", 17, "terrain[9].sink"},
      {"tile: 0.25", "tile: 0.001", 17, "terrain[9].tile"},
      {"tile: 0.25", "tile: -1", 17, "terrain[9].tile"},
      {"tile: 0.25", "tile: 0.015", 17, "terrain[9].tile"},  // 67 x 134 tiles
      {"timestep: 0.002", "timestep: 0.00005", 25, "physics.timestep"},
      {"timestep: 0.002", "timestep: 0.02", 25, "physics.timestep"},
      {"control_period: 0.02", "control_period: 0.2", 26, "physics.control_period"},
      {"friction: 0.8", "friction: 0", 27, "physics.friction"},
      {"contact_timeconst: 0.01", "contact_timeconst: 0.2", 28, "physics.contact_timeconst"},
      {"contact_dampratio: 0.7", "contact_dampratio: 11", 29, "physics.contact_dampratio"},
      {"terrain_resolution: 0.005", "terrain_resolution: 0.001", 30, "physics.terrain_resolution"},
  });
  // rough ground of more than 10^7 cells: 4000 x 4000 over 20 m, the whole width without a y
  // range
  EXPECT_TRUE(RejectsAt(
      kMinimal + "terrain:\n  - {type: rough, x: [0, 20], amplitude: 0.02, cell: 0.005}\n", 4,
      "terrain[0].cell"));
  EXPECT_EQ(RejectionOf(kMinimal +
                        "terrain:\n  - {type: rough, x: [0, 12], amplitude: 0.02, cell: 0.005}\n"),
            "");  // 2400 x 4000
  const std::string message = RejectionOf(Replaced(kExample, "duration: 90", "duration: 0"));
  EXPECT_NE(message.find("expected a number in (0, 3600] (s), got 0"), std::string::npos)
      << message;
}

TEST(ScenarioFileRejects, ControlPeriodThatIsNotAMultipleOfTheTimestep) {
  ExpectRejections({
      {"control_period: 0.02", "control_period: 0.025", 26, "physics.control_period"},
      {"control_period: 0.02", "control_period: 0.001", 26, "physics.control_period"},
  });
  // the default control period 0.01 s with a timestep that does not divide it
  EXPECT_TRUE(RejectsAt(kMinimal + "physics: {timestep: 0.003}\n", 3, "physics.timestep"));
  EXPECT_EQ(Parse(kMinimal + "physics: {timestep: 0.0001, control_period: 0.0003}\n")
                .physics.control_period,
            0.0003);
}

TEST(ScenarioFileRejects, ContactTimeconstUnderTwoTimesteps) {
  ExpectRejections(
      {{"contact_timeconst: 0.01", "contact_timeconst: 0.003", 28, "physics.contact_timeconst"}});
  // the default time constant 0.005 s with a timestep of 0.005 s
  EXPECT_TRUE(RejectsAt(kMinimal + "physics: {timestep: 0.005}\n", 3, "physics.timestep"));
}

TEST(ScenarioFileRejects, CommandTimesThatDoNotIncrease) {
  ExpectRejections({
      {"{t: 30,", "{t: 2,", 21, "commands[1].t"},
      {"{t: 30,", "{t: 1,", 21, "commands[1].t"},
  });
}

TEST(ScenarioFileRejects, GoalWithTwoKeysOrNone) {
  ExpectRejections({
      {"goal: {x: 1.5}", "goal: {x: 1.5, y: 1}", 23, "goal"},
      {"goal: {x: 1.5}", "goal: {}", 23, "goal"},
  });
  EXPECT_NE(RejectionOf(Replaced(kExample, "goal: {x: 1.5}", "goal: {x: 1.5, y: 1}"))
                .find("exactly one of x, y, yaw_deg"),
            std::string::npos);
}

TEST(ScenarioFileRejects, GoalWithAnUnknownKey) {
  ExpectRejections({{"goal: {x: 1.5}", "goal: {z: 1.5}", 23, "goal.z"}});
}

TEST(ScenarioFileRejects, RobotThatDoesNotExist) {
  ExpectRejections({
      {"robot: genghis2", "robot: genghis3", 2, "robot"},
      {"robot: genghis2", "robot: robots/nowhere.yaml", 2, "robot"},
      {"robot: genghis2", "robot: \"\"", 2, "robot"},
  });
  const std::string message = RejectionOf(Replaced(kExample, "robot: genghis2", "robot: x"));
  EXPECT_NE(message.find("shipped robot (genghis2, "), std::string::npos) << message;
  EXPECT_NE(message.find("hexapod3"), std::string::npos) << message;
}

TEST(ScenarioFileRejects, NaNAndInfinity) {
  ExpectRejections({
      {"duration: 90", "duration: .nan", 3, "duration"},
      {"x: 0.6", "x: .inf", 8, "terrain[0].x"},
      {"center: [1.0, 0.2]", "center: [1.0, -.inf]", 9, "terrain[1].center[1]"},
      {"speed: 0.5", "speed: .NaN", 21, "commands[1].speed"},
      {"goal: {x: 1.5}", "goal: {x: .nan}", 23, "goal.x"},
      {"friction: 0.8", "friction: .inf", 27, "physics.friction"},
  });
}

TEST(ScenarioFileRejects, AnEmptyFile) {
  EXPECT_EQ(RejectionOf("").rfind("test.yaml:1: expected a YAML document, got an empty file", 0),
            0u)
      << RejectionOf("");
  EXPECT_EQ(RejectionOf("# nothing\n").rfind("test.yaml:1: expected ", 0), 0u)
      << RejectionOf("# nothing\n");
}

TEST(ScenarioFileRejects, AYamlSyntaxErrorWithItsLine) {
  const std::string message = RejectionOf("name: x\nrobot: genghis2\nterrain: [{type: flat}\n");
  EXPECT_EQ(message.rfind("test.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("invalid YAML"), std::string::npos) << message;
  EXPECT_NE(message.find(":4:"), std::string::npos) << message;
}

TEST(ScenarioFileRejects, AFileThatCannotBeOpened) {
  try {
    LoadScenarioFile("/nonexistent/scenario.yaml");
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/scenario.yaml: ", 0), 0u) << e.what();
  }
}

// the controller and the course keys

TEST(ScenarioFile, TheControllerIsTerrapodUnlessTheFixedTripodIsChosen) {
  const Scenario plain = Parse(kMinimal);
  EXPECT_EQ(plain.controller, ControllerKind::kTerrapod);
  EXPECT_FALSE(plain.difficulty);
  EXPECT_FALSE(plain.fixed_tripod.stroke || plain.fixed_tripod.period);
  const Scenario s = Parse(kMinimal +
                           "controller: fixed-tripod\ndifficulty: 3\n"
                           "fixed_tripod: {stroke: 0.05, step_height: 0.03, period: 0.8, "
                           "duty: 0.6, levelling: false}\n");
  EXPECT_EQ(s.controller, ControllerKind::kFixedTripod);
  EXPECT_EQ(*s.difficulty, 3);
  EXPECT_EQ(*s.fixed_tripod.stroke, 0.05);
  EXPECT_EQ(*s.fixed_tripod.step_height, 0.03);
  EXPECT_EQ(*s.fixed_tripod.period, 0.8);
  EXPECT_EQ(s.fixed_tripod.duty, 0.6);
  EXPECT_FALSE(s.fixed_tripod.levelling);
  EXPECT_EQ(ControllerKindNamed("fixed-tripod"), ControllerKind::kFixedTripod);
  EXPECT_FALSE(ControllerKindNamed("wave"));
}

TEST(ScenarioFileRejects, AnUnknownControllerOrBadGaitOrDifficulty) {
  EXPECT_TRUE(RejectsAt(kMinimal + "controller: wave\n", 3, "controller"));
  EXPECT_NE(RejectionOf(kMinimal + "controller: wave\n").find("terrapod or fixed-tripod"),
            std::string::npos);
  EXPECT_TRUE(RejectsAt(kMinimal + "fixed_tripod: {duty: 0.4}\n", 3, "fixed_tripod.duty"));
  EXPECT_TRUE(RejectsAt(kMinimal + "fixed_tripod: {stroke: -0.1}\n", 3, "fixed_tripod.stroke"));
  EXPECT_TRUE(RejectsAt(kMinimal + "fixed_tripod: {period: 0}\n", 3, "fixed_tripod.period"));
  EXPECT_TRUE(
      RejectsAt(kMinimal + "fixed_tripod: {step_height: 0}\n", 3, "fixed_tripod.step_height"));
  EXPECT_TRUE(RejectsAt(kMinimal + "fixed_tripod: {speed: 1}\n", 3, "fixed_tripod.speed"));
  EXPECT_TRUE(RejectsAt(kMinimal + "difficulty: 0\n", 3, "difficulty"));
  EXPECT_TRUE(RejectsAt(kMinimal + "difficulty: 6\n", 3, "difficulty"));
  EXPECT_TRUE(RejectsAt(kMinimal + "difficulty: 2.5\n", 3, "difficulty"));
}

// the movement level's start tokens and imposed step order (genghis2's ring: 1-3-5-6-4-2)

TEST(ScenarioFile, TheMovementStartAndStepOrderAreReadAsTheRingHasThem) {
  const Scenario plain = Parse(kMinimal);
  EXPECT_FALSE(plain.movement.start_token_holders);
  EXPECT_EQ(plain.movement.step_order.length, 0);

  const Scenario both = Parse(kMinimal +
                              "movement: {start_both_tokens: [2, 3, 6], "
                              "step_order: [6, 4, 2, 5, 3, 1, 6]}\n");
  // tokens 1-3 and 3-5 with leg 3, 5-6 and 6-4 with leg 6, 4-2 and 2-1 with leg 2 (0-based)
  ASSERT_TRUE(both.movement.start_token_holders);
  const std::array<int, kMaxLegs> tripod{2, 2, 5, 5, 1, 1};
  for (int k = 0; k < 6; ++k) EXPECT_EQ((*both.movement.start_token_holders)[k], tripod[k]) << k;
  const std::vector<int> order = {5, 3, 1, 4, 2, 0, 5};
  ASSERT_EQ(both.movement.step_order.length, 7);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(both.movement.step_order.legs[k], order[k]) << k;

  const Scenario holders =
      Parse(kMinimal + "movement:\n  start_token_holders: [3, 5, 6, 4, 2, 2]\n");
  ASSERT_TRUE(holders.movement.start_token_holders);
  const std::array<int, kMaxLegs> wave{2, 4, 5, 3, 1, 1};
  for (int k = 0; k < 6; ++k) EXPECT_EQ((*holders.movement.start_token_holders)[k], wave[k]) << k;
}

TEST(ScenarioFileRejects, MovementTokensAndStepOrdersTheRobotCannotUse) {
  const std::string m = kMinimal + "movement:\n";  // its keys on line 4
  EXPECT_TRUE(
      RejectsAt(m + "  start_both_tokens: [1, 4, 7]\n", 4, "movement.start_both_tokens[2]"));
  EXPECT_TRUE(RejectsAt(m + "  start_both_tokens: [1, 1]\n", 4, "movement.start_both_tokens[1]"));
  const std::string neighbours = m + "  start_both_tokens: [1, 3, 6]\n";
  EXPECT_TRUE(RejectsAt(neighbours, 4, "movement.start_both_tokens[1]"));
  EXPECT_NE(RejectionOf(neighbours).find("ring neighbour of leg 1 (ring 1-3-5-6-4-2;"),
            std::string::npos)
      << RejectionOf(neighbours);
  EXPECT_TRUE(RejectsAt(m + "  start_both_tokens: [1, 4]\n", 4, "movement.start_both_tokens"));
  EXPECT_TRUE(RejectsAt(m + "  start_both_tokens: 1\n", 4, "movement.start_both_tokens"));

  const std::string short_list = m + "  start_token_holders: [3, 5, 6]\n";
  EXPECT_TRUE(RejectsAt(short_list, 4, "movement.start_token_holders"));
  EXPECT_NE(RejectionOf(short_list).find("expected a list of 6 legs"), std::string::npos)
      << RejectionOf(short_list);
  EXPECT_TRUE(RejectsAt(m + "  start_token_holders: [3, 5, 6, 4, 2, 5]\n", 4,
                        "movement.start_token_holders[5]"));  // token 2-1 to leg 5
  EXPECT_TRUE(RejectsAt(m + "  start_token_holders: [3, 5, 6, 4, 2, 0]\n", 4,
                        "movement.start_token_holders[5]"));
  EXPECT_TRUE(RejectsAt(m + "  start_token_holders: [3, 5, 6, 4, 2, 1]\n", 4,
                        "movement.start_token_holders"));  // every token the same way: deadlock
  EXPECT_TRUE(
      RejectsAt(m + "  start_both_tokens: [1, 4, 5]\n  start_token_holders: [3, 5, 6, 4, 2, 2]\n",
                5, "movement.start_token_holders"));

  const std::string missing = m + "  step_order: [1, 2, 3]\n";
  EXPECT_TRUE(RejectsAt(missing, 4, "movement.step_order"));
  EXPECT_NE(RejectionOf(missing).find("leg 4 would never step"), std::string::npos)
      << RejectionOf(missing);
  EXPECT_TRUE(RejectsAt(m + "  step_order: [1, 2, 3, 4, 5, 6, 7]\n", 4, "movement.step_order[6]"));
  std::string too_long = m + "  step_order: [1, 2, 3, 4, 5, 6";
  for (int k = 6; k < kMaxStepOrder + 1; ++k) too_long += ", 1";
  EXPECT_TRUE(RejectsAt(too_long + "]\n", 4, "movement.step_order"));
  EXPECT_TRUE(RejectsAt(m + "  order: [1]\n", 4, "movement.order"));
  EXPECT_TRUE(RejectsAt(kMinimal + "movement: [1, 4, 5]\n", 3, "movement"));
}

}  // namespace
}  // namespace terrapod
