// The classic fixed periodic tripod gait, the baseline terrapod is measured against: the
// controller of most hobby hexapods (PhantomX class). Two tripods, alternate legs of the
// neighbour ring, step in antiphase; every foot follows its preset trajectory
// (baseline/tripod_trajectory.h) in the body frame whatever the ground does. No ground sensing:
// it reads only the inclinometer, where the robot has one, to level the body.
//
//   reads   DriveCommand speed and turn; SensorFrame pitch and roll (levelling only)
//   writes  JointTargets: the inverse kinematics of each foot's trajectory point
//
// Turning is by per-side stroke (the paper's eqs. 9-10 hold for it too): left legs stroke
// S (speed - turn), right legs S (speed + turn), scaled so neither exceeds S. A stroke change
// is slewed over one cycle, so the feet never jump. Step() neither allocates nor throws.
#pragma once

#include <array>
#include <optional>

#include "terrapod/baseline/tripod_trajectory.h"
#include "terrapod/model/robot_model.h"
#include "terrapod/robot_interface.h"

namespace terrapod {

// The tuning found on flat ground (docs/baseline.md says how, bench/tune_fixed_tripod.cc is
// the sweep): the fastest gait both shipped hexapods hold without falling, with the servos
// below 80 % of their top speed, never all feet off the ground at once, and a straight course.
inline constexpr double kTunedDuty = 0.6;             // beta: some overlap of the two tripods
inline constexpr double kTunedStrokeFraction = 0.85;  // of TripodLimit::stroke, the fastest
// times the least period the servos allow at that stroke (MinPeriod)
inline constexpr double kTunedPeriodFactor = 1.25;
// step height, as a fraction of the reference foot's depth below its mount
inline constexpr double kTunedStepHeightFraction = 0.4;
// Levelling: an integral of the measured tilt (1/s), bounded (rad).
inline constexpr double kLevellingRate = 2.0;
inline constexpr double kMaxLevelling = 0.35;
// Held in the neutral stance after the release before the first step, s.
inline constexpr double kStartDelay = 0.5;
// The duty factor of the robot's kinematic limit: the least a tripod can have.
inline constexpr double kLimitDuty = 0.5;

// What a scenario may set; every unset value comes from the robot and the tuning above.
struct FixedTripodConfig {
  std::optional<double> stroke;       // m at full speed
  std::optional<double> step_height;  // m
  std::optional<double> period;       // s, one whole cycle
  double duty = kTunedDuty;           // beta, in [0.5, 1): 0.5 is the pure tripod
  bool levelling = true;              // level the body from the inclinometer, where there is one
};

// The gait the controller runs: every value resolved.
struct TripodGait {
  double stroke = 0.0;       // m at full speed
  double step_height = 0.0;  // m
  double period = 0.0;       // s
  double duty = kTunedDuty;
  bool levelling = true;
};

// The configuration with every unset value filled from the robot and the tuning above.
TripodGait TunedTripodGait(const RobotModel& robot, const FixedTripodConfig& config);

struct FixedTripodState {
  double time = 0.0;                         // s since the first tick
  double cycle = 0.0;                        // cycle fraction of tripod A, [0, 1)
  std::array<double, 2> stroke{};            // current stroke, left and right side, m
  double level_pitch = 0.0;                  // levelling correction, rad (nose up positive)
  double level_roll = 0.0;                   // rad (left side down positive)
  std::array<JointAngles, kMaxLegs> q{};     // the last targets
  std::array<Vec3, kMaxLegs> p_BF{};         // the last foot targets, body frame
  std::array<bool, kMaxLegs> transfer{};     // leg in its transfer (swing) phase
  std::array<int, kMaxLegs> steps{};         // transfers begun per leg
  std::array<bool, kMaxLegs> unreachable{};  // the last target was out of reach
};

class FixedTripod {
 public:
  // Throws std::invalid_argument for a gait this robot cannot run (a bad duty, stroke, step
  // height or period).
  FixedTripod(const RobotModel& robot, const FixedTripodConfig& config);

  // One control tick of dt seconds.
  JointTargets Step(const SensorFrame& frame, const DriveCommand& command, double dt) noexcept;
  void Reset() noexcept;

  const TripodGait& gait() const { return gait_; }
  const FixedTripodState& state() const { return state_; }
  // Which tripod a leg belongs to: 0 (ring positions 0, 2, ...) or 1, half a cycle later.
  int Tripod(int leg) const { return tripod_[leg]; }

 private:
  RobotModel robot_;
  TripodGait gait_;
  std::array<int, kMaxLegs> tripod_{};
  FixedTripodState state_;
};

}  // namespace terrapod
