#include "terrapod/posture/optimal_posture.h"

#include <gtest/gtest.h>

#include <random>

#include "posture/posture_test_support.h"
#include "terrapod/posture/posture_distance.h"

namespace terrapod {
namespace {

using testing::RandomPosture;
using testing::ShippedRobot;

TEST(OptimalPosture, RigidlyDisplacedReferenceComesBackExactly) {
  const RobotModel robot = ShippedRobot("hexapod3");
  const Posture r = ReferencePosture(robot);
  Vec6 omega;
  omega << 0.02, -0.01, 0.015, 0.2, -0.1, 0.05;
  Posture moved = r;
  for (int i = 0; i < r.leg_count; ++i) moved.p_BF[i] = Transform(omega, r.p_BF[i]);
  const OptimalPosture best = SolveOptimalPosture(moved, r);
  EXPECT_LT(best.distance, 1e-20);
  EXPECT_LT(Distance(best.posture, r), 1e-20);
}

TEST(OptimalPosture, IsTheMinimumOfDOverAllGestures) {  // Definition 7
  for (const std::string& name : testing::ShippedRobotNames()) {
    const RobotModel robot = ShippedRobot(name);
    const Posture r = ReferencePosture(robot);
    std::mt19937 rng(17);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (int sample = 0; sample < 20; ++sample) {
      const Posture p = RandomPosture(robot, 0.6, rng).feet;
      const OptimalPosture best = SolveOptimalPosture(p, r);
      // the gradient vanishes there (eq. 4) ...
      EXPECT_LT(DistanceGradient(best.posture, r).norm(), 1e-10) << name;
      // ... the polygon is the same one ...
      EXPECT_LT(testing::PolygonDeformation(p, best.posture), 1e-12);
      // ... and no nearby gesture does better
      for (int trial = 0; trial < 50; ++trial) {
        Vec6 nudge;
        for (int k = 0; k < 6; ++k) nudge[k] = noise(rng);
        EXPECT_GE(DistanceAfter(nudge, best.posture, r), best.distance - 1e-15);
      }
      // and omega is the gesture that gets there
      EXPECT_NEAR(DistanceAfter(best.omega, p, r), best.distance, 1e-12);
    }
  }
}

}  // namespace
}  // namespace terrapod
