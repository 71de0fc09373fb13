// The simulated world of one scenario: the MuJoCo model and data built from the robot file and
// the terrain, with the indices of every part the sensors, servos and metrics use. The only
// owner of mjModel and mjData.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/mjcf_builder.h"
#include "sim/terrain_map.h"
#include "terrapod/io/scenario.h"
#include "terrapod/model/robot_model.h"

namespace terrapod::sim {

// MuJoCo refused the generated model, or the simulation became unstable.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Indices into mjModel for one leg.
struct LegIndices {
  std::array<int, kMaxJointsPerLeg> qpos{};      // joint angle addresses in qpos
  std::array<int, kMaxJointsPerLeg> dof{};       // joint velocity addresses in qvel
  std::array<int, kMaxJointsPerLeg> actuator{};  // position servo ids
  std::array<int, kMaxJointsPerLeg> geom{};      // link capsule ids
  int foot_site = -1;
  int touch_adr = -1;  // address in sensordata of the foot's touch sensor
};

class World {
 public:
  World(const RobotModel& robot, const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One physics step; throws SimError if MuJoCo reports the state diverged.
  void Step();

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  const RobotModel& robot() const { return robot_; }
  const TerrainMap& terrain() const { return terrain_; }
  const HfieldLayout& hfield() const { return hfield_; }
  const Release& release() const { return release_; }
  const std::string& mjcf() const { return mjcf_; }

  const LegIndices& leg(int i) const { return legs_[i]; }
  int torso_body() const { return torso_body_; }
  int torso_geom() const { return torso_geom_; }
  // sensordata address of a named sensor, or -1 if the robot has none
  int SensorAdr(const char* name) const;

 private:
  void FillHeightField();

  RobotModel robot_;
  TerrainMap terrain_;
  HfieldLayout hfield_;
  Release release_;
  std::string mjcf_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::array<LegIndices, kMaxLegs> legs_{};
  int torso_body_ = -1;
  int torso_geom_ = -1;
};

}  // namespace terrapod::sim
