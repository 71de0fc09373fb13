// The baseline fixed tripod gait: its trajectory, its kinematic limit, and the controller's
// promises (alternating tripods, per-side strokes, levelling, servo speeds, no allocation).
#include "terrapod/baseline/fixed_tripod.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_robots.h"

namespace terrapod {
namespace {

using testing::ShippedRobot;

constexpr double kDt = 0.01;

TEST(TripodTrajectory, SupportSlidesBackAtConstantSpeedAndTransferLiftsByTheStepHeight) {
  const Vec3 p0(0.1, 0.2, -0.08);
  const TripodStep step{0.06, 0.03, 0.6};
  EXPECT_NEAR(TripodFoot(p0, step, 0.0).x(), 0.13, 1e-12);
  EXPECT_NEAR(TripodFoot(p0, step, 0.3).x(), 0.10, 1e-12);
  EXPECT_NEAR(TripodFoot(p0, step, 0.6 - 1e-12).x(), 0.07, 1e-9);
  for (double u : {0.0, 0.2, 0.5}) EXPECT_EQ(TripodFoot(p0, step, u).z(), -0.08);
  // transfer: the apex in the middle, back down and forward at the end
  EXPECT_NEAR(TripodFoot(p0, step, 0.8).z(), -0.05, 1e-12);
  EXPECT_NEAR(TripodFoot(p0, step, 0.8).x(), 0.10, 1e-12);
  EXPECT_NEAR(TripodFoot(p0, step, 1.0 - 1e-12).x(), 0.13, 1e-9);
  EXPECT_NEAR(TripodFoot(p0, step, 1.0 - 1e-12).z(), -0.08, 1e-9);
  EXPECT_FALSE(InTransfer(step, 0.59));
  EXPECT_TRUE(InTransfer(step, 0.61));
  EXPECT_EQ(TripodFoot(p0, step, 1.3), TripodFoot(p0, step, 0.3));  // periodic
  for (double u = 0.0; u < 1.0; u += 0.01) EXPECT_EQ(TripodFoot(p0, step, u).y(), 0.2);
}

class TripodOnRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(TripodOnRobot, TheLimitIsTheFastestReachableGaitByEquationEight) {
  const RobotModel robot = ShippedRobot(GetParam());
  const double h = 0.03;
  const TripodLimit limit = ComputeTripodLimit(robot, 0.5, h);
  ASSERT_GT(limit.max_stroke, 0.02);
  EXPECT_NEAR(limit.speed, limit.stroke / (0.5 * limit.period), 1e-12);
  EXPECT_NEAR(limit.period, MinPeriod(robot, TripodStep{limit.stroke, h, 0.5}), 1e-12);
  EXPECT_LE(limit.stroke, limit.max_stroke);
  // no other stroke is faster at its own least period
  for (double f : {0.3, 0.6, 0.9, 1.0}) {
    const double S = f * limit.max_stroke;
    EXPECT_LE(S / (0.5 * MinPeriod(robot, TripodStep{S, h, 0.5})), limit.speed * (1 + 1e-9));
  }
  // at the limit every trajectory point is reachable; 10 % more and some leg cannot, unless the
  // neighbours' clearance was the bound
  auto reachable = [&](double stroke) {
    const TripodStep step{stroke, h, 0.5};
    for (int i = 0; i < robot.leg_count; ++i) {
      JointAngles q = robot.legs[i].q_reference;
      for (double u = 0.0; u < 1.0; u += 0.005) {
        const IkResult ik =
            TripodLegIk(robot.legs[i], TripodFoot(robot.legs[i].p_BF_reference, step, u), q);
        if (ik.status != IkStatus::kOk) return false;
        q = ik.q;
      }
    }
    return true;
  };
  EXPECT_TRUE(reachable(limit.max_stroke));
  const bool clearance_bound = reachable(1.1 * limit.max_stroke);
  if (clearance_bound) {
    RecordProperty("bound", "neighbour clearance");
  } else {
    EXPECT_FALSE(reachable(1.1 * limit.max_stroke));
  }
}

TEST_P(TripodOnRobot, RingNeighboursAreNeverInTransferTogether) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  int transfers = 0;
  for (int tick = 0; tick < 1000; ++tick) {
    tripod.Step(frame, DriveCommand{1.0, 0.0}, kDt);
    const FixedTripodState& s = tripod.state();
    for (int k = 0; k < robot.leg_count; ++k) {
      const int a = robot.neighbour_ring[k];
      const int b = robot.neighbour_ring[(k + 1) % robot.leg_count];
      EXPECT_FALSE(s.transfer[a] && s.transfer[b]) << "legs " << a + 1 << " and " << b + 1;
      EXPECT_NE(tripod.Tripod(a), tripod.Tripod(b));
      transfers += s.transfer[a];
    }
  }
  EXPECT_GT(transfers, 0);
  // the legs step, each as often as the others (within one step)
  const FixedTripodState& s = tripod.state();
  for (int i = 0; i < robot.leg_count; ++i) {
    EXPECT_GE(s.steps[i], static_cast<int>((10.0 - kStartDelay) / tripod.gait().period) - 1);
    EXPECT_LE(std::abs(s.steps[i] - s.steps[0]), 1);
  }
}

TEST_P(TripodOnRobot, TheTunedGaitNeverAsksAServoBeyondItsSpeed) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  JointTargets last = tripod.Step(frame, DriveCommand{1.0, 0.0}, kDt);
  for (int tick = 0; tick < 1000; ++tick) {
    const DriveCommand command{1.0, tick > 500 ? 0.5 : 0.0};
    const JointTargets q = tripod.Step(frame, command, kDt);
    for (int i = 0; i < robot.leg_count; ++i) {
      for (int j = 0; j < robot.legs[i].joint_count; ++j) {
        EXPECT_LE(std::abs(q.q[i][j] - last.q[i][j]), robot.legs[i].joints[j].max_speed * kDt)
            << "leg " << i + 1 << " joint " << j << " tick " << tick;
      }
    }
    last = q;
  }
}

