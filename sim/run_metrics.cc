#include "sim/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/sensor_model.h"

namespace terrapod::sim {
namespace {

using Vec2 = Eigen::Vector2d;

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double Yaw(const mjtNum* R) { return std::atan2(R[3], R[0]); }

}  // namespace

std::array<bool, kMaxLegs> FeetOnGround(const World& world) {
  std::array<bool, kMaxLegs> on{};
  for (int i = 0; i < world.robot().leg_count; ++i) {
    on[i] = world.data()->sensordata[world.leg(i).touch_adr] > kTouchThreshold;
  }
  return on;
}

std::array<bool, kMaxLegs> LinksOnGround(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int robot_root = m->body_rootid[world.torso_body()];
  std::array<bool, kMaxLegs> on{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    if (contact.dist > 0) continue;  // within the margin, not touching
    for (int i = 0; i < world.robot().leg_count; ++i) {
      const LegIndices& leg = world.leg(i);
      for (int j = 0; j < world.robot().legs[i].joint_count; ++j) {
        const int g = leg.geom[j];
        if (contact.geom1 != g && contact.geom2 != g) continue;
        const int other = contact.geom1 == g ? contact.geom2 : contact.geom1;
        if (m->body_rootid[m->geom_bodyid[other]] == robot_root) continue;
        const int site = leg.foot_site;
        const mjtNum* foot = d->site_xpos + 3 * site;
        const double dx = contact.pos[0] - foot[0], dy = contact.pos[1] - foot[1],
                     dz = contact.pos[2] - foot[2];
        on[i] = on[i] || std::sqrt(dx * dx + dy * dy + dz * dz) > m->site_size[3 * site];
      }
    }
  }
  return on;
}

double StabilityMargin(const std::vector<Vec2>& points, const Vec2& c) {
  if (points.empty()) return -std::numeric_limits<double>::infinity();
  // convex hull, counter-clockwise (Andrew's monotone chain)
  std::vector<Vec2> p = points;
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const Vec2& q : p) {
      while (hull.size() >= base + 2 && Cross(hull[hull.size() - 2], hull.back(), q) <= 0) {
        hull.pop_back();
      }
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(p.begin(), p.end());
  }
  if (hull.size() < 3) {
    double d = (p.front() - c).norm();
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
      d = std::min(d, DistanceToSegment(c, p[k], p[k + 1]));
    return -d;
  }
  bool inside = true;
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vec2& a = hull[k];
    const Vec2& b = hull[(k + 1) % hull.size()];
    if (Cross(a, b, c) < 0) inside = false;
    edge = std::min(edge, DistanceToSegment(c, a, b));
  }
  return inside ? edge : -edge;
}

MetricsRecorder::MetricsRecorder(const World& world, const Scenario& scenario)
    : scenario_(scenario) {
  metrics_.leg_count = world.robot().leg_count;
  start_ = Vec2(scenario.start_x, scenario.start_y);
  last_ = start_;
  last_yaw_ = scenario.start_yaw;
  best_progress_ = GoalProgress(world);
}

double MetricsRecorder::GoalProgress(const World& world) const {
  const mjtNum* p = world.data()->xpos + 3 * world.torso_body();
  switch (scenario_.goal.kind) {
    case Goal::Kind::kX:
      return -std::abs(scenario_.goal.value - p[0]);
    case Goal::Kind::kY:
      return -std::abs(scenario_.goal.value - p[1]);
    case Goal::Kind::kYaw:
      return -std::abs(scenario_.goal.value - metrics_.yaw_change);
    case Goal::Kind::kNone:
      return 0.0;
  }
  return 0.0;
}

void MetricsRecorder::AfterPhysicsStep(const World& world) {
  const std::array<bool, kMaxLegs> on = FeetOnGround(world);
  for (int i = 0; i < world.robot().leg_count; ++i) touched_[i] = touched_[i] || on[i];
}

