// `terrapod view [SCENARIO]`: watch a scenario run in a window, drive the robot, switch levels.
#include <memory>
#include <optional>
#include <string>

#include "scenario_path.h"
#include "sim/gl_window.h"
#include "sim/viewer.h"
#include "subcommands.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::cli {
namespace {

struct ViewOptions {
  std::string scenario = kDefaultScenario;
  std::string size = "1280x800";
  double speed = 1.0;
  std::optional<double> quit_after;
  std::string screenshot;
};

void View(const ViewOptions& o) {
  sim::ViewerOptions v;
  ParseSize("--size", o.size, v.width, v.height);
  if (v.width < 64 || v.height < 64 || v.width > 8192 || v.height > 8192) {
    throw InputError("--size", "", "width and height in [64, 8192]", o.size);
  }
  if (!(o.speed >= 1.0 / 16 && o.speed <= 16)) {
    throw InputError("--speed", "", "a simulation speed in [1/16, 16]", FormatNumber(o.speed));
  }
  if (o.quit_after && !(*o.quit_after > 0)) {
    throw InputError("--quit-after", "", "seconds > 0", FormatNumber(*o.quit_after));
  }
  v.sim_speed = o.speed;
  v.quit_after = o.quit_after;
  v.screenshot = o.screenshot;
  const Scenario scenario = LoadScenarioFile(ResolveScenarioPath(o.scenario));
  const std::string missing = sim::MissingDisplay();
  if (!missing.empty()) {
    throw InputError(missing + " (terrapod record films a scenario without one)");
  }
  sim::RunViewer(scenario, v);
}

}  // namespace

void AddViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Watch a scenario in a window, drive the robot, switch levels on and off");
  cmd->footer(
      "Keys in the window:\n"
      "  arrows    drive while held: up/down speed +1/-1, left/right turn (overrides the "
      "scenario)\n"
      "  C         cruise: keep the command after the keys are released; arrows step it by 0.25\n"
      "  space     pause          R  restart          + -  simulation speed x2, /2\n"
      "  1 2 3 4   switch a level on or off, from the top: drive, movement, terrain, posture\n"
      "            (off also switches off the levels above, on also those below)\n"
      "  P         screenshot (terrapod-SCENARIO-N.png)   H  key list   Esc, Q  quit\n"
      "  mouse     left drag turn, right drag move, wheel zoom (shift: the other plane)\n"
      "Without a display it says so and exits with status 2 (terrapod record works headless).");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("scenario", o->scenario,
                  "A scenario file, or the name of one in scenarios/ (e.g. walking/flat-genghis2)")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Window size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--speed", o->speed,
                  "Simulation speed to start at, simulated seconds per second (1/16 to 16)")
      ->capture_default_str();
  cmd->add_option(
      "--quit-after", o->quit_after,
      "Close the window after this many simulated seconds (default: stay open until Esc)");
  cmd->add_option("--screenshot", o->screenshot,
                  "Write the last picture shown to this PNG when the window closes (default: "
                  "none)");
  cmd->callback([o] { View(*o); });
}

}  // namespace terrapod::cli
