#include "terrapod/movement/token_ring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "test_robots.h"

namespace terrapod {
namespace {

// An abstract gait: each leg, once it steps, is off the ground for its step duration; legs step
// as soon as the token ring allows. Decisions are taken leg by leg within a tick, as independent
// processes would.
struct GaitRun {
  std::vector<std::vector<int>> lifts;  // per tick, the legs that lifted in it
  int neighbours_off_together = 0;      // ticks breaking Rule 1
};

GaitRun Simulate(const RobotModel& robot, TokenRing ring, const std::vector<double>& durations,
                 double seconds, double dt = 0.01) {
  GaitRun run;
  const int n = robot.leg_count;
  std::array<double, kMaxLegs> airborne_until{}, last_step{};
  for (int i = 0; i < n; ++i) last_step[i] = -1.0 - i;
  for (double t = 0; t < seconds; t += dt) {
    std::array<bool, kMaxLegs> on_ground{};
    for (int i = 0; i < n; ++i) on_ground[i] = t >= airborne_until[i];
    if (ring.Deadlocked()) ring.BreakDeadlock(last_step);
    std::vector<int> lifted;
    for (int i = 0; i < n; ++i) {
      if (!on_ground[i] || !ring.MayStep(i, on_ground)) continue;
      ring.Stepped(i);
      on_ground[i] = false;
      airborne_until[i] = t + durations[i];
      last_step[i] = t;
      lifted.push_back(i);
    }
    for (int i = 0; i < n; ++i) {
      for (int neighbour : ring.Neighbours(i)) {
        if (!on_ground[i] && !on_ground[neighbour]) ++run.neighbours_off_together;
      }
    }
    run.lifts.push_back(lifted);
  }
  return run;
}

// A random token distribution, of the given winding if one is asked for.
TokenRing RandomRing(const RobotModel& robot, std::mt19937& rng,
                     std::optional<int> winding = std::nullopt) {
  TokenRing ring(robot.neighbour_ring, robot.leg_count);
  std::bernoulli_distribution coin(0.5);
  do {
    for (int k = 0; k < robot.leg_count; ++k) ring.SetHolder(k, coin(rng));
  } while (winding && ring.Winding() != *winding);
  return ring;
}

// The share of steps in the second half of a run taken in tripod groups: both tripod partners
// (legs 1 4 5, or 2 3 6) lifted within 0.15 s of it.
double TripodShare(const GaitRun& run, double dt = 0.01) {
  const int partners[6][2] = {{3, 4}, {2, 5}, {1, 5}, {0, 4}, {0, 3}, {1, 2}};
  const long window = std::lround(0.15 / dt);
  auto lifted_near = [&](int leg, long tick) {
    for (long u = std::max(0L, tick - window); u <= tick + window && u < long(run.lifts.size());
         ++u) {
      for (int i : run.lifts[u]) {
        if (i == leg) return true;
      }
    }
    return false;
  };
  int grouped = 0, steps = 0;
  for (long tick = long(run.lifts.size()) / 2; tick < long(run.lifts.size()); ++tick) {
    for (int leg : run.lifts[tick]) {
      ++steps;
      grouped += lifted_near(partners[leg][0], tick) && lifted_near(partners[leg][1], tick);
    }
  }
  return steps > 0 ? static_cast<double>(grouped) / steps : 0.0;
}

TEST(TokenRing, NeverLiftsTwoNeighbours) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> duration(0.3, 1.5);
  for (int sample = 0; sample < 20; ++sample) {
    std::vector<double> durations(robot.leg_count);
    for (double& d : durations) d = duration(rng);
    const GaitRun run = Simulate(robot, RandomRing(robot, rng), durations, 60.0);
    EXPECT_EQ(run.neighbours_off_together, 0) << "sample " << sample;
  }
}

// The paper: from an arbitrary start, with every step taking the same time, the tripod gait
// emerges. It does from every distribution of zero winding (see TokenRing::Winding), with equal
// step times and with step times 5% apart.
TEST(TokenRing, ATripodGaitEmergesFromAnyStartOfZeroWinding) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jitter(0.475, 0.525);
  for (int sample = 0; sample < 20; ++sample) {
    std::vector<double> durations(robot.leg_count, 0.5);
    if (sample % 2 == 1) {
      for (double& d : durations) d = jitter(rng);
    }
    const GaitRun run = Simulate(robot, RandomRing(robot, rng, 0), durations, 40.0);
    EXPECT_EQ(TripodShare(run), 1.0) << "sample " << sample;
  }
}

// What the paper leaves out: any other winding is kept for ever, and no tripod appears.
TEST(TokenRing, AnotherWindingNeverGivesATripod) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  std::mt19937 rng(4);
  for (int winding : {-4, -2, 2, 4}) {
    const TokenRing start = RandomRing(robot, rng, winding);
    const GaitRun run = Simulate(robot, start, std::vector<double>(robot.leg_count, 0.5), 40.0);
    EXPECT_EQ(TripodShare(run), 0.0) << "winding " << winding;
  }
}

TEST(TokenRing, StepsKeepTheWindingAndAnExchangeNegatesIt) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  std::mt19937 rng(6);
  for (int sample = 0; sample < 50; ++sample) {
    TokenRing ring = RandomRing(robot, rng);
    const int winding = ring.Winding();
    for (int leg = 0; leg < robot.leg_count; ++leg) {
      if (ring.HoldsBothTokens(leg)) ring.Stepped(leg);
      EXPECT_EQ(ring.Winding(), winding);
    }
    ring.ExchangeAll();
    EXPECT_EQ(ring.Winding(), -winding);
  }
}

