// The movement level on an abstract robot: every foot at its reference and supported, a step
// keeps its leg off the ground for a set number of ticks, then the leg is down again. What is
// checked: the configured start tokens, the step order a higher level imposes (followed, with
// Rule 1 kept), and Rule 2 taking over from a consistent token ring afterwards.
#include "terrapod/movement/movement_level.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "test_robots.h"

namespace terrapod {
namespace {

constexpr DriveCommand kAhead{.speed = 1.0, .turn = 0.0};

struct AbstractWalk {
  AbstractWalk(const RobotModel& robot, const MovementConfig& config,
               std::vector<int> air_ticks = {})
      : robot(robot),
        level(robot, config),
        state(level.InitialState()),
        feet(ReferencePosture(robot)),
        air_ticks(std::move(air_ticks)) {
    if (this->air_ticks.empty()) this->air_ticks.assign(robot.leg_count, 30);
    for (int i = 0; i < robot.leg_count; ++i) terrain.legs[i].support = Support::kLoaded;
  }

  // One tick: the legs whose time is up land, then the movement level runs.
  void Tick() {
    const int n = robot.leg_count;
    for (int i = 0; i < n; ++i) {
      if (air[i] > 0 && --air[i] == 0) {
        terrain.legs[i].mode = LegTerrainMode::kSupport;
        terrain.legs[i].stepping = false;
      }
    }
    const std::array<int, kMaxLegs> before = state.steps;
    level.Step(kAhead, feet, state, terrain);
    for (int i = 0; i < n; ++i) {
      if (state.steps[i] == before[i]) continue;
      EXPECT_EQ(terrain.legs[i].mode, LegTerrainMode::kShift) << "leg " << i + 1;
      starts.push_back(i);
      last_start[i] = tick;
      air[i] = air_ticks[i];
    }
    for (int i = 0; i < n; ++i) {
      for (int neighbour : state.ring.Neighbours(i)) {
        neighbours_up_together += air[i] > 0 && air[neighbour] > 0;
      }
    }
    ++tick;
  }
  void Run(int ticks) {
    for (int k = 0; k < ticks; ++k) Tick();
  }

