// A scenario as plain data: the robot, the terrain, the commands, the faults and the goal of one
// simulated experiment. Built from a YAML file by io/scenario_file.h (format in
// docs/scenarios.md); run by the simulator (sim/). World frame W: x forward from the start, y left,
// z up, metres; angles in radians here (degrees only in the file).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "terrapod/baseline/fixed_tripod.h"
#include "terrapod/controller.h"
#include "terrapod/io/expectation.h"

namespace terrapod {

// One terrain feature. Features are composable: their heights add up where they overlap.
struct TerrainFeature {
  enum class Type {
    kFlat,
    kStep,
    kBox,
    kHole,
    kDitch,
    kWall,
    kCliff,
    kSlope,
    kRough,
    kStairs,
    kSoft
  };
  Type type = Type::kFlat;
  int line = 0;  // line of the feature in its file, for messages

  double x = 0.0;                                    // step, ditch, wall, cliff, slope, stairs: m
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // box, hole, soft: m
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    // box, hole, soft: extent in x and y, m
  double height = 0.0;                               // step (negative steps down), box, wall: m
  double depth = 0.0;                                // hole, ditch: m, > 0
  double width = 0.0;                                // ditch: extent in x, m
  double length = 0.0;                               // slope: horizontal length of the ramp, m
  double angle = 0.0;                                // slope: rad, negative goes down
  // rough: x range, optional y range (default: the whole width), amplitude (heights within
  // +-amplitude) and cell (side of one square of constant height), m
  Eigen::Vector2d x_range = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> y_range;
  double amplitude = 0.0;
  double cell = 0.0;
  int count = 0;      // stairs: number of steps
  double rise = 0.0;  // stairs: height of one step, m (negative goes down)
  double run = 0.0;   // stairs: depth of one step, m
  double sink = 0.0;  // soft: how far the ground gives way under load, m
  // soft: the side of the square tiles the patch is made of, each giving way under its own load
  // (mud, a bog); 0: one sprung platform under the whole rectangle (a mattress), m
  double tile = 0.0;
};

// A rough feature without a y range is rough for |y| < this, its cells aligned to y = -this, and
// flat beyond: far wider than any simulated world, and it keeps the grid of random cells finite.
inline constexpr double kRoughHalfWidth = 10.0;  // m
// The most cells a rough feature may have: each is a random height held in memory.
inline constexpr double kMaxRoughCells = 1e7;

// The y range a rough feature covers: its own, or the whole width.
inline Eigen::Vector2d RoughYRange(const TerrainFeature& f) {
  return f.y_range.value_or(Eigen::Vector2d(-kRoughHalfWidth, kRoughHalfWidth));
}

// How many cells a rough feature has along x and along y.
inline Eigen::Vector2d RoughCellGrid(const TerrainFeature& f) {
  const Eigen::Vector2d y = RoughYRange(f);
  return Eigen::Vector2d(std::max(0.0, std::ceil((f.x_range.y() - f.x_range.x()) / f.cell)),
                         std::max(0.0, std::ceil((y.y() - y.x()) / f.cell)));
}

// The most tiles a soft feature may be cut into: each is a body of the simulation.
inline constexpr int kMaxSoftTiles = 4096;

// How many tiles a soft feature with a tile size is cut into along x and along y (a side within
// a nanometre of a whole number of tiles gets no sliver of one more).
inline Eigen::Vector2d SoftTileGrid(const TerrainFeature& f) {
  return ((f.size / f.tile).array() - 1e-9).ceil().matrix();
}

struct ScenarioCommand {
  double t = 0.0;      // s, from when this command holds
  double speed = 0.0;  // [-1, 1]
  double turn = 0.0;   // [-1, 1], > 0 turns left
};

// An experiment's push on one leg: at time t, move it horizontally by (dx, dy) in the body
// frame, as a higher level would (the terrain level then skips whatever is in the way).
struct LegMove {
  double t = 0.0;   // s
  int leg = 0;      // 0-based (1-based in the file, as in the paper)
  double dx = 0.0;  // m
  double dy = 0.0;  // m
};

struct Faults {
  double missed_contact_rate = 0.0;  // probability per tick that a contact is not detected
  double load_noise = 0.0;           // N m, standard deviation of the noise on joint loads
  double angle_noise = 0.0;          // rad, standard deviation of the noise on joint angles
};

struct Goal {
  enum class Kind { kNone, kX, kY, kYaw };
  Kind kind = Kind::kNone;
  double value = 0.0;  // m for x and y (world frame), rad for yaw (unwrapped change)
};

// Physics settings: defaults keep the robots stable; a scenario may override each.
struct PhysicsSettings {
  double timestep = 0.002;           // s, one MuJoCo step
  double control_period = 0.01;      // s, one controller tick (a multiple of timestep)
  double friction = 1.0;             // sliding friction coefficient of the feet on the ground
  double contact_timeconst = 0.005;  // s, MuJoCo solref time constant (contact softness)
  double contact_dampratio = 1.0;    // MuJoCo solref damping ratio
  double terrain_resolution = 0.02;  // m, grid step of the terrain height field
};

// Which controller drives the robot: terrapod (this project's) or the baseline fixed tripod.
enum class ControllerKind { kTerrapod, kFixedTripod };
inline constexpr ControllerKind kControllerKinds[] = {ControllerKind::kTerrapod,
                                                      ControllerKind::kFixedTripod};

struct Scenario {
  std::string name;
  std::string file;        // where it was read from ("" for scenarios built in code)
  std::string robot_file;  // resolved path of the robot file
  double duration = 10.0;  // s of simulated time at most
  std::uint64_t seed = 1;
  double start_x = 0.0, start_y = 0.0, start_yaw = 0.0;  // m, m, rad
  Levels levels;
  std::vector<TerrainFeature> terrain;
  std::vector<ScenarioCommand> commands;  // sorted by t; the first at t = 0
  Faults faults;
  Goal goal;
  PhysicsSettings physics;
  // the balances' speed limit and rates (the defaults unless the file sets them)
  BalanceConfig posture_level;
  // which terrain mechanisms run (when the terrain level does), and some of their numbers
  TerrainConfig terrain_level;
  // the driving module's drop sensing (when the drive level runs)
  DriveConfig drive_level;
  std::vector<LegMove> leg_moves;  // sorted by t
  // the movement level's stroke, steps, initial tokens and imposed step order; the tokens and
  // order checked against the robot's neighbour ring on load
  MovementConfig movement;
  ControllerKind controller = ControllerKind::kTerrapod;
  FixedTripodConfig fixed_tripod;   // the baseline's gait, when it is the controller
  std::optional<int> difficulty;    // 1 (easy) to 5 (hard): the grade in a course family
  std::vector<Expectation> expect;  // what the run must show to count as a success
};

const char* ToString(TerrainFeature::Type type);
// The name a scenario file uses: "terrapod" or "fixed-tripod".
const char* ToString(ControllerKind kind);
// The controller of that name, or nullopt.
std::optional<ControllerKind> ControllerKindNamed(const std::string& name);

}  // namespace terrapod