TEST(TokenRing, NeighboursAlternateTheirSteps) {  // Rule 2
  const RobotModel robot = testing::ShippedRobot("hexapod3");
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> duration(0.3, 1.0);
  std::vector<double> durations(robot.leg_count);
  for (double& d : durations) d = duration(rng);
  const TokenRing start = RandomRing(robot, rng);
  const GaitRun run = Simulate(robot, start, durations, 60.0);
  for (int leg = 0; leg < robot.leg_count; ++leg) {
    for (int neighbour : start.Neighbours(leg)) {
      int last = -1;  // which of the two stepped last
      for (const auto& lifted : run.lifts) {
        for (int i : lifted) {
          if (i != leg && i != neighbour) continue;
          EXPECT_NE(i, last) << "legs " << leg + 1 << " and " << neighbour + 1;
          last = i;
        }
      }
    }
  }
}

TEST(TokenRing, ExchangingAllTokensHandsTheStepBackToTheLegsThatJustStepped) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  TokenRing ring(robot.neighbour_ring, robot.leg_count);
  std::array<bool, kMaxLegs> tripod{};
  tripod[0] = tripod[3] = tripod[4] = true;  // legs 1, 4, 5
  ASSERT_TRUE(ring.GiveBothTokensTo(tripod));
  for (int leg : {0, 3, 4}) ring.Stepped(leg);
  for (int leg : {1, 2, 5}) EXPECT_TRUE(ring.HoldsBothTokens(leg));
  ring.ExchangeAll();  // a sudden inversion: 1, 4, 5 undo their step
  for (int leg : {0, 3, 4}) EXPECT_TRUE(ring.HoldsBothTokens(leg));
  for (int leg : {1, 2, 5}) EXPECT_FALSE(ring.HoldsBothTokens(leg));
}

TEST(TokenRing, GivingBothTokensNeedsNonNeighboursCoveringTheRing) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  TokenRing ring(robot.neighbour_ring, robot.leg_count);
  std::array<bool, kMaxLegs> neighbours{};
  neighbours[0] = neighbours[2] = true;  // legs 1 and 3 share a token
  EXPECT_FALSE(ring.GiveBothTokensTo(neighbours));
  std::array<bool, kMaxLegs> partial{};
  partial[0] = true;
  EXPECT_FALSE(ring.GiveBothTokensTo(partial));
}

TEST(TokenRing, SetHoldersTakesOnlyLegsSharingEachTokenAndNoDeadlock) {
  const RobotModel robot = testing::ShippedRobot("hexapod3");  // ring 1-3-5-6-4-2
  TokenRing ring(robot.neighbour_ring, robot.leg_count);
  const std::array<int, kMaxLegs> wave = {2, 4, 5, 3, 1, 1};  // winding 4: only leg 2 holds both
  ASSERT_TRUE(ring.SetHolders(wave));
  for (int k = 0; k < robot.leg_count; ++k) EXPECT_EQ(ring.Holder(k), wave[k]);
  EXPECT_EQ(ring.Winding(), 4);
  EXPECT_FALSE(ring.SetHolders({0, 4, 5, 3, 1, 5}));  // token 2-1 to leg 6
  EXPECT_FALSE(ring.SetHolders({2, 4, 5, 3, 1, 0}));  // every token with the later leg
  for (int k = 0; k < robot.leg_count; ++k) EXPECT_EQ(ring.Holder(k), wave[k]) << "changed";
}

// An imposed step of a leg holding only one of its tokens: both end with its neighbours, so each
// pair's token is with the leg that stepped less recently. The winding changes by 2.
TEST(TokenRing, AnImposedStepLeavesBothTokensWithTheNeighbours) {
  const RobotModel robot = testing::ShippedRobot("genghis2");  // ring 1-3-5-6-4-2
  TokenRing ring(robot.neighbour_ring, robot.leg_count);
  std::array<bool, kMaxLegs> tripod{};
  tripod[0] = tripod[3] = tripod[4] = true;  // legs 1, 4, 5
  ASSERT_TRUE(ring.GiveBothTokensTo(tripod));
  ring.Stepped(0);  // leg 1 steps by Rule 2: token 1-3 goes to leg 3; 3-5 is with leg 5
  ASSERT_EQ(ring.Holder(0), 2);
  ASSERT_EQ(ring.Holder(1), 4);
  ASSERT_EQ(ring.Winding(), 0);
  ring.Stepped(2);  // leg 3 is made to step
  EXPECT_EQ(ring.Holder(0), 0);
  EXPECT_EQ(ring.Holder(1), 4);
  EXPECT_EQ(ring.Winding(), -2);
  EXPECT_FALSE(ring.Deadlocked());
}

TEST(TokenRing, TheRotationalDistributionIsADeadlockThatIsBroken) {
  const RobotModel robot = testing::ShippedRobot("genghis2");
  TokenRing ring(robot.neighbour_ring, robot.leg_count);  // every token with the later leg
  EXPECT_TRUE(ring.Deadlocked());
  std::array<double, kMaxLegs> last_step{};
  for (int i = 0; i < robot.leg_count; ++i) last_step[i] = i;
  last_step[3] = -5.0;  // leg 4 has waited longest
  ring.BreakDeadlock(last_step);
  EXPECT_FALSE(ring.Deadlocked());
  EXPECT_TRUE(ring.HoldsBothTokens(3));
}

}  // namespace
}  // namespace terrapod
