#include "terrapod/io/scenario.h"

namespace terrapod {

const char* ToString(TerrainFeature::Type type) {
  switch (type) {
    case TerrainFeature::Type::kFlat:
      return "flat";
    case TerrainFeature::Type::kStep:
      return "step";
    case TerrainFeature::Type::kBox:
      return "box";
    case TerrainFeature::Type::kHole:
      return "hole";
    case TerrainFeature::Type::kDitch:
      return "ditch";
    case TerrainFeature::Type::kWall:
      return "wall";
    case TerrainFeature::Type::kCliff:
      return "cliff";
    case TerrainFeature::Type::kSlope:
      return "slope";
    case TerrainFeature::Type::kRough:
      return "rough";
    case TerrainFeature::Type::kStairs:
      return "stairs";
    case TerrainFeature::Type::kSoft:
      return "soft";
  }
  return "unknown";
}

const char* ToString(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kTerrapod:
      return "terrapod";
    case ControllerKind::kFixedTripod:
      return "fixed-tripod";
  }
  return "unknown";
}

std::optional<ControllerKind> ControllerKindNamed(const std::string& name) {
  for (ControllerKind kind : kControllerKinds) {
    if (name == ToString(kind)) return kind;
  }
  return std::nullopt;
}

}  // namespace terrapod
