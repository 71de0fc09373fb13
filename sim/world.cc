#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <vector>

namespace terrapod::sim {
namespace {

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimError("the generated model has no " + name);
  return id;
}

// MuJoCo warnings go nowhere by default: make them errors of this world instead
thread_local std::string g_last_warning;
void KeepWarning(const char* message) { g_last_warning = message; }

}  // namespace

World::World(const RobotModel& robot, const Scenario& scenario)
    : robot_(robot), terrain_(scenario.terrain, scenario.seed) {
  hfield_ = PlanHfield(scenario, terrain_);
  release_ = PlanRelease(robot_, scenario, terrain_, hfield_);
  mjcf_ = BuildMjcf(robot_, scenario, terrain_, hfield_, release_);

  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "terrapod.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(mjcf_.size())) != 0) {
    throw SimError("cannot hold the model in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[index], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  {
    // MuJoCo 2.2 does not document its loader as thread-safe (it keeps global loader state):
    // one model at a time, so that worlds can be built on several threads (terrapod bench)
    static std::mutex parse_mutex;
    const std::lock_guard<std::mutex> lock(parse_mutex);
    model_ = mj_loadXML(file, vfs.get(), error, sizeof error);
    mju_user_warning = KeepWarning;  // the same handler for every world; its text per thread
  }
  mj_deleteVFS(vfs.get());
  if (!model_) throw SimError(std::string("MuJoCo rejected the generated model: ") + error);
  data_ = mj_makeData(model_);

  torso_body_ = Id(model_, mjOBJ_BODY, "torso");
  torso_geom_ = Id(model_, mjOBJ_GEOM, "torso_geom");
  for (int i = 0; i < robot_.leg_count; ++i) {
    const std::string leg = "leg" + std::to_string(i);
    for (int j = 0; j < robot_.legs[i].joint_count; ++j) {
      const int joint = Id(model_, mjOBJ_JOINT, leg + "_joint" + std::to_string(j));
      legs_[i].qpos[j] = model_->jnt_qposadr[joint];
      legs_[i].dof[j] = model_->jnt_dofadr[joint];
      legs_[i].actuator[j] = Id(model_, mjOBJ_ACTUATOR, leg + "_servo" + std::to_string(j));
      legs_[i].geom[j] = Id(model_, mjOBJ_GEOM, leg + "_geom" + std::to_string(j));
      // released in the planned posture, the servos holding it
      data_->qpos[legs_[i].qpos[j]] = release_.q[i][j];
      data_->ctrl[legs_[i].actuator[j]] = release_.q[i][j];
    }
    legs_[i].foot_site = Id(model_, mjOBJ_SITE, leg + "_foot");
    legs_[i].touch_adr = SensorAdr((leg + "_touch").c_str());
  }
  FillHeightField();
  mj_forward(model_, data_);
}

World::~World() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

int World::SensorAdr(const char* name) const {
  const int id = mj_name2id(model_, mjOBJ_SENSOR, name);
  return id < 0 ? -1 : model_->sensor_adr[id];
}

void World::FillHeightField() {
  float* data = model_->hfield_data + model_->hfield_adr[0];
  for (std::size_t k = 0; k < hfield_.heights.size(); ++k) {
    const double z = (hfield_.heights[k] - hfield_.z_base) / hfield_.z_range;
    data[k] = static_cast<float>(std::clamp(z, 0.0, 1.0));  // MuJoCo's elevations are in [0, 1]
  }
}

void World::Step() {
  g_last_warning.clear();
  mj_step(model_, data_);
  if (!g_last_warning.empty()) throw SimError("MuJoCo: " + g_last_warning);
}

}  // namespace terrapod::sim
