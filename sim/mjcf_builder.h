// The MuJoCo model of one scenario, as MJCF text generated from the robot file and the terrain:
// no hand-written model per robot. Names follow one scheme so the world can find every part:
//   torso                      the body (free joint), box geom "torso_geom"
//   leg{i}_link{j}, leg{i}_joint{j}, leg{i}_servo{j}   i, j 0-based
//   leg{i}_foot (site), leg{i}_touch (touch sensor: the metrics' ground truth on every robot,
//                              and the foot switch where the robot has one)
//   belly{k}_touch, bumper_touch   contact sensors along the lower body and its front
//   whisker_left, whisker_right    sites of the whiskers, looking along their z axis
//   ir{k}_site                     sites of the infrared range sensors, likewise
//   terrain (height field), soft{k} (sprung platforms on slide joints), all in geom group 2,
//   the group the range rays see (cast once per control tick by the sensor model)
// Collision bits: terrain contype 1; torso conaffinity 1 (terrain only); legs contype 4 and
// conaffinity 1|4 (terrain and other legs, never the torso they are mounted on).
#pragma once

#include <string>
#include <vector>

#include "sim/terrain_map.h"
#include "terrapod/io/scenario.h"
#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/robot_model.h"

namespace terrapod::sim {

// Where the terrain height field sits and how it is scaled (MuJoCo stores heights in [0, 1]).
struct HfieldLayout {
  TerrainMap::Bounds bounds;
  int rows = 0;                // along y
  int cols = 0;                // along x
  std::vector<float> heights;  // rigid ground heights, world frame, row-major (TerrainMap::Sample)
  double z_base = 0.0;         // world height of elevation 0 (the lowest rigid ground)
  double z_range = 0.0;        // world height span of elevation 1
};

HfieldLayout PlanHfield(const Scenario& scenario, const TerrainMap& terrain);

// How the robot is released: level, its body at the reference height above the median ground
// under its feet (higher if the ground under the body would touch it), each leg in the reference
// posture except those over higher ground, which are raised until their links clear it (by
// 5 mm, the foot aside). Every foot and the body's underside start kReleaseClearance above the
// ground under them or higher.
inline constexpr double kReleaseClearance = 0.01;  // m
struct Release {
  double body_z = 0.0;  // world frame, m
  std::array<JointAngles, kMaxLegs> q{};
};
// `hfield`: the ground as MuJoCo will see it, for the raised legs' clearance.
Release PlanRelease(const RobotModel& robot, const Scenario& scenario, const TerrainMap& terrain,
                    const HfieldLayout& hfield);

std::string BuildMjcf(const RobotModel& robot, const Scenario& scenario, const TerrainMap& terrain,
                      const HfieldLayout& hfield, const Release& release);

// Position servo stiffness: the servo reaches its torque limit this far from its target.
inline constexpr double kServoSaturationAngle = 0.1;  // rad
// The geared servo's own damping, as a time constant of its stiffness (damping = kp * this):
// it keeps the legs from springing back when the robot lands.
inline constexpr double kServoDampingTime = 0.02;  // s
// A servo's rotor inertia as its joint feels it, when the robot file does not give it: this for
// a robot standing 8 cm high or more, and for a smaller one this times its size scale
// (terrapod/size_scaling.h) to the fifth power, as a link's inertia scales. (This fixed value
// made the legs of a robot a third of hexapod3's size so sluggish that its loads read wrong.
// Scaled up for a larger one too, it doubled the leg's inertia at twice hexapod3's size, and
// that robot stuck on its step from one start of three; left as it is, it is small beside the
// links' inertia there.)
inline constexpr double kTunedArmature = 0.0005;  // kg m^2
double JointArmature(const RobotModel& robot, const JointModel& joint);

}  // namespace terrapod::sim
