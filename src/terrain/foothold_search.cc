#include "terrapod/terrain/foothold_search.h"

#include <algorithm>
#include <cmath>

#include "terrapod/terrain/leg_motion.h"

namespace terrapod {

Vec3 SearchOffset(const LegModel& leg, const TerrainConfig& config, int k) noexcept {
  // outward is the leg's mount direction, horizontal in the body frame
  const Vec3 outward(leg.cos_mount_yaw, leg.sin_mount_yaw, 0.0);
  const int pattern = leg.joint_count == 3 ? 3 : 2;  // 2-joint feet move in x only
  const double reach = config.search_step * ((k - 1) / pattern + 1);
  switch ((k - 1) % pattern) {
    case 0:
      return Vec3(reach, 0, 0);
    case 1:
      return Vec3(-reach, 0, 0);
    default:
      return reach * outward;
  }
}

void BeginSearch(const LegModel& leg, const TerrainConfig& config, LegTerrainState& state,
                 const Vec3& p_BF) noexcept {
  state.search_origin = p_BF;
  state.search_index = 0;
  ++state.searches;
  NextSearchPosition(leg, config, state);
}

void NextSearchPosition(const LegModel& leg, const TerrainConfig& config,
                        LegTerrainState& state) noexcept {
  if (state.search_index >= config.search_positions) {
    state.mode = LegTerrainMode::kFailed;
    state.searching = false;
    ++state.foothold_failures;
    return;
  }
  ++state.search_index;
  state.search_target = state.search_origin + SearchOffset(leg, config, state.search_index);
  state.search_target.z() = state.search_origin.z() + config.search_lift;
  state.mode = LegTerrainMode::kSearch;
  state.searching = true;
}

void MoveToSearchPosition(const LegModel& leg, const JointAngleLevers& levers,
                          const TerrainConfig& config, double dt, const Vec3& measured,
                          LegTerrainState& state, JointAngles& q, Vec3& p_BF) noexcept {
  // first up to the travel height, then across, so the foot does not drag into a wall
  Vec3 to_target = state.search_target - p_BF;
  if (to_target.z() > 1e-4) to_target.head<2>().setZero();
  // the command back over where the foot really is: a foot held pressed against a wall (the
  // face below a cliff's edge, a step's riser) would hang there by friction and read as loaded
  const auto relieve = [&] {
    for (int k = 0; k < 4; ++k) {  // a 2-joint leg's yaw turns a bounded angle per move
      const Vec3 back(measured.x() - p_BF.x(), measured.y() - p_BF.y(), 0.0);
      if (back.norm() < 1e-3) break;
      MoveFoot(leg, levers, back, q, p_BF);
    }
  };
  // along the exploratory offset: the one horizontal direction a 2-joint leg's foot moves in
  const Vec3 offset(state.search_target.x() - state.search_origin.x(),
                    state.search_target.y() - state.search_origin.y(), 0.0);
  if (offset.norm() > 1e-6 && offset.normalized().dot(p_BF - measured) > config.search_lag) {
    // something is in the way of the foot: this position is inside it, try the next one
    relieve();
    NextSearchPosition(leg, config, state);
    return;
  }
  const double step = config.search_speed * dt;
  const double distance = to_target.norm();
  const Vec3 wanted = distance > step ? to_target * (step / distance) : to_target;
  const Vec3 moved = MoveFoot(leg, levers, wanted, q, p_BF);
  // there, or as close as the leg gets: descend from here
  const bool arrived = (state.search_target - p_BF).norm() < 1e-3;
  const bool blocked = wanted.norm() > 1e-6 && moved.norm() < 0.2 * wanted.norm();
  if (arrived || blocked) {
    relieve();
    state.mode = LegTerrainMode::kDescend;
  }
}

}  // namespace terrapod
