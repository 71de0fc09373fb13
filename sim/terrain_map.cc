#include "sim/terrain_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace terrapod::sim {
namespace {

using Type = TerrainFeature::Type;

// SplitMix64's finaliser: a well-spread 64-bit mix.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

bool InRect(const Eigen::Vector2d& center, const Eigen::Vector2d& size, double x, double y) {
  const Eigen::Vector2d lo = center - size / 2, hi = center + size / 2;
  return x >= lo.x() && x < hi.x() && y >= lo.y() && y < hi.y();
}

void Fail(const TerrainFeature& f, const std::string& what) {
  throw std::invalid_argument("terrain feature on line " + std::to_string(f.line) + ": " + what);
}

// One piece of a line cut at sorted breakpoints: a breakpoint itself (lo == hi) or the open
// interval between two. `at` lies inside it.
struct Piece {
  double at, lo, hi;
};

std::vector<Piece> Pieces(std::vector<double>& cuts, double min, double max) {
  std::erase_if(cuts, [&](double v) { return !(v > min && v < max); });
  cuts.push_back(min);
  cuts.push_back(max);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    pieces.push_back({cuts[i], cuts[i], cuts[i]});
    if (i + 1 < cuts.size()) pieces.push_back({(cuts[i] + cuts[i + 1]) / 2, cuts[i], cuts[i + 1]});
  }
  return pieces;
}

}  // namespace

TerrainMap::TerrainMap(const std::vector<TerrainFeature>& features, std::uint64_t seed)
    : features_(features) {
  for (std::size_t index = 0; index < features.size(); ++index) {
    const TerrainFeature& f = features[index];
    if (f.type == Type::kStairs && !(f.run > 0)) Fail(f, "run must be > 0");
    if (f.type == Type::kCliff) cliff_x_ = std::min(f.x, cliff_x_.value_or(f.x));
    if (f.type != Type::kRough) continue;
    if (!(f.cell > 0)) Fail(f, "cell must be > 0");
    const Eigen::Vector2d y = RoughYRange(f);
    RoughCells r{f.x_range.x(), f.x_range.y(), y.x(), y.y(), f.cell, 0, 0, {}};
    const Eigen::Vector2d grid = RoughCellGrid(f);
    if (grid.prod() > kMaxRoughCells) Fail(f, "more than 10^7 cells");
    r.nx = static_cast<int>(grid.x());
    r.ny = static_cast<int>(grid.y());
    std::mt19937_64 rng(Mix(seed ^ Mix(index)));
    r.heights.resize(static_cast<std::size_t>(r.nx) * r.ny);
    for (double& h : r.heights) h = f.amplitude * (2 * ((rng() >> 11) * 0x1.0p-53) - 1);
    rough_.push_back(std::move(r));
  }
  for (const TerrainFeature& f : features) {
    if (f.type != Type::kSoft) continue;
    const double surface = Height(f.center.x(), f.center.y());
    if (!(f.tile > 0)) {
      soft_patches_.push_back({f.center, f.size, f.sink, surface});
      continue;
    }
    // edge to edge (the platforms do not collide with one another), the last row and column cut
    // to the rectangle
    const Eigen::Vector2d grid = SoftTileGrid(f);
    if (grid.prod() > kMaxSoftTiles) {
      Fail(f, "more than " + std::to_string(kMaxSoftTiles) + " tiles");
    }
    const Eigen::Vector2d corner = f.center - f.size / 2;
    for (int i = 0; i < grid.x(); ++i) {
      for (int j = 0; j < grid.y(); ++j) {
        const Eigen::Vector2d lo = corner + f.tile * Eigen::Vector2d(i, j);
        const Eigen::Vector2d hi =
            (lo + Eigen::Vector2d::Constant(f.tile)).cwiseMin(corner + f.size);
        soft_patches_.push_back({(lo + hi) / 2, hi - lo, f.sink, surface});
      }
    }
  }
}

double TerrainMap::Slopes(double x) const {
  double z = 0.0;
  for (const TerrainFeature& f : features_) {
    if (f.type == Type::kSlope) z += std::max(0.0, std::min(x - f.x, f.length)) * std::tan(f.angle);
  }
  return z;
}

double TerrainMap::Surface(double x, double y) const {
  double z = Slopes(x);
  auto rough = rough_.begin();
  for (const TerrainFeature& f : features_) {
    switch (f.type) {
      case Type::kStep:
        if (x >= f.x) z += f.height;
        break;
      case Type::kBox:
        if (InRect(f.center, f.size, x, y)) z += f.height;
        break;
      case Type::kHole:
        if (InRect(f.center, f.size, x, y)) z -= f.depth;
        break;
      case Type::kDitch:
        if (x >= f.x && x < f.x + f.width) z -= f.depth;
        break;
      case Type::kWall:
        if (x >= f.x && x < f.x + kWallThickness) z += f.height;
        break;
      case Type::kStairs:
        if (x >= f.x) z += f.rise * std::min<double>(f.count, std::floor((x - f.x) / f.run) + 1);
        break;
      case Type::kRough: {
        const RoughCells& r = *rough++;
        if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) break;
        const int i = std::clamp(static_cast<int>((x - r.x0) / r.cell), 0, r.nx - 1);
        const int j = std::clamp(static_cast<int>((y - r.y0) / r.cell), 0, r.ny - 1);
        z += r.heights[static_cast<std::size_t>(j) * r.nx + i];
        break;
      }
      case Type::kFlat:
      case Type::kCliff:
      case Type::kSlope:
      case Type::kSoft:
        break;
    }
  }
  return z;
}

