// The controller's defaults for a robot of any size.
//
// Every default length and speed of the levels' configurations (the stroke, the step's height
// and speed, the descent speeds, the foothold search's steps, the collision lag, the body
// biases' heights, the distance walked back from a cliff, the balances' foot speed) was tuned on
// robots standing 8 to 10 cm high: genghis2 stands 8 cm, hexapod3, quadruped3 and octopod3
// 10 cm (the depth of their reference feet below the leg mounts). A robot standing outside that
// range is taken as a scaled copy of the nearest of them: its defaults are multiplied by the
// ratio of its standing height to that end of the range. Speeds scale as lengths do, so a
// gesture takes as long as on the tuned robots: servos turn as fast whatever the leg's length,
// and their time constants set how long a leg takes to settle. Inside the range nothing changes.
//
// Times, rates, angles, counts and fractions are left alone, and so is anything set explicitly
// afterwards (a robot file's walking section, a scenario's keys).
#pragma once

#include "terrapod/drive/drive_level.h"
#include "terrapod/model/reach.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/movement/movement_level.h"
#include "terrapod/posture/balances.h"
#include "terrapod/terrain/terrain_config.h"

namespace terrapod {

inline constexpr double kTunedStandingHeightMin = 0.08;  // m, genghis2
inline constexpr double kTunedStandingHeightMax = 0.10;  // m, hexapod3, quadruped3, octopod3

// The mean depth of the reference feet below their leg mounts (m).
double StandingHeight(const RobotModel& robot) noexcept;

// The factor a robot's length and speed defaults are scaled by: 1 for a standing height in
// [kTunedStandingHeightMin, kTunedStandingHeightMax], its ratio to the nearer end otherwise.
double SizeScale(const RobotModel& robot) noexcept;

// Multiplies every length and speed in the four configurations by `scale`.
void ScaleLengthsAndSpeeds(double scale, BalanceConfig& posture, TerrainConfig& terrain,
                           MovementConfig& movement, DriveConfig& drive) noexcept;

// The default stroke, scaled, is also kept within what the legs reach: at most
// kStrokeReachFraction of StrokeReach (model/reach.h), the distance every foot can move ahead of
// and behind its reference. A tripod's lone leg on its side is carried a whole stroke behind
// the reference, so a longer stroke runs it into its joint limits (genghis2, whose 2-joint feet
// reach 4.8 cm: its 6 cm default stroke becomes 3.8 cm; its robot file sets 5.5, as the yaw read
// per step group makes every leg step alike). Like the scaling, it applies before a robot
// file's walking section and a scenario's keys, which may set any stroke.
void FitStrokeToReach(const RobotModel& robot, MovementConfig& movement);

// Both, for `robot`: its defaults scaled by SizeScale, and the stroke kept within its reach.
void FitDefaultsToRobot(const RobotModel& robot, BalanceConfig& posture, TerrainConfig& terrain,
                        MovementConfig& movement, DriveConfig& drive);

}  // namespace terrapod