TEST_P(TripodOnRobot, TargetsPutTheFeetOnTheTrajectory) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  for (int tick = 0; tick < 300; ++tick) {
    const JointTargets q = tripod.Step(frame, DriveCommand{1.0, 0.0}, kDt);
    for (int i = 0; i < robot.leg_count; ++i) {
      const Vec3 p = ForwardKinematics(robot.legs[i], q.q[i]);
      const Vec3& want = tripod.state().p_BF[i];
      EXPECT_NEAR(p.x(), want.x(), 1e-6);
      EXPECT_NEAR(p.z(), want.z(), 1e-6);
      if (robot.legs[i].joint_count == 3) {
        EXPECT_NEAR(p.y(), want.y(), 1e-6);
      }
    }
  }
}

TEST_P(TripodOnRobot, TurningShortensTheStrokeOfTheInnerSide) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  for (int tick = 0; tick < 500; ++tick) tripod.Step(frame, DriveCommand{1.0, 0.5}, kDt);
  const double S = tripod.gait().stroke;
  EXPECT_NEAR(tripod.state().stroke[0], S * 0.5 / 1.5, 1e-9);  // left: (1 - 0.5) / 1.5
  EXPECT_NEAR(tripod.state().stroke[1], S, 1e-9);              // right: (1 + 0.5) / 1.5
  for (int tick = 0; tick < 500; ++tick) tripod.Step(frame, DriveCommand{0.0, -1.0}, kDt);
  EXPECT_NEAR(tripod.state().stroke[0], S, 1e-9);  // turning on the spot to the right
  EXPECT_NEAR(tripod.state().stroke[1], -S, 1e-9);
}

TEST_P(TripodOnRobot, ANoseDownPitchLowersTheFrontFeet) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  frame.has_pitch = true;
  frame.pitch = 0.1;
  for (int tick = 0; tick < 20; ++tick) tripod.Step(frame, DriveCommand{}, kDt);
  const FixedTripodState& s = tripod.state();
  EXPECT_GT(s.level_pitch, 0.0);
  const int front = 0, rear = robot.leg_count - 1;  // front left, rear right
  ASSERT_GT(robot.legs[front].p_BF_reference.x(), 0.0);
  ASSERT_LT(robot.legs[rear].p_BF_reference.x(), 0.0);
  EXPECT_LT(s.p_BF[front].z(), robot.legs[front].p_BF_reference.z());  // reaches lower
  EXPECT_GT(s.p_BF[rear].z(), robot.legs[rear].p_BF_reference.z());    // draws up
  // switched off, nothing moves
  FixedTripodConfig off;
  off.levelling = false;
  FixedTripod flat(robot, off);
  for (int tick = 0; tick < 20; ++tick) flat.Step(frame, DriveCommand{}, kDt);
  EXPECT_EQ(flat.state().p_BF[0].z(), robot.legs[0].p_BF_reference.z());
}

TEST_P(TripodOnRobot, ABadTickMovesNothing) {
  const RobotModel robot = ShippedRobot(GetParam());
  FixedTripod tripod(robot, {});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  for (int tick = 0; tick < 100; ++tick) tripod.Step(frame, DriveCommand{1.0, 0.0}, kDt);
  const FixedTripodState before = tripod.state();
  for (double dt : {-1.0, 0.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const JointTargets q = tripod.Step(frame, DriveCommand{1.0, 0.0}, dt);
    for (int i = 0; i < robot.leg_count; ++i) EXPECT_EQ(q.q[i], before.q[i]);
  }
  EXPECT_EQ(tripod.state().cycle, before.cycle);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, TripodOnRobot,
                         ::testing::ValuesIn(testing::ShippedRobotNames()));

TEST(FixedTripod, RefusesAGaitWithBothTripodsUp) {
  FixedTripodConfig config;
  config.duty = 0.4;
  EXPECT_THROW(FixedTripod(ShippedRobot("hexapod3"), config), std::invalid_argument);
}

TEST(FixedTripod, ScenarioValuesOverrideTheTuning) {
  FixedTripodConfig config;
  config.stroke = 0.05;
  config.step_height = 0.02;
  config.period = 1.2;
  const TripodGait gait = TunedTripodGait(ShippedRobot("hexapod3"), config);
  EXPECT_EQ(gait.stroke, 0.05);
  EXPECT_EQ(gait.step_height, 0.02);
  EXPECT_EQ(gait.period, 1.2);
}

}  // namespace
}  // namespace terrapod
