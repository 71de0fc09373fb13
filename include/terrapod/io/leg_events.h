// What each leg did in a run, as a list of events read from its tick log (`terrapod run
// --log`): the steps it began and where they came down, the foothold searches and how they
// ended, the footholds that failed and the lifts back, the skips, and the spans it rested on a
// link (its shin) with its foot off the ground; and the driving module's changes of mode. The
// answer to "why did it stop there" that the gait diagram leaves to the reader of the log.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

struct LegEvent {
  double time = 0.0;  // s
  int leg = 0;        // in the paper's numbering; 0 for the body (the driving module)
  std::string what;
  double x = 0.0, z = 0.0;  // the foot (world frame, ground truth), at the event
};

struct LegSummary {
  int steps = 0, lifts_back = 0, searches = 0, searches_failed = 0, footholds_failed = 0, skips = 0;
  double on_link = 0.0;  // s resting on a link with the foot off the ground
};

struct LegEvents {
  std::vector<LegEvent> events;     // in time order
  std::vector<LegSummary> per_leg;  // in the paper's numbering, from leg 1
};

// Throws InputError naming the file and the column or row that is missing or malformed (a log
// written before the terrain level's columns existed lacks legN_mode).
LegEvents ReadLegEvents(const std::string& path);

// One line per event, with the foot where it was, then a line per leg summing them up. `leg`
// (1 to the leg count) keeps one leg's events and the body's; 0 keeps all.
std::string FormatLegEvents(const LegEvents& events, int leg = 0);

}  // namespace terrapod
