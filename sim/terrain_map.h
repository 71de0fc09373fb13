// The terrain of a scenario as pure geometry: the ground height at every point of the plane.
//
// Reads the scenario's terrain features (terrapod/io/scenario.h) and its seed; writes nothing but
// its own answers. The simulator samples RigidHeight into a MuJoCo height field (Sample) and puts
// a sprung platform on each soft patch (soft_patches). World frame W: x forward, y left, z up;
// metres throughout. Flat ground is z = 0 and the features' heights add up where they overlap.
//
// Every rectangle and x interval is half-open, [lo, hi): a point on a lower edge is inside, one on
// an upper edge is outside, so adjacent features tile without counting an edge twice. Only a cliff
// overrides: beyond it there is no ground, and both heights are -kCliffDepth.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "terrapod/io/scenario.h"

namespace terrapod::sim {

inline constexpr double kWallThickness = 0.05;          // m, extent of a wall in x
inline constexpr double kCliffDepth = 1.0;              // m, the ground beyond a cliff is at -this
inline constexpr double kSoftPlatformThickness = 0.02;  // m, the sprung platform of a soft patch

class TerrainMap {
 public:
  struct SoftPatch {
    Eigen::Vector2d center, size;  // m, the rectangle center +- size / 2
    double sink;                   // m, how far the platform can sink under load
    double surface_height;         // m, Height at the centre: the top of the platform at rest
  };

  struct Bounds {
    double x_min, x_max, y_min, y_max;  // m
  };

  // Rough cells are drawn here, once: a std::mt19937_64 per rough feature, seeded with a mix of
  // `seed` and the feature's index in `features`, one draw per cell, rows (y) from the lowest,
  // each row from the lowest x; draw d gives u = (d >> 11) * 2^-53 in [0, 1) and the height
  // amplitude * (2u - 1). Throws std::invalid_argument (with the feature's line) for a rough
  // feature with cell <= 0 or over 10^7 cells, or stairs with run <= 0.
  TerrainMap(const std::vector<TerrainFeature>& features, std::uint64_t seed);

  // The ground surface at rest, m. A soft patch's surface is where the ground would be.
  double Height(double x, double y) const;
  // The rigid ground under everything, m: Height, except inside a soft patch, where it is
  // Height - (sink + kSoftPlatformThickness) (the deepest, where soft patches overlap).
  double RigidHeight(double x, double y) const;

  const std::vector<SoftPatch>& soft_patches() const { return soft_patches_; }

  // A rectangle holding the start, the goal (if any) and every bounded extent of the features
  // (rectangles, rough ranges, and the x extents of the features that span all y), widened by
  // `margin` on every side.
  Bounds Extent(double start_x, double start_y, std::optional<double> goal_x,
                std::optional<double> goal_y, double margin) const;

  // Exact bounds over the closed rectangle b, from the features' edges (no sampling, so a wall
  // or a ditch of any width counts): MinHeight is the lowest RigidHeight, MaxHeight the highest
  // Height (a supremum: the top of a slope ending where a ditch begins counts), so [MinHeight,
  // MaxHeight] holds both heights everywhere in b.
  double MinHeight(const Bounds& b) const;
  double MaxHeight(const Bounds& b) const;

  // RigidHeight on a grid over b (corners included) with spacing <= resolution (> 0), in the
  // layout of a MuJoCo hfield: cols along x, rows along y, at least 2 of each; heights[r * cols +
  // c] is at x = x_min + c * dx, y = y_min + r * dy, dx = (x_max - x_min) / (cols - 1) and
  // dy = (y_max - y_min) / (rows - 1).
  void Sample(const Bounds& b, double resolution, std::vector<float>& heights, int& rows,
              int& cols) const;

 private:
  // The random cells of one rough feature: cell (i, j) covers [x0 + i * cell, x0 + (i+1) * cell)
  // x [y0 + j * cell, ...), clipped to [x0, x1) x [y0, y1).
  struct RoughCells {
    double x0, x1, y0, y1, cell;
    int nx, ny;
    std::vector<double> heights;  // heights[j * nx + i]
  };

  // The sum of every feature but the cliff.
  double Surface(double x, double y) const;
  // The part of Surface that is not piecewise constant: the slopes, a function of x alone.
  double Slopes(double x) const;
  bool BeyondCliff(double x) const { return cliff_x_ && x >= *cliff_x_; }
  // Appends the x edges of every feature and the y edges of the bounded ones, not the cells.
  void Edges(std::vector<double>& xs, std::vector<double>& ys) const;
  double Extreme(const Bounds& b, bool max) const;

  std::vector<TerrainFeature> features_;
  std::vector<RoughCells> rough_;  // one per rough feature, in order
  std::vector<SoftPatch> soft_patches_;
  std::optional<double> cliff_x_;  // the nearest cliff
};

}  // namespace terrapod::sim
