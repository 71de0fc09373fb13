// A foothold found well below the one a step left is on trial until it has carried the body
// while the leg's neighbours stepped; failing it is a foothold failure.
#include "terrapod/terrain/foothold_trial.h"

#include <gtest/gtest.h>

#include <array>

namespace terrapod {
namespace {

LegTerrainState Landed(double origin_z) {
  LegTerrainState leg;
  leg.step_origin = Vec3(0.2, 0.15, origin_z);
  return leg;
}

TEST(FootholdTrial, OnlyAFootholdMoreThanTheDepthBelowTheStepsOriginGoesOnTrial) {
  LegTerrainState leg = Landed(-0.08);
  BeginFootholdTrial(leg, Vec3(0.25, 0.15, -0.13), 0.06);  // 5 cm down: a rough patch
  EXPECT_FALSE(leg.on_trial);
  BeginFootholdTrial(leg, Vec3(0.25, 0.15, -0.15), 0.06);  // 7 cm down
  EXPECT_TRUE(leg.on_trial);
}

TEST(FootholdTrial, EndsOnceTheNeighboursHaveSteppedAndAreDownAgain) {
  LegTerrainState leg = Landed(-0.08);
  BeginFootholdTrial(leg, Vec3(0.25, 0.15, -0.16), 0.06);
  UpdateFootholdTrial(leg, false);  // the neighbours have not lifted yet
  EXPECT_TRUE(leg.on_trial);
  UpdateFootholdTrial(leg, true);
  EXPECT_TRUE(leg.on_trial);
  UpdateFootholdTrial(leg, false);
  EXPECT_FALSE(leg.on_trial);
}

TEST(FootholdTrial, AFailureIsCountedAndTakesBackTheStepAndTheNeighboursStepsInTheAir) {
  std::array<LegTerrainState, kMaxLegs> legs{};
  legs[0] = Landed(-0.08);
  BeginFootholdTrial(legs[0], Vec3(0.25, 0.15, -0.16), 0.06);
  legs[1].stepping = true;  // in the air
  legs[1].mode = LegTerrainMode::kShift;
  legs[2].stepping = true;  // already coming down: its step goes on
  legs[2].mode = LegTerrainMode::kDescend;
  const std::array<int, 2> neighbours{1, 2};
  OnFootholdFailed(legs[0], neighbours, legs);
  EXPECT_EQ(legs[0].foothold_failures, 1);
  EXPECT_EQ(legs[0].mode, LegTerrainMode::kFailed);
  EXPECT_TRUE(legs[0].stepping);  // so the movement level undoes it
  EXPECT_FALSE(legs[0].on_trial);
  EXPECT_EQ(legs[1].mode, LegTerrainMode::kFailed);
  EXPECT_EQ(legs[1].foothold_failures, 0);  // its own ground did not fail it
  EXPECT_EQ(legs[2].mode, LegTerrainMode::kDescend);
}

}  // namespace
}  // namespace terrapod
