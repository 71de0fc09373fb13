// `terrapod view`: a window showing a scenario as it runs, the camera following the body, with
// the keys of ViewerControls to drive the robot, switch levels, pause, restart and change the
// simulation speed, and an overlay of the status and every leg's phase and tokens.
#pragma once

#include <optional>
#include <string>

#include "terrapod/io/scenario.h"

namespace terrapod::sim {

struct ViewerOptions {
  int width = 1280;
  int height = 800;
  double sim_speed = 1.0;            // simulated seconds per wall-clock second
  std::optional<double> quit_after;  // close after this many simulated seconds
  std::string screenshot;            // PNG of the last picture shown, written on closing
};

// Returns when the window is closed (or Esc, or quit_after). Throws InputError when there is no
// display, SimError if the simulation fails.
void RunViewer(const Scenario& scenario, const ViewerOptions& options);

}  // namespace terrapod::sim