  RobotModel robot;
  MovementLevel level;
  MovementState state;
  TerrainState terrain;
  Posture feet;
  std::vector<int> air_ticks;       // how long each leg's step keeps it off the ground
  std::array<int, kMaxLegs> air{};  // ticks still off the ground
  std::array<long, kMaxLegs> last_start{};
  std::vector<int> starts;  // the legs in the order their steps began
  int neighbours_up_together = 0;
  long tick = 1;
};

StepOrder OrderOf(const std::vector<int>& legs_1_based) {
  StepOrder order;
  for (int leg : legs_1_based) order.legs[order.length++] = leg - 1;
  return order;
}

// A quadruped's next leg waits for the body to be shifted over the other three feet. Here the
// body never moves (no balances): with it a few millimetres inside their triangle, leg 1 lifts
// once it has waited kQuadrupedShiftPatience ticks; with it outside, never.
TEST(MovementLevel, AQuadrupedsLegLiftsAfterAWhileIfTheBodyIsInsideButNotShiftedTheMargin) {
  for (const double offset : {0.005, -0.005}) {
    AbstractWalk walk(testing::ShippedRobot("quadruped3"), MovementConfig{});
    // leg 1 (front left) steps first; moving every foot forward and left puts the body on the
    // inner side of the diagonal of legs 2 and 3, which at the reference passes through it
    for (int i = 0; i < walk.robot.leg_count; ++i) walk.feet.p_BF[i] += Vec3(offset, offset, 0);
    walk.Run(kQuadrupedShiftPatience - 1);
    EXPECT_TRUE(walk.starts.empty()) << offset;
    walk.Run(kQuadrupedShiftPatience);
    if (offset > 0) {
      ASSERT_FALSE(walk.starts.empty());
      EXPECT_EQ(walk.starts.front(), 0);
    } else {
      EXPECT_TRUE(walk.starts.empty()) << "lifted with the body outside the triangle";
    }
  }
}

// The classic wave gait, rear to front on the right (6, 4, 2) then on the left (5, 3, 1): 2 is
// followed by 5, which is no ring neighbour of it, so no token distribution gives this order.
const std::vector<int> kWave = {6, 4, 2, 5, 3, 1};

TEST(MovementLevel, AnImposedOrderIsFollowedWithRule1Kept) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  MovementConfig config;
  config.step_order = OrderOf(kWave);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> duration(15, 60);
  for (int sample = 0; sample < 5; ++sample) {
    std::vector<int> air(robot.leg_count, 30);
    if (sample > 0) {
      for (int& a : air) a = duration(rng);
    }
    AbstractWalk walk(robot, config, air);
    walk.Run(2000);
    ASSERT_GE(walk.starts.size(), 30u) << "sample " << sample;
    for (std::size_t k = 0; k < walk.starts.size(); ++k) {
      ASSERT_EQ(walk.starts[k] + 1, kWave[k % kWave.size()])
          << "step " << k << " sample " << sample;
    }
    EXPECT_EQ(walk.neighbours_up_together, 0) << "sample " << sample;
  }
}

TEST(MovementLevel, WhileAnImposedLegWaitsForItsNeighboursNoOtherLegSteps) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  AbstractWalk walk(robot, MovementConfig{}, {10, 30, 30, 10, 60, 30});
  walk.Tick();  // the tripod start: legs 1, 4, 5 step
  ASSERT_EQ(walk.starts, (std::vector<int>{0, 3, 4}));
  walk.level.ImposeNextStep(5, walk.state);  // leg 6, between legs 5 and 4
  while (std::max(walk.air[3], walk.air[4]) > 1) {
    walk.Tick();
    ASSERT_EQ(walk.starts.size(), 3u) << "a leg started while leg 6 waits for legs 4 and 5";
  }
  // Rule 2 alone would have let leg 2 step since legs 1 and 4 landed
  EXPECT_TRUE(walk.state.ring.MayStep(1, {true, true, true, true, false, true}));
  walk.Tick();  // leg 5 lands: leg 6 steps, alone
  ASSERT_EQ(walk.starts.size(), 4u);
  EXPECT_EQ(walk.starts.back(), 5);
  EXPECT_FALSE(walk.state.imposed_next);
  walk.Tick();  // Rule 2 again: legs 2 and 3 hold both their tokens, their neighbours are down
  EXPECT_EQ(walk.starts, (std::vector<int>{0, 3, 4, 5, 1, 2}));
  EXPECT_EQ(walk.neighbours_up_together, 0);
}

// The paper's only delays are those of legs looking for ground: while one searches, no leg
// begins a step, not even one far from it on the ring; the gait resumes when the search ends.
TEST(MovementLevel, NoStepBeginsWhileALegSearchesForAFoothold) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  AbstractWalk walk(robot, MovementConfig{}, {10, 10, 10, 10, 10, 10});
  walk.Tick();  // the tripod start: legs 1, 4, 5 step
  ASSERT_EQ(walk.starts, (std::vector<int>{0, 3, 4}));
  walk.air[0] = 0;  // leg 1 found no ground where its step ended: it searches
  walk.terrain.legs[0].mode = LegTerrainMode::kSearch;
  walk.terrain.legs[0].searching = true;
  walk.Run(100);  // legs 4 and 5 land; 2, 3 and 6 would be free to step but for the search
  EXPECT_EQ(walk.starts.size(), 3u);
  walk.terrain.legs[0].mode = LegTerrainMode::kSupport;  // ground found
  walk.terrain.legs[0].searching = false;
  walk.terrain.legs[0].stepping = false;
  walk.Tick();
  EXPECT_EQ(walk.starts, (std::vector<int>{0, 3, 4, 1, 2, 5}));
  EXPECT_EQ(walk.neighbours_up_together, 0);
}

