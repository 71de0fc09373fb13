// How well a run's ground contact sensing agreed with the ground truth, leg by leg, from its
// tick log (`terrapod run --log`): what the terrain level read of each foot every tick
// (`legN_support`: loaded, unloaded or unknown) against whether the foot really touched the
// ground (`legN_contact`). The paper calls ground contact detection its most problematic
// issue; this is the measure of it.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

struct SensingCounts {
  long ticks = 0;
  // the reading, by whether the foot touched the ground in the tick
  long loaded_on = 0, loaded_off = 0;
  long unloaded_on = 0, unloaded_off = 0;
  long unknown_on = 0, unknown_off = 0;
  // ticks the controller held the leg as supporting, and those of them with the foot off the
  // ground
  long supporting = 0, supporting_off = 0;
  // of the loaded readings with the foot off the ground, those with a link of the leg on the
  // ground instead (a leg resting on its shin), when the log has legN_link_contact columns
  long loaded_off_on_link = 0;
  bool has_link_contact = false;

  SensingCounts& operator+=(const SensingCounts& other);
};

struct SensingReport {
  std::vector<SensingCounts> legs;  // in the paper's numbering
  SensingCounts all;
};

// Throws InputError naming the file and the column or row that is missing or malformed.
SensingReport ReadSensingReport(const std::string& path);

// A table, one row per leg and one for all: the share of ticks of each reading, the false
// readings (loaded with the foot off the ground, unloaded with it on), the false loaded ones
// with the leg resting on a link (when the log says), and the supporting ticks with the foot off
// the ground.
std::string FormatSensingReport(const SensingReport& report);

}  // namespace terrapod
