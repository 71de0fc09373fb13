// The driving module's reflexes, tick by tick, from synthetic sensor frames.
#include "terrapod/drive/drive_level.h"

#include <gtest/gtest.h>

#include "terrapod/io/robot_file.h"

namespace terrapod {
namespace {

class DriveLevelTest : public ::testing::Test {
 protected:
  DriveLevelTest() : robot_(LoadRobotFile(ResolveRobotPath("genghis2"))), drive_(robot_) {
    frame_.leg_count = robot_.leg_count;
    frame_.has_whiskers = true;
  }
  DriveCommand Tick(double body_turn = 0.0, double body_advance = 0.0) {
    return drive_.Step(frame_, ahead_, terrain_, body_turn, body_advance, kDt, state_);
  }
  static constexpr double kDt = 0.01;
  RobotModel robot_;
  DriveLevel drive_;
  DriveConfig config_;
  SensorFrame frame_;
  TerrainState terrain_;
  DriveState state_;
  DriveCommand ahead_{1.0, 0.0};
};

TEST_F(DriveLevelTest, WithNothingSensedTheExternalCommandPassesUnchanged) {
  const DriveCommand c = drive_.Step(frame_, {0.4, -0.2}, terrain_, 0.0, 0.0, kDt, state_);
  EXPECT_EQ(c.speed, 0.4);
  EXPECT_EQ(c.turn, -0.2);
  EXPECT_EQ(state_.mode, DriveMode::kCruise);
}

TEST_F(DriveLevelTest, ALeftWhiskerTurnsRightForAWhileAfterTheContact) {
  frame_.whisker[0] = true;
  EXPECT_LT(Tick().turn, 0.0);  // right: the right side's stroke is shortened
  frame_.whisker[0] = false;
  for (double t = 0; t < config_.avoid_hold - 0.1; t += kDt) EXPECT_LT(Tick().turn, 0.0);
  for (int k = 0; k < 20; ++k) Tick();
  EXPECT_EQ(Tick().turn, 0.0);
  EXPECT_EQ(state_.avoid_turns, 1);
  frame_.whisker[1] = true;
  EXPECT_GT(Tick().turn, 0.0);  // and a right whisker turns left
}

TEST_F(DriveLevelTest, BothWhiskersSlowTheRobotThenMakeItWalkBackForAWhile) {
  frame_.whisker = {true, true};
  double last = 1.0, t = 0.0;
  DriveCommand c = Tick();
  for (; c.speed > 0.0 && t < 10.0; t += kDt) {
    EXPECT_LE(c.speed, last);  // slowing down, never up, while both touch
    last = c.speed;
    c = Tick();
  }
  EXPECT_NEAR(t, config_.blocked_patience, 2 * kDt);
  EXPECT_LT(last, 0.5);
  EXPECT_LT(c.speed, 0.0);
  EXPECT_EQ(state_.mode, DriveMode::kBackOff);
  frame_.whisker = {false, false};
  for (t = 0.0; Tick().speed < 0.0 && t < 10.0;) t += kDt;
  EXPECT_NEAR(t, config_.back_off_time, 2 * kDt);
  EXPECT_EQ(state_.back_offs, 1);
}

TEST_F(DriveLevelTest, RepeatedFootholdFailuresOfAFrontLegMeanACliff) {
  terrain_.legs[0].foothold_failures = 1;  // front left
  Tick();
  EXPECT_EQ(state_.mode, DriveMode::kCruise);  // once is not yet a cliff
  terrain_.legs[4].foothold_failures = 3;      // a rear leg does not lead: ignored
  Tick();
  EXPECT_EQ(state_.mode, DriveMode::kCruise);
  terrain_.legs[0].foothold_failures = 2;
  EXPECT_LT(Tick().speed, 0.0);  // walk back ...
  EXPECT_EQ(state_.cliffs, 1);
  // ... by odometry, 1 mm a tick: as far as configured ...
  int ticks = 1;
  DriveCommand c = Tick(0.0, -0.001);
  for (; c.turn == 0.0 && ticks < 5000; ++ticks) c = Tick(0.0, -0.001);
  EXPECT_NEAR(ticks, config_.cliff_back_distance / 0.001, 2);
  // ... then turn away from the left (to the right), still backing, until the odometry says
  // 90 deg
  EXPECT_EQ(state_.mode, DriveMode::kCliffTurn);
  EXPECT_LT(c.speed, 0.0);
  EXPECT_LT(c.turn, 0.0);
  for (ticks = 0; state_.mode == DriveMode::kCliffTurn && ticks < 5000; ++ticks) c = Tick(-0.001);
  EXPECT_NEAR(ticks, config_.cliff_turn / 0.001, 2);
  EXPECT_EQ(c.speed, 1.0);  // and on
  EXPECT_EQ(c.turn, 0.0);
}

TEST_F(DriveLevelTest, ACliffBackOffEndsAfterItsTimeIfTheOdometrySaysTheRobotIsNotMoving) {
  terrain_.legs[1].foothold_failures = 2;  // front right
  Tick();
  EXPECT_EQ(state_.mode, DriveMode::kCliffBack);
  double t = kDt;
  for (; state_.mode == DriveMode::kCliffBack && t < 100.0; t += kDt) Tick();
  EXPECT_NEAR(t, config_.cliff_back_time, 2 * kDt);
  EXPECT_EQ(state_.mode, DriveMode::kCliffTurn);
  EXPECT_GT(Tick().turn, 0.0);  // away from the right
}

}  // namespace
}  // namespace terrapod
