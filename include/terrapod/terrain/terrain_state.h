// What the terrain level remembers from tick to tick, per leg and for the body biases. Part of
// ControllerState: plain values, copyable and loggable.
#pragma once

#include <array>

#include "terrapod/model/robot_model.h"
#include "terrapod/posture/rigid_transform.h"
#include "terrapod/terrain/foot_support.h"

namespace terrapod {

enum class LegTerrainMode {
  kSupport,  // on the ground (or not known to be off it): moved by the balances only
  kDescend,  // unsupported: lowered by ground accommodation
  kSearch,   // at its lowest without support: moving to the next exploratory position
  kFailed,   // the foothold search found no ground: held, reported to the levels above
};

struct LegTerrainState {
  LegTerrainMode mode = LegTerrainMode::kSupport;
  Support support = Support::kUnknown;  // the last reading
  int search_index = 0;                 // exploratory positions tried in this search
  bool searching = false;               // a descent that is part of a foothold search
  Vec3 search_origin = Vec3::Zero();    // body frame: where the foot hung when the search began
  Vec3 search_target = Vec3::Zero();    // body frame: the position being moved to
  int foothold_failures = 0;            // searches that found no ground, since the start
};

struct TerrainState {
  std::array<LegTerrainState, kMaxLegs> legs{};
  Vec6 slope_bias = Vec6::Zero();
  Vec6 obstacle_bias = Vec6::Zero();
  Vec6 extreme_bias = Vec6::Zero();
  double since_body_contact = 1e9;  // s since a body contact sensor last fired
};

}  // namespace terrapod
