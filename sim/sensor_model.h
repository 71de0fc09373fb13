// The robot's sensors, as the robot file says it has them, read from the simulation: joint
// angles and loads (the actuator torque), foot switches, contacts along the lower body,
// whiskers, inclinometer and range sensors; with the scenario's faults (noise on angles and
// loads, missed contact detections) drawn from the scenario's seed.
//
// Where the robot senses load through motor current (Genghis II), a joint's load reading is
// valid only while the joint is still: neither driven by its servo nor turning faster than
// kStillSpeed.
#pragma once

#include <cstdint>
#include <random>

#include "sim/servo_model.h"
#include "sim/world.h"
#include "terrapod/controller.h"
#include "terrapod/io/scenario.h"

namespace terrapod::sim {

inline constexpr double kTouchThreshold = 0.05;  // N, least normal force a contact sensor feels

class SensorModel {
 public:
  SensorModel(const World& world, const Faults& faults, std::uint64_t seed);

  // What the robot senses now.
  SensorFrame Read(const World& world, const ServoModel& servos);

 private:
  double Gaussian(double sigma);  // platform-independent normal draws
  bool Chance(double probability);
  bool Touch(const World& world, int sensor_adr) const;
  // distance along the site's z axis to the terrain, or -1 if nothing is hit
  double Ray(const World& world, int site) const;

  Faults faults_;
  std::mt19937_64 rng_;
  int belly_adr_[3] = {-1, -1, -1};
  int bumper_adr_ = -1;
  int whisker_site_[2] = {-1, -1};
  int range_site_[4] = {-1, -1, -1, -1};
};

}  // namespace terrapod::sim