double TerrainMap::Height(double x, double y) const {
  return BeyondCliff(x) ? -kCliffDepth : Surface(x, y);
}

double TerrainMap::RigidHeight(double x, double y) const {
  if (BeyondCliff(x)) return -kCliffDepth;
  double pit = 0.0;
  for (const TerrainFeature& f : features_) {
    if (f.type == Type::kSoft && InRect(f.center, f.size, x, y)) {
      pit = std::max(pit, f.sink + kSoftPlatformThickness);
    }
  }
  return Surface(x, y) - pit;
}

void TerrainMap::Edges(std::vector<double>& xs, std::vector<double>& ys) const {
  for (const TerrainFeature& f : features_) {
    switch (f.type) {
      case Type::kBox:
      case Type::kHole:
      case Type::kSoft:
        xs.insert(xs.end(), {f.center.x() - f.size.x() / 2, f.center.x() + f.size.x() / 2});
        ys.insert(ys.end(), {f.center.y() - f.size.y() / 2, f.center.y() + f.size.y() / 2});
        break;
      case Type::kRough:
        xs.insert(xs.end(), {f.x_range.x(), f.x_range.y()});
        if (f.y_range) ys.insert(ys.end(), {f.y_range->x(), f.y_range->y()});
        break;
      case Type::kStep:
      case Type::kCliff:
        xs.push_back(f.x);
        break;
      case Type::kDitch:
        xs.insert(xs.end(), {f.x, f.x + f.width});
        break;
      case Type::kWall:
        xs.insert(xs.end(), {f.x, f.x + kWallThickness});
        break;
      case Type::kSlope:
        xs.insert(xs.end(), {f.x, f.x + f.length});
        break;
      case Type::kStairs:
        for (int k = 0; k <= f.count; ++k) xs.push_back(f.x + k * f.run);
        break;
      case Type::kFlat:
        break;
    }
  }
}

TerrainMap::Bounds TerrainMap::Extent(double start_x, double start_y, std::optional<double> goal_x,
                                      std::optional<double> goal_y, double margin) const {
  std::vector<double> xs = {start_x}, ys = {start_y};
  if (goal_x) xs.push_back(*goal_x);
  if (goal_y) ys.push_back(*goal_y);
  Edges(xs, ys);
  const auto [x_min, x_max] = std::minmax_element(xs.begin(), xs.end());
  const auto [y_min, y_max] = std::minmax_element(ys.begin(), ys.end());
  return {*x_min - margin, *x_max + margin, *y_min - margin, *y_max + margin};
}

// Cut b at every edge of every feature and rough cell: on each piece of the cut, every feature but
// the slopes is constant, and the slopes are linear in x, so the extremes are at the pieces' ends.
double TerrainMap::Extreme(const Bounds& b, bool max) const {
  std::vector<double> xs, ys;
  Edges(xs, ys);
  for (const RoughCells& r : rough_) {
    for (int i = 0; i < r.nx; ++i) xs.push_back(r.x0 + i * r.cell);
    for (int j = 0; j <= r.ny; ++j) ys.push_back(std::min(r.y0 + j * r.cell, r.y1));
  }
  double best =
      max ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  auto consider = [&](double z) { best = max ? std::max(best, z) : std::min(best, z); };
  const std::vector<Piece> px = Pieces(xs, b.x_min, b.x_max), py = Pieces(ys, b.y_min, b.y_max);
  for (const Piece& p : px) {
    if (BeyondCliff(p.at)) {
      consider(-kCliffDepth);
      continue;
    }
    const double slopes_lo = Slopes(p.lo), slopes_hi = Slopes(p.hi), slopes_at = Slopes(p.at);
    for (const Piece& q : py) {
      const double flat = (max ? Height(p.at, q.at) : RigidHeight(p.at, q.at)) - slopes_at;
      consider(flat + slopes_lo);
      consider(flat + slopes_hi);
    }
  }
  return best;
}

double TerrainMap::MinHeight(const Bounds& b) const { return Extreme(b, false); }
double TerrainMap::MaxHeight(const Bounds& b) const { return Extreme(b, true); }

void TerrainMap::Sample(const Bounds& b, double resolution, std::vector<float>& heights, int& rows,
                        int& cols) const {
  if (!(resolution > 0)) throw std::invalid_argument("terrain resolution must be > 0");
  cols = std::max(2, static_cast<int>(std::ceil((b.x_max - b.x_min) / resolution)) + 1);
  rows = std::max(2, static_cast<int>(std::ceil((b.y_max - b.y_min) / resolution)) + 1);
  const double dx = (b.x_max - b.x_min) / (cols - 1), dy = (b.y_max - b.y_min) / (rows - 1);
  heights.resize(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      heights[static_cast<std::size_t>(r) * cols + c] =
          static_cast<float>(RigidHeight(b.x_min + c * dx, b.y_min + r * dy));
    }
  }
}

}  // namespace terrapod::sim