// A leg whose foothold failed its trial is lifted back only once no ring neighbour is in the air
// for a step (Rule 1); a neighbour's step taken back in mid-air goes back at once; of two
// neighbours both waiting, the earlier in the numbering goes first.
TEST(MovementLevel, AFailedFootholdsLegIsLiftedBackOnlyOnceItsNeighboursAreDown) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  const MovementLevel level(robot, MovementConfig{});
  const Posture feet = ReferencePosture(robot);
  constexpr DriveCommand kStill{.speed = 0.0, .turn = 0.0};  // no leg starts a step of its own
  MovementState state = level.InitialState();
  TerrainState terrain;
  for (int i = 0; i < robot.leg_count; ++i) terrain.legs[i].support = Support::kLoaded;
  const auto take_back = [&](int leg, bool failed_trial) {
    terrain.legs[leg].mode = LegTerrainMode::kFailed;
    terrain.legs[leg].stepping = true;
    terrain.legs[leg].awaits_lift_back = failed_trial;
    terrain.legs[leg].step_origin = feet.p_BF[leg] + Vec3(-0.03, 0.0, 0.02);
  };
  const auto land = [&](int leg) {
    terrain.legs[leg].mode = LegTerrainMode::kSupport;
    terrain.legs[leg].stepping = false;
  };
  take_back(0, true);                             // leg 1's foothold failed its trial
  terrain.legs[2].mode = LegTerrainMode::kShift;  // leg 3, its neighbour, in the air
  terrain.legs[2].stepping = true;
  level.Step(kStill, feet, state, terrain);
  EXPECT_EQ(terrain.legs[0].mode, LegTerrainMode::kFailed);  // waits
  EXPECT_FALSE(StepInTheAir(terrain.legs[0]));
  land(2);
  level.Step(kStill, feet, state, terrain);
  EXPECT_EQ(terrain.legs[0].mode, LegTerrainMode::kShift);  // lifted back
  EXPECT_TRUE(StepInTheAir(terrain.legs[0]));

  land(0);
  take_back(2, false);  // leg 3's step, taken back in mid-air
  take_back(4, true);   // leg 5, its other neighbour, down on a failed foothold
  level.Step(kStill, feet, state, terrain);
  EXPECT_EQ(terrain.legs[2].mode, LegTerrainMode::kShift);
  EXPECT_EQ(terrain.legs[4].mode, LegTerrainMode::kFailed);

  land(2);
  land(4);
  take_back(0, true);
  take_back(2, true);  // legs 1 and 3, neighbours, both down on failed footholds
  level.Step(kStill, feet, state, terrain);
  EXPECT_EQ(terrain.legs[0].mode, LegTerrainMode::kShift);
  EXPECT_EQ(terrain.legs[2].mode, LegTerrainMode::kFailed);
  land(0);
  level.Step(kStill, feet, state, terrain);
  EXPECT_EQ(terrain.legs[2].mode, LegTerrainMode::kShift);
}

