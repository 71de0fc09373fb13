#include "sim/terrain_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace terrapod::sim {
namespace {

using Type = TerrainFeature::Type;

constexpr double kEps = 1e-12;

TerrainFeature Feature(Type type) {
  TerrainFeature f;
  f.type = type;
  return f;
}

TerrainFeature Step(double x, double height) {
  TerrainFeature f = Feature(Type::kStep);
  f.x = x;
  f.height = height;
  return f;
}

// A box, hole or soft patch over [x0, x1) x [y0, y1).
TerrainFeature Rect(Type type, double x0, double x1, double y0, double y1) {
  TerrainFeature f = Feature(type);
  f.center = {(x0 + x1) / 2, (y0 + y1) / 2};
  f.size = {x1 - x0, y1 - y0};
  return f;
}

TerrainFeature Slope(double x, double length, double angle) {
  TerrainFeature f = Feature(Type::kSlope);
  f.x = x;
  f.length = length;
  f.angle = angle;
  return f;
}

TerrainFeature Stairs(double x, int count, double rise, double run) {
  TerrainFeature f = Feature(Type::kStairs);
  f.x = x;
  f.count = count;
  f.rise = rise;
  f.run = run;
  return f;
}

TerrainFeature Rough(double x0, double x1, double amplitude, double cell) {
  TerrainFeature f = Feature(Type::kRough);
  f.x_range = {x0, x1};
  f.amplitude = amplitude;
  f.cell = cell;
  return f;
}

TerrainFeature Soft(double x0, double x1, double y0, double y1, double sink) {
  TerrainFeature f = Rect(Type::kSoft, x0, x1, y0, y1);
  f.sink = sink;
  return f;
}

TEST(TerrainMap, FlatGroundIsZeroEverywhere) {
  const TerrainMap map({Feature(Type::kFlat)}, 1);
  EXPECT_EQ(map.Height(0, 0), 0);
  EXPECT_EQ(map.Height(-50, 7), 0);
  EXPECT_EQ(map.RigidHeight(3, -2), 0);
  EXPECT_EQ(TerrainMap({}, 1).Height(1, 1), 0);
}

TEST(TerrainMap, StepRaisesEverythingFromItsEdgeOn) {
  const TerrainMap map({Step(1.0, 0.1)}, 1);
  EXPECT_EQ(map.Height(0.99, 0), 0);
  EXPECT_EQ(map.Height(1.0, 0), 0.1);
  EXPECT_EQ(map.Height(30, -5), 0.1);
  EXPECT_EQ(TerrainMap({Step(1.0, -0.1)}, 1).Height(2, 3), -0.1);
}

TEST(TerrainMap, BoxRaisesItsHalfOpenRectangle) {
  TerrainFeature box = Rect(Type::kBox, 1, 2, -0.5, 0.5);
  box.height = 0.2;
  const TerrainMap map({box}, 1);
  EXPECT_EQ(map.Height(1.5, 0), 0.2);
  EXPECT_EQ(map.Height(1.0, -0.5), 0.2);  // lower corner inside
  EXPECT_EQ(map.Height(2.0, 0), 0);       // upper edges outside
  EXPECT_EQ(map.Height(1.5, 0.5), 0);
  EXPECT_EQ(map.Height(0.99, 0), 0);
  EXPECT_EQ(map.Height(1.5, -0.51), 0);
}

TEST(TerrainMap, HoleLowersItsRectangle) {
  TerrainFeature hole = Rect(Type::kHole, 1, 2, -0.5, 0.5);
  hole.depth = 0.3;
  const TerrainMap map({hole}, 1);
  EXPECT_EQ(map.Height(1.5, 0.2), -0.3);
  EXPECT_EQ(map.Height(1.5, 0.6), 0);
  EXPECT_EQ(map.Height(2.1, 0), 0);
}

TEST(TerrainMap, DitchLowersItsWidthAtAllY) {
  TerrainFeature ditch = Feature(Type::kDitch);
  ditch.x = 1;
  ditch.width = 0.25;
  ditch.depth = 0.4;
  const TerrainMap map({ditch}, 1);
  EXPECT_EQ(map.Height(0.99, 0), 0);
  EXPECT_EQ(map.Height(1.0, 0), -0.4);
  EXPECT_EQ(map.Height(1.2, 100), -0.4);
  EXPECT_EQ(map.Height(1.25, 0), 0);
}

TEST(TerrainMap, WallIsKWallThicknessThick) {
  TerrainFeature wall = Feature(Type::kWall);
  wall.x = 2;
  wall.height = 0.5;
  const TerrainMap map({wall}, 1);
  EXPECT_EQ(map.Height(1.99, 0), 0);
  EXPECT_EQ(map.Height(2.0, -9), 0.5);
  EXPECT_EQ(map.Height(2.0 + kWallThickness * 0.99, 0), 0.5);
  EXPECT_EQ(map.Height(2.0 + kWallThickness, 0), 0);
}

TEST(TerrainMap, SlopeRisesLinearlyThenStaysAtItsTop) {
  const double angle = 0.2, top = 2.0 * std::tan(angle);
  const TerrainMap map({Slope(1, 2, angle)}, 1);
  EXPECT_EQ(map.Height(0.5, 0), 0);
  EXPECT_NEAR(map.Height(2.0, 4), std::tan(angle), kEps);
  EXPECT_NEAR(map.Height(3.0, 0), top, kEps);
  EXPECT_NEAR(map.Height(10.0, 0), top, kEps);
  EXPECT_NEAR(TerrainMap({Slope(1, 2, -angle)}, 1).Height(5, 0), -top, kEps);
}

TEST(TerrainMap, StairsClimbCountStepsThenStayLevel) {
  const TerrainMap map({Stairs(1, 3, 0.1, 0.3)}, 1);
  EXPECT_EQ(map.Height(0.99, 0), 0);
  EXPECT_NEAR(map.Height(1.0, 0), 0.1, kEps);  // the first step starts at x
  EXPECT_NEAR(map.Height(1.29, 0), 0.1, kEps);
  EXPECT_NEAR(map.Height(1.31, 0), 0.2, kEps);
  EXPECT_NEAR(map.Height(1.61, 0), 0.3, kEps);
  EXPECT_NEAR(map.Height(5.0, 0), 0.3, kEps);  // no more than count steps
  EXPECT_NEAR(TerrainMap({Stairs(1, 2, -0.1, 0.3)}, 1).Height(9, 0), -0.2, kEps);
}

TEST(TerrainMap, OverlappingFeaturesAddUp) {
  TerrainFeature box = Rect(Type::kBox, 2, 3, -1, 1);
  box.height = 0.2;
  const TerrainMap box_on_step({Step(1, 0.1), box}, 1);
  EXPECT_NEAR(box_on_step.Height(2.5, 0), 0.3, kEps);
  EXPECT_NEAR(box_on_step.Height(3.5, 0), 0.1, kEps);

  TerrainFeature hole = Rect(Type::kHole, 1.5, 1.7, -1, 1);
  hole.depth = 0.05;
  const TerrainMap hole_in_slope({Slope(1, 2, 0.1), hole}, 1);
  EXPECT_NEAR(hole_in_slope.Height(1.6, 0), 0.6 * std::tan(0.1) - 0.05, kEps);
  EXPECT_NEAR(hole_in_slope.Height(1.8, 0), 0.8 * std::tan(0.1), kEps);
}

TEST(TerrainMap, CliffOverridesEveryFeatureBeyondIt) {
  TerrainFeature cliff = Feature(Type::kCliff);
  cliff.x = 3;
  const TerrainMap map({Step(1, 0.2), cliff, Stairs(2, 5, 0.1, 0.5), Soft(2, 4, -1, 1, 0.05)}, 1);
  EXPECT_NEAR(map.Height(2.9, 0), 0.2 + 0.2, kEps);
  EXPECT_EQ(map.Height(3.0, 0), -kCliffDepth);
  EXPECT_EQ(map.Height(50, 7), -kCliffDepth);
  EXPECT_EQ(map.RigidHeight(3.5, 0), -kCliffDepth);
}

TEST(TerrainMap, RoughStaysWithinItsAmplitudeInsideItsRange) {
  const TerrainMap map({Rough(1, 3, 0.04, 0.1)}, 7);
  std::set<double> heights;
  for (double x = 1.05; x < 3; x += 0.1) {
    for (double y = -1.95; y < 2; y += 0.1) {
      const double z = map.Height(x, y);
      EXPECT_LE(std::abs(z), 0.04);
      heights.insert(z);
    }
  }
  EXPECT_GT(heights.size(), 700u);  // 20 x 40 cells, nearly all different
  EXPECT_EQ(map.Height(0.99, 0), 0);
  EXPECT_EQ(map.Height(3.0, 0), 0);
}

TEST(TerrainMap, RoughIsConstantWithinOneCellAlignedToItsLowerCorner) {
  TerrainFeature rough = Rough(1.03, 3, 0.04, 0.1);
  rough.y_range = Eigen::Vector2d(0.01, 1);
  const TerrainMap map({rough}, 7);
  const double z = map.Height(1.24, 0.22);  // the cell [1.23, 1.33) x [0.21, 0.31)
  EXPECT_EQ(map.Height(1.32, 0.30), z);
  EXPECT_EQ(map.Height(1.28, 0.26), z);
  EXPECT_NE(map.Height(1.22, 0.26), z);
  EXPECT_NE(map.Height(1.34, 0.26), z);
  EXPECT_NE(map.Height(1.28, 0.20), z);
  EXPECT_NE(map.Height(1.28, 0.32), z);
}

TEST(TerrainMap, RoughIsBitIdenticalForTheSameSeedAndDiffersForAnother) {
  const std::vector<TerrainFeature> terrain = {Rough(0, 2, 0.05, 0.1)};
  const TerrainMap a(terrain, 42), b(terrain, 42), c(terrain, 43);
  int differ = 0;
  for (double x = 0.05; x < 2; x += 0.1) {
    for (double y = -0.95; y < 1; y += 0.1) {
      EXPECT_EQ(a.Height(x, y), b.Height(x, y));
      differ += a.Height(x, y) != c.Height(x, y);
    }
  }
  EXPECT_GT(differ, 390);  // of 400 cells
}

// Pins the documented generator (mix, mt19937_64, (draw >> 11) * 2^-53): every scenario's terrain
// depends on it, on every platform.
TEST(TerrainMap, RoughHeightsArePinned) {
  TerrainFeature rough = Rough(0, 1, 0.05, 0.1);
  rough.y_range = Eigen::Vector2d(0, 1);
  const TerrainMap map({rough}, 1);
  EXPECT_EQ(map.Height(0.05, 0.05), 0.005706431627786235);
  EXPECT_EQ(map.Height(0.15, 0.05), 0.01840139445895873);
}

TEST(TerrainMap, RoughDiffersBetweenFeaturesOfOneScenario) {
  const TerrainMap map({Rough(0, 1, 0.05, 0.1), Rough(1, 2, 0.05, 0.1)}, 1);
  int same = 0;
  for (double x = 0.05; x < 1; x += 0.1) same += map.Height(x, 0.05) == map.Height(x + 1, 0.05);
  EXPECT_EQ(same, 0);
}

TEST(TerrainMap, RoughRespectsItsYRange) {
  TerrainFeature rough = Rough(0, 2, 0.05, 0.1);
  rough.y_range = Eigen::Vector2d(-0.5, 0.5);
  const TerrainMap map({rough}, 3);
  EXPECT_NE(map.Height(1.05, -0.45), 0);
  EXPECT_EQ(map.Height(1.05, -0.51), 0);
  EXPECT_EQ(map.Height(1.05, 0.5), 0);
  // Without a y range it is rough across the width.
  const TerrainMap wide({Rough(0, 2, 0.05, 0.1)}, 3);
  EXPECT_NE(wide.Height(1.05, kRoughHalfWidth - 0.05), 0);
  EXPECT_NE(wide.Height(1.05, -kRoughHalfWidth + 0.05), 0);
}

TEST(TerrainMap, SoftPatchIsLevelAtRestAndLowersTheRigidGround) {
  const TerrainMap map({Step(0.5, 0.1), Soft(1, 2, -0.5, 0.5, 0.03)}, 1);
  EXPECT_NEAR(map.Height(1.5, 0), 0.1, kEps);
  EXPECT_NEAR(map.RigidHeight(1.5, 0), 0.1 - 0.03 - kSoftPlatformThickness, kEps);
  EXPECT_NEAR(map.RigidHeight(2.0, 0), 0.1, kEps);  // outside the patch
  EXPECT_NEAR(map.RigidHeight(1.5, 0.6), 0.1, kEps);
  ASSERT_EQ(map.soft_patches().size(), 1u);
  const TerrainMap::SoftPatch& patch = map.soft_patches()[0];
  EXPECT_EQ(patch.center, Eigen::Vector2d(1.5, 0));
  EXPECT_EQ(patch.size, Eigen::Vector2d(1, 1));
  EXPECT_EQ(patch.sink, 0.03);
  EXPECT_NEAR(patch.surface_height, 0.1, kEps);
}

// A bog: the rectangle cut into square tiles edge to edge, each a platform of its own (the last
// row and column cut to the rectangle); the rigid ground lies sink below all of it, the lines
// between tiles included.
TEST(TerrainMap, SoftPatchOfTilesIsCutIntoSquaresThatCoverIt) {
  TerrainFeature bog = Soft(1, 2, -0.5, 0.5, 0.08);
  bog.tile = 0.3;
  const TerrainMap map({Step(0.5, 0.1), bog}, 1);
  const auto& tiles = map.soft_patches();
  ASSERT_EQ(tiles.size(), 16u);  // 0.3, 0.3, 0.3 and 0.1 each way
  double area = 0.0;
  for (const TerrainMap::SoftPatch& tile : tiles) {
    EXPECT_LE(tile.size.x(), 0.3 + kEps);
    EXPECT_LE(tile.size.y(), 0.3 + kEps);
    EXPECT_GE(tile.center.x() - tile.size.x() / 2, 1 - kEps);
    EXPECT_LE(tile.center.x() + tile.size.x() / 2, 2 + kEps);
    EXPECT_GE(tile.center.y() - tile.size.y() / 2, -0.5 - kEps);
    EXPECT_LE(tile.center.y() + tile.size.y() / 2, 0.5 + kEps);
    EXPECT_EQ(tile.sink, 0.08);
    EXPECT_NEAR(tile.surface_height, 0.1, kEps);
    area += tile.size.prod();
  }
  EXPECT_NEAR(area, 1.0, 1e-9);  // edge to edge, no overlap (with the bounds above)
  EXPECT_NEAR(tiles.back().size.x(), 0.1, kEps);  // the corner tile, cut both ways
  EXPECT_NEAR(tiles.back().size.y(), 0.1, kEps);
  EXPECT_NEAR(map.RigidHeight(1.3, 0.1), 0.1 - 0.08 - kSoftPlatformThickness, kEps);  // a line
  EXPECT_NEAR(map.RigidHeight(1.45, 0.05), 0.1 - 0.08 - kSoftPlatformThickness, kEps);

  bog.tile = 0.01;  // 100 x 100
  EXPECT_THROW(TerrainMap({bog}, 1), std::invalid_argument);
}

TEST(TerrainMap, RejectsFeaturesWithoutAFiniteGrid) {
  EXPECT_THROW(TerrainMap({Rough(0, 1, 0.05, 0)}, 1), std::invalid_argument);
  EXPECT_THROW(TerrainMap({Rough(0, 1e4, 0.05, 0.001)}, 1), std::invalid_argument);
  EXPECT_THROW(TerrainMap({Stairs(0, 3, 0.1, 0)}, 1), std::invalid_argument);
}

TEST(TerrainMap, ExtentHoldsStartGoalAndFeaturesWidenedByTheMargin) {
  TerrainFeature rough = Rough(-2, -1, 0.01, 0.1);
  rough.y_range = Eigen::Vector2d(-3, -2.5);
  const TerrainMap map({Stairs(1, 4, 0.1, 0.5), Soft(0, 1, 1, 2, 0.01), rough}, 1);
  const TerrainMap::Bounds b = map.Extent(0, 0, 6.0, std::nullopt, 0.5);
  EXPECT_NEAR(b.x_min, -2 - 0.5, kEps);  // rough
  EXPECT_NEAR(b.x_max, 6 + 0.5, kEps);   // goal, beyond the stairs' end at 3
  EXPECT_NEAR(b.y_min, -3 - 0.5, kEps);  // rough
  EXPECT_NEAR(b.y_max, 2 + 0.5, kEps);   // soft
  EXPECT_NEAR(map.Extent(0, 0, std::nullopt, 1.0, 0.5).x_max, 3.5, kEps);  // stairs' end

  const TerrainMap::Bounds flat = TerrainMap({Step(1, 0.1)}, 1).Extent(-1, 2, {}, {}, 0.5);
  EXPECT_NEAR(flat.x_min, -1.5, kEps);
  EXPECT_NEAR(flat.x_max, 1.5, kEps);  // the step's edge
  EXPECT_NEAR(flat.y_min, 1.5, kEps);  // a step spans all y: start +- margin
  EXPECT_NEAR(flat.y_max, 2.5, kEps);
}

TEST(TerrainMap, MinAndMaxHeightAreExactEvenForNarrowFeatures) {
  TerrainFeature wall = Feature(Type::kWall);
  wall.x = 1.013;
  wall.height = 0.4;
  TerrainFeature hole = Rect(Type::kHole, 2.001, 2.002, 0.3, 0.301);
  hole.depth = 0.2;
  const TerrainMap map({Slope(0, 1, 0.1), wall, hole, Soft(3, 3.5, 0, 1, 0.3)}, 1);
  const double top = std::tan(0.1);
  EXPECT_NEAR(map.MaxHeight({-1, 4, -1, 1}), top + 0.4, kEps);    // the wall on the slope's top
  EXPECT_NEAR(map.MinHeight({-1, 2.5, -1, 1}), top - 0.2, kEps);  // the hole, 1 mm wide
  // MinHeight is of the rigid ground, under the soft patch's platform.
  EXPECT_NEAR(map.MinHeight({-1, 4, -1, 1}), top - 0.3 - kSoftPlatformThickness, kEps);
  EXPECT_NEAR(map.MinHeight({-1, 0.5, -1, 1}), 0, kEps);
  EXPECT_NEAR(map.MaxHeight({-1, 0.5, -1, 1}), 0.5 * top, kEps);  // a slope's top is at its end

  // A supremum: the slope's top, right before a ditch starting where the slope ends.
  TerrainFeature ditch = Feature(Type::kDitch);
  ditch.x = 1;
  ditch.width = 0.5;
  ditch.depth = 0.5;
  EXPECT_NEAR(TerrainMap({Slope(0, 1, 0.1), ditch}, 1).MaxHeight({-1, 1.2, -1, 1}), top, kEps);
}

TEST(TerrainMap, MinAndMaxHeightCoverRoughAndCliff) {
  TerrainFeature cliff = Feature(Type::kCliff);
  cliff.x = 2;
  const TerrainMap map({Rough(0, 1, 0.05, 0.1), cliff}, 5);
  double lo = 0, hi = 0;
  for (double x = 0.05; x < 1; x += 0.1) {
    for (double y = -0.95; y < 1; y += 0.1) {
      lo = std::min(lo, map.Height(x, y));
      hi = std::max(hi, map.Height(x, y));
    }
  }
  EXPECT_EQ(map.MinHeight({-1, 1.5, -0.99, 0.99}), lo);
  EXPECT_EQ(map.MaxHeight({-1, 1.5, -0.99, 0.99}), hi);
  EXPECT_EQ(map.MinHeight({-1, 2, -0.99, 0.99}), -kCliffDepth);  // the closed edge x = 2 counts
}

TEST(TerrainMap, SampleIsRowMajorWithRowsAlongYAndColumnsAlongX) {
  TerrainFeature box = Rect(Type::kBox, 0.5, 0.7, 0.1, 0.2);
  box.height = 0.2;
  const TerrainMap map({box, Soft(0, 0.2, 0.8, 1, 0.05)}, 1);
  const TerrainMap::Bounds b{0, 1, 0, 2};
  std::vector<float> heights;
  int rows = 0, cols = 0;
  map.Sample(b, 0.03, heights, rows, cols);
  ASSERT_EQ(heights.size(), static_cast<std::size_t>(rows * cols));
  const double dx = (b.x_max - b.x_min) / (cols - 1), dy = (b.y_max - b.y_min) / (rows - 1);
  EXPECT_LE(dx, 0.03 + kEps);
  EXPECT_LE(dy, 0.03 + kEps);
  EXPECT_EQ(cols, 35);  // ceil(1 / 0.03) + 1: no finer than needed
  EXPECT_EQ(rows, 68);  // ceil(2 / 0.03) + 1
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const float expected = static_cast<float>(map.RigidHeight(c * dx, r * dy));
      ASSERT_EQ(heights[r * cols + c], expected) << "row " << r << " col " << c;
    }
  }
  const int c = static_cast<int>(0.6 / dx), r = static_cast<int>(0.15 / dy);
  EXPECT_FLOAT_EQ(heights[r * cols + c], 0.2);  // in the box: x in [0.5, 0.7), y in [0.1, 0.2)
  EXPECT_FLOAT_EQ(heights[c * cols + r], 0);    // transposed: outside
  EXPECT_FLOAT_EQ(heights[static_cast<int>(0.9 / dy) * cols + 1], -0.05 - kSoftPlatformThickness);
  EXPECT_EQ(heights.back(), 0);  // the corner (x_max, y_max)
}

}  // namespace
}  // namespace terrapod::sim
