// The driving module's reflexes, tick by tick, from synthetic sensor frames.
#include "terrapod/drive/drive_level.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "terrapod/io/robot_file.h"
#include "terrapod/model/range_sensors.h"
#include "terrapod/model/reach.h"

namespace terrapod {
namespace {

class DriveLevelTest : public ::testing::Test {
 protected:
  DriveLevelTest() : robot_(LoadRobotFile(ResolveRobotPath("genghis2"))), drive_(robot_) {
    frame_.leg_count = robot_.leg_count;
    frame_.has_whiskers = true;
  }
  DriveCommand Tick(double body_turn = 0.0, double body_advance = 0.0) {
    return drive_.Step(frame_, ahead_, feet_, terrain_, body_turn, body_advance, kDt, state_);
  }
  static constexpr double kDt = 0.01;
  RobotModel robot_;
  DriveLevel drive_;
  DriveConfig config_;
  SensorFrame frame_;
  Posture feet_;
  TerrainState terrain_;
  DriveState state_;
  DriveCommand ahead_{1.0, 0.0};
};

TEST_F(DriveLevelTest, WithNothingSensedTheExternalCommandPassesUnchanged) {
  const DriveCommand c = drive_.Step(frame_, {0.4, -0.2}, feet_, terrain_, 0.0, 0.0, kDt, state_);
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
  for (t = 0.0; state_.mode == DriveMode::kBackOff && t < 10.0; t += kDt) {
    c = Tick();
    if (state_.mode == DriveMode::kBackOff) {
      EXPECT_EQ(c.turn, 0.0);  // straight back
    }
  }
  EXPECT_NEAR(t, config_.back_off_time, 2 * kDt);
  EXPECT_EQ(state_.back_offs, 1);
}

// Blocked, a whisker that slips off the wall for a moment (one still touching) keeps it
// blocked: the patience is not restarted, and the back-off comes when it would have, turning away
// from the side that stayed in contact. With none touching it is no longer blocked.
TEST_F(DriveLevelTest, BlockedAWhiskerSlippingOffForAMomentDoesNotRestartThePatience) {
  frame_.whisker = {true, true};
  double t = 0.0;
  for (; t < 1.0; t += kDt) Tick();
  frame_.whisker = {false, true};  // the left one slips off
  for (; t < 1.3; t += kDt) {
    Tick();
    EXPECT_EQ(state_.mode, DriveMode::kBlocked);
  }
  frame_.whisker = {true, true};
  DriveCommand c = Tick();
  for (t += kDt; c.speed > 0.0 && t < 10.0; t += kDt) c = Tick();
  EXPECT_NEAR(t, config_.blocked_patience, 2 * kDt);
  EXPECT_EQ(state_.mode, DriveMode::kBackOff);
  EXPECT_EQ(state_.avoid_turns, 0);
  EXPECT_EQ(state_.avoid_sign, 1.0);  // away from the right whisker, the one that stayed

  state_ = DriveState{};
  frame_.whisker = {true, true};
  for (t = 0.0; t < 1.0; t += kDt) Tick();
  frame_.whisker = {false, false};
  Tick();
  EXPECT_NE(state_.mode, DriveMode::kBlocked);
}

// Then it turns away, still backing on an arc (turn back_off_turn_rate: both sides stroke back,
// the inner one less), until the odometry says it has turned back_off_turn: right when no single
// whisker had touched, away from the last one that had.
TEST_F(DriveLevelTest, AfterBackingOffItTurnsAwayUntilTheOdometrySaysSo) {
  for (const bool right_touched_first : {false, true}) {
    state_ = DriveState{};
    if (right_touched_first) {
      frame_.whisker = {false, true};
      Tick();
    }
    frame_.whisker = {true, true};
    for (int k = 0; k < 1000 && state_.mode != DriveMode::kBackOff; ++k) Tick();
    frame_.whisker = {false, false};
    for (int k = 0; k < 1000 && state_.mode == DriveMode::kBackOff; ++k) Tick();
    ASSERT_EQ(state_.mode, DriveMode::kBackOffTurn);
    const double away = right_touched_first ? 1.0 : -1.0;  // left away from the right
    int ticks = 0;
    DriveCommand c;
    for (; state_.mode == DriveMode::kBackOffTurn && ticks < 5000; ++ticks) {
      c = Tick(away * 0.001);  // the body turns 1 mrad a tick the way it is told
      if (state_.mode != DriveMode::kBackOffTurn) break;
      EXPECT_LT(c.speed, 0.0);
      EXPECT_EQ(c.turn, away * config_.back_off_turn_rate);
    }
    EXPECT_NEAR(ticks, config_.back_off_turn / 0.001, 2);
    EXPECT_EQ(state_.mode, DriveMode::kCruise);
    EXPECT_EQ(c.speed, 1.0);
  }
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

// The down-looking range sensors (sensors 2 and 3, left and right): where a ray from sensor k
// meets flat ground `below` m under the supporting feet, with the body pitched by `pitch` (rad,
// positive nose down) and level across.
class DropSensing : public DriveLevelTest {
 protected:
  DropSensing() {
    frame_.range_count = 4;
    feet_.leg_count = robot_.leg_count;
    for (int i = 0; i < robot_.leg_count; ++i) feet_.p_BF[i] = robot_.legs[i].p_BF_reference;
    for (int k = 0; k < 4; ++k) frame_.range[k] = std::numeric_limits<double>::infinity();
    Sees(0.0, 0.0);
  }
  void Sees(double left_below, double right_below, double pitch = 0.0) {
    frame_.has_pitch = true;
    frame_.pitch = pitch;
    const auto up = [pitch](const Vec3& v) {
      return -std::sin(pitch) * v.x() + std::cos(pitch) * v.z();
    };
    const double ground = up(robot_.legs[0].p_BF_reference);  // every reference foot is as low
    for (int k : {2, 3}) {
      const RangeSensorMount m = RangeSensor(robot_.body, k);
      const double below = k == 2 ? left_below : right_below;
      // up(p + r d) = ground - below
      frame_.range[k] = (ground - below - up(m.p_B)) / up(m.direction_B);
    }
  }
};

TEST_F(DropSensing, TheDeepestReachOfGenghis2IsItsLegStraightDown) {
  EXPECT_NEAR(DeepestReach(robot_), 0.10, 0.003);  // a 10 cm leg below a 1.5 cm coxa
  EXPECT_NEAR(drive_.cliff_drop(), 1.5 * DeepestReach(robot_), 1e-12);
}

TEST_F(DropSensing, FlatGroundOrAStepWithinReachIsNoDrop) {
  for (int k = 0; k < 300; ++k) Tick();
  Sees(0.6 * drive_.cliff_drop(), 0.6 * drive_.cliff_drop());
  for (int k = 0; k < 300; ++k) Tick();
  EXPECT_EQ(state_.mode, DriveMode::kCruise);
  EXPECT_EQ(state_.cliffs, 0);
}

TEST_F(DropSensing, ADropAheadOnTheLeftIsACliffOnceConfirmedAndTheRobotTurnsRight) {
  Sees(drive_.cliff_drop() + 0.01, 0.0);
  int ticks = 0;
  for (; state_.mode != DriveMode::kCliffBack && ticks < 100; ++ticks) Tick();
  EXPECT_NEAR(ticks * kDt, config_.drop_confirm, 1.5 * kDt);
  EXPECT_EQ(state_.cliffs, 1);
  EXPECT_EQ(state_.drops, 1);
  EXPECT_LT(Tick().speed, 0.0);  // walking back
  EXPECT_EQ(state_.turn_sign, -1.0);
}

TEST_F(DropSensing, NothingWithinReachIsADropAndAFlickerIsNot) {
  frame_.range[3] = std::numeric_limits<double>::infinity();
  Tick();
  Sees(0.0, 0.0);  // one tick only: not confirmed
  for (int k = 0; k < 100; ++k) Tick();
  EXPECT_EQ(state_.cliffs, 0);
  frame_.range[3] = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20; ++k) Tick();
  EXPECT_EQ(state_.drops, 1);
  EXPECT_EQ(state_.turn_sign, 1.0);  // away from the right
}

// Pitched 30 degrees nose up (front legs up on an obstacle), the down-looking rays meet the
// ground at the front feet's level far ahead: the inclinometer says so. Without it the same
// readings would be a drop.
TEST_F(DropSensing, APitchedBodyDoesNotTakeTheGroundFarAheadForADrop) {
  Sees(0.0, 0.0, -30.0 * M_PI / 180);
  for (int k = 0; k < 100; ++k) Tick();
  EXPECT_EQ(state_.cliffs, 0);
  frame_.has_pitch = false;
  for (int k = 0; k < 100; ++k) Tick();
  EXPECT_EQ(state_.drops, 1);
}

TEST_F(DropSensing, WalkingBackwardsOrWithDropSensingOffNoDropIsSeen) {
  Sees(1.0, 1.0);
  ahead_ = {-1.0, 0.0};
  for (int k = 0; k < 100; ++k) Tick();
  EXPECT_EQ(state_.cliffs, 0);
  DriveConfig off;
  off.drop_sensing = false;
  const DriveLevel blind(robot_, off);
  for (int k = 0; k < 100; ++k) blind.Step(frame_, {1.0, 0.0}, feet_, terrain_, 0, 0, kDt, state_);
  EXPECT_EQ(state_.cliffs, 0);
}

}  // namespace
}  // namespace terrapod