// At an inversion a step under way is undone: its foot goes back to the foothold it left. That
// foothold stays on the ground while the body goes on, so with a long stroke it can lie beyond
// the leg's comfortable reach (hexapod3: 0.8 of 9 cm); then the foot goes no farther back than
// a step the new way would put it, the back of the stroke, unless undo_within_stroke is off. A
// foothold within reach is gone back to as it is, and so is a failed one (ground known to bear).
TEST(MovementLevel, AtAnInversionAStepUnderWayGoesBackToItsFootholdIfItReachesIt) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  const Posture feet = ReferencePosture(robot);
  const double reference_x = robot.legs[0].p_BF_reference.x();
  constexpr DriveCommand kBack{.speed = -1.0, .turn = 0.0};
  struct Case {
    bool within;
    double origin_behind;  // m, how far behind the reference the step left its foothold
    bool failed;
    double goal_behind;  // m, where the foot is sent back to
  };
  for (const Case& c : {Case{true, 0.08, false, 0.03}, Case{false, 0.08, false, 0.08},
                        Case{true, 0.05, false, 0.05}, Case{true, 0.08, true, 0.08}}) {
    MovementConfig config;  // stroke 0.06: the back of a backward stroke 3 cm behind
    config.undo_within_stroke = c.within;
    const MovementLevel level(robot, config);
    MovementState state = level.InitialState();
    state.last_direction = c.failed ? -1.0 : 1.0;  // walking ahead until now: an inversion
    TerrainState terrain;
    for (int i = 0; i < robot.leg_count; ++i) terrain.legs[i].support = Support::kLoaded;
    terrain.legs[0].mode = c.failed ? LegTerrainMode::kFailed : LegTerrainMode::kShift;
    terrain.legs[0].stepping = true;
    terrain.legs[0].step_origin = feet.p_BF[0] - Vec3(c.origin_behind, 0.0, 0.0);
    level.Step(kBack, feet, state, terrain);
    EXPECT_EQ(terrain.legs[0].mode, LegTerrainMode::kShift);
    EXPECT_NEAR(terrain.legs[0].shift_goal.x(), reference_x - c.goal_behind, 1e-9)
        << "within " << c.within << ", " << c.origin_behind << " m behind, failed " << c.failed;
  }
}

// Turning moves each side's stroke by the turn stroke (the stroke unless set), within the
// longer of the two: a robot may walk with long strokes and turn with shorter ones.
TEST(MovementLevel, ATurnChangesEachSidesStrokeByTheTurnStroke) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // leg 1 left, leg 2 right
  MovementConfig config;
  config.stroke = 0.06;
  const MovementLevel paper(robot, config);
  config.turn_stroke = 0.04;
  const MovementLevel shorter(robot, config);
  const auto strokes = [](const MovementLevel& level, double speed, double turn) {
    const DriveCommand command{.speed = speed, .turn = turn};
    return std::array<double, 2>{level.StrokeOf(0, command), level.StrokeOf(1, command)};
  };
  using Pair = std::array<double, 2>;
  const auto expect = [](const Pair& got, const Pair& want) {
    EXPECT_NEAR(got[0], want[0], 1e-12);
    EXPECT_NEAR(got[1], want[1], 1e-12);
  };
  expect(strokes(paper, 1.0, 0.0), Pair{0.06, 0.06});
  expect(strokes(paper, 0.0, 1.0), Pair{-0.06, 0.06});  // turning left on the spot
  expect(strokes(paper, 1.0, 0.5), Pair{0.03, 0.06});   // the outer side at most the stroke
  expect(strokes(paper, 0.5, -0.25), Pair{0.045, 0.015});
  expect(strokes(shorter, 1.0, 0.0), Pair{0.06, 0.06});
  expect(strokes(shorter, 0.0, 1.0), Pair{-0.04, 0.04});
  expect(strokes(shorter, 1.0, 0.5), Pair{0.04, 0.06});
  expect(strokes(shorter, 0.5, -0.25), Pair{0.04, 0.02});
  config.stroke = 0.03;  // a turn stroke longer than the stroke bounds the strokes instead
  const MovementLevel longer(robot, config);
  expect(strokes(longer, 0.0, 1.0), Pair{-0.04, 0.04});
  expect(strokes(longer, 1.0, 0.5), Pair{0.01, 0.04});
}