void MetricsRecorder::Record(const World& world, const ControllerState& state, double t) {
  const RobotModel& robot = world.robot();
  const mjData* d = world.data();
  const mjtNum* p = d->xpos + 3 * world.torso_body();
  const mjtNum* R = d->xmat + 9 * world.torso_body();
  metrics_.sim_time = t;

  // path, heading
  const Vec2 here(p[0], p[1]);
  metrics_.distance += (here - last_).norm();
  last_ = here;
  const double yaw = Yaw(R);
  metrics_.yaw_change += std::remainder(yaw - last_yaw_, 2 * M_PI);
  last_yaw_ = yaw;
  metrics_.displacement = here - start_;

  // support: Rule 1, all feet down, stability margin of the centre of mass
  feet_down_ = touched_;
  touched_ = {};
  const std::array<bool, kMaxLegs>& on = feet_down_;
  int feet_down = 0;
  std::vector<Vec2> support;
  for (int i = 0; i < robot.leg_count; ++i) {
    if (!on[i]) continue;
    ++feet_down;
    const mjtNum* f = d->site_xpos + 3 * world.leg(i).foot_site;
    support.emplace_back(f[0], f[1]);
  }
  metrics_.feet_down_at_end = feet_down;
  metrics_.clearance_at_end = p[2] - robot.body.size.z() / 2 - world.terrain().Height(p[0], p[1]);
  if (feet_down == robot.leg_count && !metrics_.all_feet_contact_time) {
    metrics_.all_feet_contact_time = t;
  }
  if (feet_down == robot.leg_count) {
    if (all_down_since_ < 0) all_down_since_ = t;
    if (!metrics_.settled_time && t - all_down_since_ >= kSettleTime) metrics_.settled_time = t;
  } else {
    all_down_since_ = -1.0;
  }
  // Rule 1 and the margin are measured once the release is over: when the robot has settled;
  // a robot that walks off at once never settles, so with the movement level on (or the fixed
  // tripod, which always walks), also kSettleTime after its feet first all touched, or at
  // kReleaseTimeout
  const bool walking =
      scenario_.levels.movement || scenario_.controller != ControllerKind::kTerrapod;
  const bool released = metrics_.settled_time ||
                        (walking && metrics_.all_feet_contact_time &&
                         t >= *metrics_.all_feet_contact_time + kSettleTime) ||
                        (walking && t >= kReleaseTimeout);
  // Rule 1: some pair of ring neighbours both off the ground; both in the air for a step
  const auto some_neighbours = [&robot](const auto& both) {
    for (int k = 0; k < robot.leg_count; ++k) {
      if (both(robot.neighbour_ring[k], robot.neighbour_ring[(k + 1) % robot.leg_count])) {
        return true;
      }
    }
    return false;
  };
  const auto& legs = state.terrain.legs;
  if (released) {
    if (some_neighbours([&on](int a, int b) { return !on[a] && !on[b]; })) {
      ++metrics_.rule1_violations;
    }
    if (some_neighbours(
            [&legs](int a, int b) { return StepInTheAir(legs[a]) && StepInTheAir(legs[b]); })) {
      ++metrics_.rule1_commanded_violations;
    }
    const mjtNum* com = d->subtree_com + 3 * world.torso_body();
    const double margin = StabilityMargin(support, Vec2(com[0], com[1]));
    if (!metrics_.min_stability_margin || margin < *metrics_.min_stability_margin) {
      metrics_.min_stability_margin = margin;
    }
  }

  // joints at their limits (within half a degree)
  for (int i = 0; i < robot.leg_count; ++i) {
    for (int j = 0; j < robot.legs[i].joint_count; ++j) {
      const double q = d->qpos[world.leg(i).qpos[j]];
      const JointModel& joint = robot.legs[i].joints[j];
      if (q < joint.min_angle + 0.0087 || q > joint.max_angle - 0.0087) {
        ++metrics_.joint_limit_hits;
        i = robot.leg_count;  // one count per tick
        break;
      }
    }
  }

  // falls: tipped over, below the ground (off a cliff), or resting on the belly
  const double roll = std::atan2(R[7], R[8]);
  const double pitch = std::asin(std::clamp(-R[6], -1.0, 1.0));
  bool belly_on_ground = false;
  for (int c = 0; c < d->ncon; ++c) {
    if (d->contact[c].geom1 == world.torso_geom() || d->contact[c].geom2 == world.torso_geom()) {
      belly_on_ground = true;
    }
  }
  if (belly_on_ground && feet_down < 3) {
    if (resting_since_ < 0) resting_since_ = t;
  } else {
    resting_since_ = -1.0;
  }
  if (std::abs(roll) > kFallAngle || std::abs(pitch) > kFallAngle ||
      p[2] < world.terrain().Height(p[0], p[1]) - 0.2 ||
      (resting_since_ >= 0 && t - resting_since_ > kRestingFallTime)) {
    metrics_.fell = true;
  }

  // goal and progress
  const double progress = GoalProgress(world);
  if (progress > best_progress_ + 0.01) {
    best_progress_ = progress;
    progress_time_ = t;
  }
  const Goal& goal = scenario_.goal;
  const bool reached =
      (goal.kind == Goal::Kind::kX && here.x() >= goal.value) ||
      (goal.kind == Goal::Kind::kY &&
       (goal.value >= scenario_.start_y ? here.y() >= goal.value : here.y() <= goal.value)) ||
      (goal.kind == Goal::Kind::kYaw &&
       (goal.value >= 0 ? metrics_.yaw_change >= goal.value : metrics_.yaw_change <= goal.value));
  if (reached && !metrics_.fell && !metrics_.goal_time) {
    metrics_.goal_time = t;
    metrics_.success = true;
  }
  if (goal.kind != Goal::Kind::kNone && !metrics_.success && t - progress_time_ > kStuckTime) {
    metrics_.stuck = true;
  }
  metrics_.steps = state.steps;
  for (int i = 0; i < robot.leg_count; ++i) {
    metrics_.foothold_searches[i] = state.terrain.legs[i].searches;
    metrics_.foothold_failures[i] = state.terrain.legs[i].foothold_failures;
    metrics_.skips[i] = state.terrain.legs[i].skips;
  }
  metrics_.direction_inversions = state.direction_inversions;
}

RunMetrics MetricsRecorder::Finish(double t) {
  metrics_.sim_time = t;
  if (scenario_.goal.kind == Goal::Kind::kNone) metrics_.success = !metrics_.fell;
  const double heading = scenario_.start_yaw;
  if (t > 0) {
    metrics_.mean_speed = (metrics_.displacement.x() * std::cos(heading) +
                           metrics_.displacement.y() * std::sin(heading)) /
                          t;
    metrics_.mean_yaw_rate = metrics_.yaw_change / t;
  }
  metrics_.expectations = Judge(scenario_.expect, metrics_);
  metrics_.success &= AllMet(metrics_.expectations);
  return metrics_;
}

}  // namespace terrapod::sim
