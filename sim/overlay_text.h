// The text the viewer and the videos show over the picture: time, speed, heading, the command and
// the levels; per leg its phase and the tokens it holds; the key list. Two columns per block,
// labels and values, one line each, as MuJoCo's mjr_overlay draws them.
#pragma once

#include <string>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

struct OverlayBlock {
  std::string labels;
  std::string values;
};

// What the front end adds to what the tick shows.
struct OverlayContext {
  DriveCommand command;  // the command of this tick
  bool command_from_keys = false;
  bool cruise = false;
  Levels levels;
  double sim_speed = 1.0;  // asked of the viewer; 0 for a video
  bool paused = false;
  std::string message;  // the last key's note, if any
};

// Time, speed, heading, command, levels.
OverlayBlock StatusText(const TickView& tick, const OverlayContext& context);

// One line per leg: its phase and the tokens it holds, named "a-b" after the two legs that share
// each one, as the CSV log's token columns are.
OverlayBlock LegsText(const TickView& tick);

// The keys of `terrapod view`.
OverlayBlock KeysText();

}  // namespace terrapod::sim