// On Genghis II a supporting leg's load cannot be read while the balances move its joints. With
// the latch, a leg last read as loaded still counts as on the ground, and its neighbours step;
// without it (the paper's robot) they wait for a fresh reading. A leg last read as unloaded, or
// one never read at all, holds its neighbours either way.
TEST(MovementLevel, ASupportingLegLastReadAsLoadedLetsItsNeighboursStepOnlyWithTheLatch) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  for (const bool latch : {true, false}) {
    for (const int leg3_loaded_readings : {2, 0}) {
      MovementConfig config;
      config.latch_support = latch;
      AbstractWalk walk(robot, config);
      // leg 3 (between 1 and 5) unknown now; leg 6 (between 5 and 4) never read
      walk.terrain.legs[2].support = Support::kUnknown;
      walk.terrain.legs[2].loaded_readings = leg3_loaded_readings;
      walk.terrain.legs[5].support = Support::kUnknown;
      walk.terrain.legs[5].loaded_readings = 0;
      walk.Tick();  // the tripod start: legs 1, 4 and 5 hold both their tokens
      // 4 and 5 wait for leg 6; leg 1 steps if leg 3 counts as on the ground
      const bool leg1_may_step = latch && leg3_loaded_readings > 0;
      EXPECT_EQ(walk.starts, leg1_may_step ? std::vector<int>{0} : std::vector<int>{})
          << "latch " << latch << ", leg 3's loaded readings " << leg3_loaded_readings;
    }
  }
}

// With hold_waiting_legs, a leg that holds both tokens and waits only for a neighbour's landing
// is marked so (ground accommodation then leaves it be), and steps once the neighbour is down,
// though its own foot no longer reads loaded: its neighbours' lifts took the load off it.
TEST(MovementLevel, ALegWaitingOnlyForANeighboursLandingStepsThoughItReadsUnloaded) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  MovementConfig config;
  config.hold_waiting_legs = true;
  AbstractWalk walk(robot, config, {10, 10, 10, 10, 10, 10});
  walk.terrain.legs[2].mode = LegTerrainMode::kShift;  // leg 3, a neighbour of 1, still up
  walk.terrain.legs[2].stepping = true;
  walk.air[2] = 5;
  walk.Tick();  // the tripod start: leg 4 steps, legs 1 and 5 wait for leg 3
  ASSERT_EQ(walk.starts, (std::vector<int>{3}));
  EXPECT_TRUE(walk.terrain.legs[0].awaits_step);
  EXPECT_TRUE(walk.terrain.legs[4].awaits_step);
  EXPECT_FALSE(walk.terrain.legs[1].awaits_step);  // leg 2 does not hold both tokens
  walk.terrain.legs[0].support = Support::kUnloaded;
  walk.Run(3);
  EXPECT_EQ(walk.starts.size(), 1u);  // leg 3 still up
  walk.Tick();                        // leg 3 lands
  EXPECT_EQ(walk.starts, (std::vector<int>{3, 0, 4}));
  walk.Tick();
  EXPECT_FALSE(walk.terrain.legs[0].awaits_step);  // it is stepping
  EXPECT_EQ(walk.neighbours_up_together, 0);
}

// Each token is held by the one of its two legs that stepped less recently: what Rule 2 reads.
// Imposed steps keep it so, whoever held the tokens, and Rule 2 resumes from there.
TEST(MovementLevel, AfterImposedStepsTheTokensStillSayWhichNeighbourSteppedLast) {
  for (const char* name : {"hexapod3", "genghis2"}) {
    const RobotModel robot = testing::ShippedRobot(name);
    const int n = robot.leg_count;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> leg(0, n - 1), duration(15, 45);
    std::vector<int> air(n);
    for (int& a : air) a = duration(rng);
    AbstractWalk walk(robot, MovementConfig{}, air);
    auto check_tokens = [&] {
      for (int k = 0; k < n; ++k) {
        const int a = robot.neighbour_ring[k], b = robot.neighbour_ring[(k + 1) % n];
        if (walk.last_start[a] == 0 || walk.last_start[b] == 0) continue;  // not both stepped
        const int least_recent = walk.last_start[a] < walk.last_start[b] ? a : b;
        ASSERT_EQ(walk.state.ring.Holder(k), least_recent) << name << " token " << k;
      }
      ASSERT_FALSE(walk.state.ring.Deadlocked()) << name;
    };
    for (int tick = 0; tick < 3000; ++tick) {
      if (tick % 40 == 0 && tick < 1500) walk.level.ImposeNextStep(leg(rng), walk.state);
      walk.Tick();
      check_tokens();
    }
    // Rule 2 alone for the second half: neighbours alternate and every leg keeps stepping
    const std::size_t from = walk.starts.size();
    walk.Run(4000);
    std::array<int, kMaxLegs> count{};
    for (int i = 0; i < n; ++i) {
      for (int neighbour : walk.state.ring.Neighbours(i)) {
        int last = -1;
        for (std::size_t s = from; s < walk.starts.size(); ++s) {
          const int l = walk.starts[s];
          if (l != i && l != neighbour) continue;
          EXPECT_NE(l, last) << name << ": legs " << i + 1 << " and " << neighbour + 1;
          last = l;
        }
      }
    }
    for (std::size_t s = from; s < walk.starts.size(); ++s) ++count[walk.starts[s]];
    for (int i = 0; i < n; ++i) EXPECT_GE(count[i], 10) << name << " leg " << i + 1;
    EXPECT_EQ(walk.neighbours_up_together, 0) << name;
  }
}

