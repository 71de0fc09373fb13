// Eq. 9, the radius of the body's path when the two sides stroke differently,
// rho = Ly (Sr + Sl) / (Sr - Sl), checked on flat ground (scenarios/walking/turn-radius-*.yaml:
// speed 0.7, turn 0.3, so the right legs stroke longer and the robot turns left; and for
// genghis2-contacts also a wider curve, speed 0.8 and turn 0.2).
//
// Measured after the first 5 s, from the gait itself: Sr and Sl the mean forward travel of the
// right and left commanded feet from lift-off to touch-down (body frame), Ly the mean distance
// of the commanded feet from the body's x-z plane. The radius of the path is that of a
// least-squares circle through the body centre's ground positions.
//
// Tolerance 25%. Eq. 9 is the kinematics of a body turning over feet that do not slip and all
// stand Ly from its x-z plane; here they stand at different distances (hexapod3: 16.6 cm for
// the corner feet, 25 cm for the middle ones), taken at their mean, and they slip a little as
// the body turns. And rho depends on Sr - Sl, only 1.4 to 1.7 cm here: a 2 mm bias in a
// measured stroke moves rho by 12 to 15%. On the wider curve hexapod3's measured Sr - Sl is only
// 0.6 cm and its path is 35% tighter than eq. 9 says, beyond the tolerance: not asserted, see
// docs/walking-experiments.md.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "shipped_scenario.h"
#include "sim/scenario_runner.h"

namespace terrapod::sim {
namespace {

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double rms = 0.0;  // of the points' distances from it
};

// Kasa's algebraic fit: least squares on x^2 + y^2 + D x + E y + F = 0, which is linear.
Circle FitCircle(const std::vector<Eigen::Vector2d>& points) {
  Eigen::MatrixXd A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    A.row(i) << points[i].x(), points[i].y(), 1.0;
    b(i) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d def = A.colPivHouseholderQr().solve(b);
  Circle c;
  c.centre = -def.head<2>() / 2;
  c.radius = std::sqrt(c.centre.squaredNorm() - def(2));
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) sum += std::pow((p - c.centre).norm() - c.radius, 2);
  c.rms = std::sqrt(sum / points.size());
  return c;
}

struct TurnMeasure {
  double stroke_right = 0.0, stroke_left = 0.0, ly = 0.0;  // m
  int steps_right = 0, steps_left = 0;
  Circle path;
  RunResult result;
  double Predicted() const {
    return ly * (stroke_right + stroke_left) / (stroke_right - stroke_left);
  }
};

TurnMeasure MeasureTurn(const Scenario& scenario) {
  constexpr double kFrom = 5.0;  // s: the release and the first steps are over
  TurnMeasure m;
  std::array<double, kMaxLegs> lift_x{};
  std::array<bool, kMaxLegs> in_step{};
  std::array<LegPhase, kMaxLegs> last{};
  double stroke_sum[2] = {0.0, 0.0}, y_sum = 0.0;
  long y_count = 0;
  std::vector<Eigen::Vector2d> path;
  m.result = RunScenario(scenario, [&](const TickView& tick) {
    const int n = tick.frame.leg_count;
    if (tick.t < kFrom) {
      last = tick.state.phase;
      return;
    }
    path.push_back(tick.metrics.displacement);
    for (int i = 0; i < n; ++i) {
      const bool left = tick.world.robot().legs[i].p_BM.y() > 0;
      const Vec3& foot = tick.state.command.feet.p_BF[i];
      const LegPhase p = tick.state.phase[i];
      if (p == LegPhase::kLift && last[i] != LegPhase::kLift && !in_step[i]) {
        in_step[i] = true;
        lift_x[i] = foot.x();
      }
      if (p == LegPhase::kSupport && last[i] != LegPhase::kSupport && in_step[i]) {
        in_step[i] = false;
        stroke_sum[left] += foot.x() - lift_x[i];
        ++(left ? m.steps_left : m.steps_right);
      }
      y_sum += std::abs(foot.y());
      ++y_count;
      last[i] = p;
    }
  });
  if (m.steps_left > 0) m.stroke_left = stroke_sum[1] / m.steps_left;
  if (m.steps_right > 0) m.stroke_right = stroke_sum[0] / m.steps_right;
  if (y_count > 0) m.ly = y_sum / y_count;
  if (path.size() >= 3) m.path = FitCircle(path);
  return m;
}

class TurningRadius : public ::testing::TestWithParam<std::string> {};

TEST_P(TurningRadius, PathRadiusMatchesEquationNine) {
  const TurnMeasure m = MeasureTurn(LoadShippedScenario("walking/turn-radius-" + GetParam()));
  const RunMetrics& r = m.result.metrics;
  RecordProperty("Sr_cm", std::to_string(m.stroke_right * 100));
  RecordProperty("Sl_cm", std::to_string(m.stroke_left * 100));
  RecordProperty("Ly_cm", std::to_string(m.ly * 100));
  RecordProperty("predicted_m", std::to_string(m.Predicted()));
  RecordProperty("measured_m", std::to_string(m.path.radius));
  RecordProperty("fit_rms_cm", std::to_string(m.path.rms * 100));
  RecordProperty("yaw_change_deg", std::to_string(r.yaw_change * 180 / M_PI));
  EXPECT_FALSE(r.fell);
  // the same number of steps on both sides, as eq. 9 assumes (Rule 2 alternates neighbours)
  EXPECT_LE(std::abs(m.steps_right - m.steps_left), 2);
  ASSERT_GT(m.steps_left, 20);
  // a left turn: the right side strokes longer, the heading rises, the centre is on the left
  ASSERT_GT(m.stroke_right, m.stroke_left);
  EXPECT_GT(r.yaw_change, 30 * M_PI / 180) << "too little of the circle to fit";
  EXPECT_GT(m.path.centre.y(), 0.0);
  EXPECT_LT(m.path.rms, 0.02) << "the path is no circle";
  EXPECT_NEAR(m.path.radius, m.Predicted(), 0.25 * m.Predicted());
}

INSTANTIATE_TEST_SUITE_P(Robots, TurningRadius,
                         ::testing::Values("hexapod3", "genghis2-contacts",
                                           "wide-genghis2-contacts", "octopod3"),
                         ParamName());

}  // namespace
}  // namespace terrapod::sim
