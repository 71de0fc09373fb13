#include "sim/tick_log.h"

#include <cerrno>
#include <cmath>
#include <cstring>

#include "sim/run_metrics.h"
#include "terrapod/io/input_error.h"
#include "terrapod/terrain/foot_support.h"
#include "terrapod/terrain/terrain_state.h"

namespace terrapod::sim {
namespace {

const char* SupportName(Support support) {
  switch (support) {
    case Support::kLoaded:
      return "loaded";
    case Support::kUnloaded:
      return "unloaded";
    case Support::kUnknown:
      break;
  }
  return "unknown";
}

const char* ModeName(LegTerrainMode mode) {
  switch (mode) {
    case LegTerrainMode::kSupport:
      return "support";
    case LegTerrainMode::kDescend:
      return "descend";
    case LegTerrainMode::kSearch:
      return "search";
    case LegTerrainMode::kFailed:
      return "failed";
    case LegTerrainMode::kShift:
      break;
  }
  return "shift";
}

// what the terrain level holds of the leg's last foothold: on trial, watched for sinking, or
// failed and owed a lift back onto the foothold its step left
const char* FootholdName(const LegTerrainState& leg) {
  if (leg.awaits_lift_back) return "lift_back";
  if (leg.on_trial) return "trial";
  if (leg.watched) return "watched";
  return "-";
}

}  // namespace

TickLog::TickLog(const std::string& path, const RobotModel& robot)
    : path_(path), out_(path), leg_count_(robot.leg_count) {
  if (!out_) throw InputError(path + ": cannot write the log: " + std::strerror(errno));
  out_ << "time,x,y,z,yaw,pitch,roll";
  for (int i = 1; i <= robot.leg_count; ++i) {
    const std::string l = "leg" + std::to_string(i) + "_";
    out_ << "," << l << "phase," << l << "contact," << l << "target_x," << l << "target_y," << l
         << "target_z";
    for (int j = 0; j < kMaxJointsPerLeg; ++j) out_ << "," << l << "q" << j;
    for (int j = 0; j < kMaxJointsPerLeg; ++j) out_ << "," << l << "load" << j;
    out_ << "," << l << "support," << l << "foot_x," << l << "foot_y," << l << "foot_z";
    out_ << "," << l << "mode," << l << "search," << l << "foothold," << l << "link_contact";
  }
  // the terrain level's body positioning, one bias per mechanism and degree of freedom
  for (const char* mechanism : {"slope", "obstacle", "extreme"}) {
    for (const char* dof : {"x", "y", "z", "yaw", "pitch", "roll"}) {
      out_ << "," << mechanism << "_bias_" << dof;
    }
  }
  // the driving: the command given, the one the movement level executed, the driving module's
  // mode, and the whiskers it reads
  out_ << ",command_speed,command_turn,driven_speed,driven_turn,drive_mode,whisker_left,"
          "whisker_right";
  // the token shared by each pair of ring neighbours, named after the two legs
  for (int k = 0; k < robot.leg_count; ++k) {
    out_ << ",token_" << robot.neighbour_ring[k] + 1 << "_"
         << robot.neighbour_ring[(k + 1) % robot.leg_count] + 1;
  }
  out_ << "\n";
  out_.precision(6);
}

void TickLog::Write(const TickView& tick) {
  const mjData* d = tick.world.data();
  const mjtNum* p = d->xpos + 3 * tick.world.torso_body();
  const mjtNum* R = d->xmat + 9 * tick.world.torso_body();
  out_ << tick.t << "," << p[0] << "," << p[1] << "," << p[2] << "," << std::atan2(R[3], R[0])
       << "," << std::asin(-R[6]) << "," << std::atan2(R[7], R[8]);
  const std::array<bool, kMaxLegs>& on = tick.feet_down;
  const std::array<bool, kMaxLegs> links = LinksOnGround(tick.world);
  for (int i = 0; i < leg_count_; ++i) {
    const Vec3& target = tick.state.command.feet.p_BF[i];
    out_ << "," << ToString(tick.state.phase[i]) << "," << (on[i] ? 1 : 0) << "," << target.x()
         << "," << target.y() << "," << target.z();
    const int joints = tick.world.robot().legs[i].joint_count;
    for (int j = 0; j < kMaxJointsPerLeg; ++j) {
      out_ << ",";
      if (j < joints) out_ << d->qpos[tick.world.leg(i).qpos[j]];
    }
    for (int j = 0; j < kMaxJointsPerLeg; ++j) {
      out_ << ",";
      if (j < joints) out_ << d->actuator_force[tick.world.leg(i).actuator[j]];
    }
    // what the controller believes of the foot, next to where it really is
    const mjtNum* foot = d->site_xpos + 3 * tick.world.leg(i).foot_site;
    const LegTerrainState& leg = tick.state.terrain.legs[i];
    out_ << "," << SupportName(leg.support) << "," << foot[0] << "," << foot[1] << "," << foot[2];
    // the terrain level's own state of the leg, and whether it rests on a link (ground truth)
    out_ << "," << ModeName(leg.mode) << "," << (leg.searching ? leg.search_index : 0) << ","
         << FootholdName(leg) << "," << (links[i] ? 1 : 0);
  }
  const TerrainState& terrain = tick.state.terrain;
  for (const Vec6* bias : {&terrain.slope_bias, &terrain.obstacle_bias, &terrain.extreme_bias}) {
    for (int k = 0; k < kDofCount; ++k) out_ << "," << (*bias)[k];
  }
  const SensorFrame& frame = tick.frame;
  out_ << "," << tick.command.speed << "," << tick.command.turn << "," << tick.state.driven.speed
       << "," << tick.state.driven.turn << "," << ToString(tick.state.drive.mode) << ","
       << (frame.whisker[0] ? 1 : 0) << "," << (frame.whisker[1] ? 1 : 0);
  for (int k = 0; k < leg_count_; ++k) out_ << "," << tick.state.movement.ring.Holder(k) + 1;
  out_ << "\n";
  if (!out_) throw InputError(path_ + ": cannot write the log: " + std::strerror(errno));
}

}  // namespace terrapod::sim