TEST(MovementLevel, AnOutOfRangeImpositionWithdrawsTheRequest) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  const MovementLevel level(robot, MovementConfig{});
  MovementState state = level.InitialState();
  level.ImposeNextStep(2, state);
  EXPECT_EQ(state.imposed_next, 2);
  level.ImposeNextStep(robot.leg_count, state);
  EXPECT_FALSE(state.imposed_next);
}

// Winding +4 on a hexapod (n - 2): only leg 2 holds both its tokens, and a single step runs
// round the ring 1-3-5-6-4-2 backwards, one leg at a time, for ever.
TEST(MovementLevel, StartsFromTheConfiguredTokens) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  MovementConfig config;
  config.start_token_holders = std::array<int, kMaxLegs>{2, 4, 5, 3, 1, 1};  // 3 5 6 4 2 2
  AbstractWalk walk(robot, config);
  EXPECT_EQ(walk.state.ring.Winding(), 4);
  for (int k = 0; k < robot.leg_count; ++k) {
    EXPECT_EQ(walk.state.ring.Holder(k), (*config.start_token_holders)[k]);
  }
  walk.Run(1500);
  const std::vector<int> backwards = {2, 4, 6, 5, 3, 1};
  ASSERT_GE(walk.starts.size(), 30u);
  for (std::size_t k = 0; k < walk.starts.size(); ++k) {
    ASSERT_EQ(walk.starts[k] + 1, backwards[k % backwards.size()]) << "step " << k;
  }
  EXPECT_EQ(walk.state.ring.Winding(), 4);
}

TEST(MovementLevel, RefusesAStartOrAnOrderTheRobotCannotUse) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  auto with_holders = [](std::array<int, kMaxLegs> holders) {
    MovementConfig config;
    config.start_token_holders = holders;
    return config;
  };
  auto with_order = [](const std::vector<int>& legs) {
    MovementConfig config;
    config.step_order = OrderOf(legs);
    return config;
  };
  // token 1-3 given to leg 5
  EXPECT_THROW(MovementLevel(robot, with_holders({4, 4, 5, 3, 1, 1})), std::invalid_argument);
  // every token with the later leg: nobody holds both, a deadlock
  EXPECT_THROW(MovementLevel(robot, with_holders({2, 4, 5, 3, 1, 0})), std::invalid_argument);
  EXPECT_THROW(MovementLevel(robot, with_holders({2, 4, 5, 3, 1, 9})), std::invalid_argument);
  EXPECT_THROW(MovementLevel(robot, with_order({1, 2, 3, 4, 5})), std::invalid_argument);
  EXPECT_THROW(MovementLevel(robot, with_order({1, 2, 3, 4, 5, 6, 7})), std::invalid_argument);
  EXPECT_NO_THROW(MovementLevel(robot, with_order({1, 2, 3, 4, 5, 6, 1})));
}

}  // namespace
}  // namespace terrapod
