#include "sim/sensor_model.h"

#include <cmath>
#include <limits>
#include <string>

namespace terrapod::sim {

SensorModel::SensorModel(const World& world, const Faults& faults, std::uint64_t seed)
    : faults_(faults), rng_(seed ^ 0x5e4503f0a11ce5ULL) {
  for (int k = 0; k < 3; ++k) {
    belly_adr_[k] = world.SensorAdr(("belly" + std::to_string(k) + "_touch").c_str());
  }
  bumper_adr_ = world.SensorAdr("bumper_touch");
  const mjModel* m = world.model();
  whisker_site_[0] = mj_name2id(m, mjOBJ_SITE, "whisker_left");
  whisker_site_[1] = mj_name2id(m, mjOBJ_SITE, "whisker_right");
  for (int k = 0; k < 4; ++k) {
    range_site_[k] = mj_name2id(m, mjOBJ_SITE, ("ir" + std::to_string(k) + "_site").c_str());
  }
}

double SensorModel::Gaussian(double sigma) {
  if (sigma <= 0.0) return 0.0;
  // Box-Muller on raw 53-bit draws: the same numbers with every standard library
  const double u1 = ((rng_() >> 11) + 1) * 0x1.0p-53;  // (0, 1]
  const double u2 = (rng_() >> 11) * 0x1.0p-53;
  return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

bool SensorModel::Chance(double probability) {
  if (probability <= 0.0) return false;
  return (rng_() >> 11) * 0x1.0p-53 < probability;
}

bool SensorModel::Touch(const World& world, int sensor_adr) const {
  return sensor_adr >= 0 && world.data()->sensordata[sensor_adr] > kTouchThreshold;
}

double SensorModel::Ray(const World& world, int site) const {
  if (site < 0) return -1.0;
  const mjData* d = world.data();
  const mjtNum* R = d->site_xmat + 9 * site;
  const mjtNum direction[3] = {R[2], R[5], R[8]};  // the site's z axis
  const mjtByte terrain_only[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  int geom = -1;
  return mj_ray(world.model(), d, d->site_xpos + 3 * site, direction, terrain_only, 1, -1, &geom);
}

SensorFrame SensorModel::Read(const World& world, const ServoModel& servos) {
  const RobotModel& robot = world.robot();
  const SensorSuite& suite = robot.sensors;
  const mjData* d = world.data();
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  frame.has_foot_contacts = suite.foot_contacts;
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegIndices& leg = world.leg(i);
    // a missed detection: the foot switch stays silent and no load reading gets through
    const bool missed = Chance(faults_.missed_contact_rate);
    for (int j = 0; j < robot.legs[i].joint_count; ++j) {
      frame.q[i][j] = d->qpos[leg.qpos[j]] + Gaussian(faults_.angle_noise);
      frame.load[i][j] = d->actuator_force[leg.actuator[j]] + Gaussian(faults_.load_noise);
      const bool still = std::abs(d->qvel[leg.dof[j]]) < kStillSpeed && !servos.Moving(i, j);
      frame.load_valid[i][j] = !missed && (!suite.load_valid_only_when_still || still);
    }
    frame.foot_contact[i] = suite.foot_contacts && !missed && Touch(world, leg.touch_adr);
  }

  const mjtNum* R = d->xmat + 9 * world.torso_body();  // row-major R_WB
  frame.has_pitch = suite.pitch_inclinometer;
  frame.has_roll = suite.roll_inclinometer;
  if (frame.has_pitch) frame.pitch = std::asin(std::clamp(-R[6], -1.0, 1.0));
  if (frame.has_roll) frame.roll = std::atan2(R[7], R[8]);

  frame.has_body_contacts = suite.body_contacts;
  for (int k = 0; k < 3; ++k) frame.belly_contact[k] = Touch(world, belly_adr_[k]);
  frame.bumper_contact = Touch(world, bumper_adr_);
  frame.has_whiskers = suite.whiskers;
  for (int k = 0; k < 2; ++k) {
    const double reach = Ray(world, whisker_site_[k]);
    frame.whisker[k] = reach >= 0.0 && reach <= suite.whisker_length;
  }
  frame.range_count = suite.range_sensors;
  for (int k = 0; k < suite.range_sensors; ++k) {
    const double r = Ray(world, range_site_[k]);
    frame.range[k] = (r < 0.0 || r > suite.range_max) ? std::numeric_limits<double>::infinity() : r;
  }
  return frame;
}

}  // namespace terrapod::sim
