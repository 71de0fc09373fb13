// The foothold search's moves between exploratory positions, on the shipped robots' legs: a
// foot free to move gets there and descends from there; a foot stopped on the way (a cliff's
// face, a riser) gives the position up, and its command is brought back over the real foot so
// it does not hang pressed against what stopped it.
#include "terrapod/terrain/foothold_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "terrapod/model/leg_kinematics.h"
#include "test_robots.h"

namespace terrapod {
namespace {

constexpr double kDt = 0.01;

struct Search {
  explicit Search(const std::string& robot_name)
      : robot(testing::ShippedRobot(robot_name)),
        leg(robot.legs[0]),
        levers(LeversAtReference(leg)) {
    // the foot hangs low, where a step's descent found no ground
    const IkResult ik = InverseKinematics(leg, leg.p_BF_reference + Vec3(0, 0, -0.03));
    q = ik.q;
    p = ik.p_BF;
    state.mode = LegTerrainMode::kDescend;
    BeginSearch(leg, config, state, p);
  }
  RobotModel robot;
  LegModel leg;
  JointAngleLevers levers;
  TerrainConfig config;
  LegTerrainState state;
  JointAngles q{};
  Vec3 p = Vec3::Zero();
};

class FootholdSearch : public ::testing::TestWithParam<std::string> {};

TEST_P(FootholdSearch, AFreeFootReachesThePositionAndDescendsFromIt) {
  Search s(GetParam());
  ASSERT_EQ(s.state.mode, LegTerrainMode::kSearch);
  ASSERT_EQ(s.state.search_index, 1);
  for (int tick = 0; tick < 1000 && s.state.mode == LegTerrainMode::kSearch; ++tick) {
    MoveToSearchPosition(s.leg, s.levers, s.config, kDt, s.p, s.state, s.q, s.p);
  }
  EXPECT_EQ(s.state.mode, LegTerrainMode::kDescend);
  EXPECT_EQ(s.state.search_index, 1);
  // a 2-joint foot moves across in x only, and lifting it draws it in (it moves on a sphere):
  // it gets within a few millimetres
  const Vec3 miss = s.p - s.state.search_target;
  if (s.leg.joint_count == 3) {
    EXPECT_LT(miss.head<2>().norm(), 2e-3);
  } else {
    EXPECT_LT(std::abs(miss.x()), 6e-3);
  }
}

// Where the foot really is when something stops it across at `start` along direction d (the
// search offset's): the command everywhere else, but no farther along d.
Vec3 StoppedAlong(const Vec3& command, const Vec3& start, const Vec3& d) {
  const double ahead = (command - start).dot(d);
  return ahead > 0 ? Vec3(command - ahead * d) : command;
}

Vec3 OffsetDirection(const LegTerrainState& state) {
  Vec3 d = state.search_target - state.search_origin;
  d.z() = 0;
  return d.normalized();
}

TEST_P(FootholdSearch, AFootStoppedOnTheWayGivesThePositionUpAndIsNotPressedOn) {
  Search s(GetParam());
  const Vec3 start = s.p;
  const Vec3 d = OffsetDirection(s.state);
  double pressed = 0.0;  // how far the command ever led the stopped foot
  for (int tick = 0; tick < 1000 && s.state.search_index == 1; ++tick) {
    MoveToSearchPosition(s.leg, s.levers, s.config, kDt, StoppedAlong(s.p, start, d), s.state, s.q,
                         s.p);
    pressed = std::max(pressed, (s.p - start).dot(d));
  }
  EXPECT_EQ(s.state.search_index, 2) << "the next position is tried";
  EXPECT_EQ(s.state.mode, LegTerrainMode::kSearch);
  // given up once the foot lagged by the search lag, and the command then brought back
  EXPECT_LT(pressed, s.config.search_lag + 0.002);
  EXPECT_LT((s.p - start).dot(d), 0.002);
}

TEST_P(FootholdSearch, AFootStoppedAtEveryPositionEndsTheSearchAsFailed) {
  Search s(GetParam());
  const Vec3 start = s.p;
  for (int tick = 0; tick < 100000 && s.state.mode == LegTerrainMode::kSearch; ++tick) {
    const Vec3 d = OffsetDirection(s.state);
    MoveToSearchPosition(s.leg, s.levers, s.config, kDt, StoppedAlong(s.p, start, d), s.state, s.q,
                         s.p);
  }
  EXPECT_EQ(s.state.mode, LegTerrainMode::kFailed);
  EXPECT_EQ(s.state.foothold_failures, 1);
  EXPECT_EQ(s.state.searches, 1);  // one search, of every position
}

INSTANTIATE_TEST_SUITE_P(Robots, FootholdSearch, ::testing::Values("genghis2", "hexapod3"));

}  // namespace
}  // namespace terrapod
