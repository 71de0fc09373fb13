// What a run measured, tick by tick, from the simulation's ground truth (not from the robot's
// sensors): falls, progress toward the goal, distance and speed, support and stability, and the
// Rule 1 check. Definitions are those of docs/results.md.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "sim/expectations.h"
#include "sim/world.h"
#include "terrapod/controller.h"
#include "terrapod/io/scenario.h"

namespace terrapod::sim {

struct RunMetrics {
  double sim_time = 0.0;
  bool success = false;
  std::optional<double> goal_time;
  bool fell = false;
  bool stuck = false;
  double distance = 0.0;
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();
  double mean_speed = 0.0;
  double yaw_change = 0.0;  // rad, unwrapped
  double mean_yaw_rate = 0.0;
  std::array<int, kMaxLegs> steps{};
  std::array<int, kMaxLegs> foothold_searches{};  // foothold searches begun
  std::array<int, kMaxLegs> foothold_failures{};  // searches that found no ground, failed trials,
                                                  // footholds that sank
  std::array<int, kMaxLegs> skips{};              // skipping manoeuvres over obstacles
  int leg_count = 0;
  int rule1_violations = 0;
  // ticks in which two ring neighbours were both in the air for a step as the controller
  // commanded it (StepInTheAir): the token ring forbids it, so anything but 0 is a gait bug.
  // rule1_violations is what the ground felt: a supporting foot off the ground counts there.
  int rule1_commanded_violations = 0;
  std::optional<double> min_stability_margin;
  std::optional<double> all_feet_contact_time;
  // when the robot had settled after its release: every foot down for kSettleTime together
  std::optional<double> settled_time;
  // the last tick's: the feet on the ground, and the underside of the body above the ground
  // below its centre (m; what the terrain-adaptation experiments ask of the end)
  int feet_down_at_end = 0;
  double clearance_at_end = 0.0;
  int joint_limit_hits = 0;
  int direction_inversions = 0;
  // the scenario's expectations, judged when the run ends; success needs all of them met
  std::vector<ExpectationVerdict> expectations;
};

// Whether each foot touches the ground now, from the simulation.
std::array<bool, kMaxLegs> FeetOnGround(const World& world);

// Whether each leg touches the ground (or anything else not of the robot) now with one of its
// links away from its foot, outside the foot's touch sensor: a leg resting on its shin, which
// its joint loads read as a foot on the ground.
std::array<bool, kMaxLegs> LinksOnGround(const World& world);

// Signed distance from point c to the edge of the convex hull of the points (positive inside;
// for fewer than 3 points, minus the distance to the segment or point). -infinity if none.
double StabilityMargin(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& c);

class MetricsRecorder {
 public:
  MetricsRecorder(const World& world, const Scenario& scenario);

  // After each physics step: which feet touched the ground during the tick.
  void AfterPhysicsStep(const World& world);
  // After each control tick at time t.
  void Record(const World& world, const ControllerState& state, double t);
  // True once the run should stop: goal reached, fallen or stuck.
  bool Finished() const { return metrics_.success || metrics_.fell || metrics_.stuck; }
  // The metrics, closed at time t (the success of a run without a goal is decided here).
  RunMetrics Finish(double t);

  const RunMetrics& metrics() const { return metrics_; }
  // The feet down in the last recorded tick: those that touched the ground at any of its
  // physics steps. A loaded foot's contact can flicker from one 2 ms step to the next (the
  // contact solver's bounce), which an instant's reading would count as a raised foot.
  const std::array<bool, kMaxLegs>& feet_down() const { return feet_down_; }

 private:
  double GoalProgress(const World& world) const;

  Scenario scenario_;
  RunMetrics metrics_;
  std::array<bool, kMaxLegs> touched_{};    // during the tick so far
  std::array<bool, kMaxLegs> feet_down_{};  // during the last recorded tick
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_ = Eigen::Vector2d::Zero();
  double last_yaw_ = 0.0;
  double resting_since_ = -1.0;   // when the body came to rest on the ground, or -1
  double all_down_since_ = -1.0;  // since when every foot is down, or -1
  double best_progress_ = -1e9;
  double progress_time_ = 0.0;  // last time the progress toward the goal improved
};

// Stuck: no progress toward the goal for this long.
inline constexpr double kStuckTime = 20.0;  // s
// Fallen: roll or pitch beyond this, or resting on the ground with too few feet this long.
inline constexpr double kFallAngle = 60.0 * M_PI / 180.0;
inline constexpr double kRestingFallTime = 2.0;  // s
// Settled after the release: every foot on the ground together for this long.
inline constexpr double kSettleTime = 1.0;  // s
// A walking robot's release is over by then in any case.
inline constexpr double kReleaseTimeout = 3.0;  // s

}  // namespace terrapod::sim
