// What the viewer's keys have set: a driving command that overrides the scenario's, the levels
// running, pause, restart, simulation speed and the help. Plain logic without a window, so it
// can be tested; the viewer feeds it key presses and reads it every tick.
//
// Levels are a stack, numbered from the top as the keys are: 1 drive, 2 movement, 3 terrain,
// 4 posture. Switching one off switches off every level above it (the paper's "deactivate all
// levels above" tests); switching one on switches on every level below it, which it needs.
#pragma once

#include <functional>
#include <string>

#include "terrapod/controller.h"

namespace terrapod::sim {

enum class ViewerKey {
  kUp,
  kDown,
  kLeft,
  kRight,
  kCruise,  // latch the driving command (arrows then step it)
  kPause,
  kRestart,
  kLevel1,  // drive
  kLevel2,  // movement
  kLevel3,  // terrain
  kLevel4,  // posture
  kFaster,
  kSlower,
  kHelp,
  kScreenshot,
  kQuit,
};

class ViewerControls {
 public:
  // Says why the controller cannot run a set of levels, or "" if it can.
  using LevelCheck = std::function<std::string(const Levels&)>;

  static constexpr double kCruiseStep = 0.25;  // speed or turn per arrow press in cruise
  static constexpr double kMinSimSpeed = 1.0 / 16;
  static constexpr double kMaxSimSpeed = 16.0;

  ViewerControls(const Levels& initial, LevelCheck check);

  void Press(ViewerKey key);
  void Release(ViewerKey key);
  // The scenario starts again as written: its levels and commands, not paused. The simulation
  // speed and the help stay as they are.
  void Restarted(const Levels& scenario_levels);
  // A note to show ("" clears it).
  void Note(const std::string& message) { message_ = message; }

  // The command for this tick: the scenario's, unless arrows are held or cruise is on.
  DriveCommand Command(const DriveCommand& scenario);
  bool driving() const { return cruise_ || HeldArrows(); }
  bool cruise() const { return cruise_; }

  const Levels& levels() const { return levels_; }
  bool paused() const { return paused_; }
  bool help() const { return help_; }
  bool quit() const { return quit_; }
  double sim_speed() const { return sim_speed_; }
  // True once after each press of the restart (or the screenshot) key.
  bool TakeRestart();
  bool TakeScreenshot();
  // Why the last level change was refused, or a note on what a key did ("" for none).
  const std::string& message() const { return message_; }

 private:
  bool HeldArrows() const { return up_ || down_ || left_ || right_; }
  void ToggleLevel(int from_top);

  Levels levels_;
  LevelCheck check_;
  bool up_ = false, down_ = false, left_ = false, right_ = false;
  bool cruise_ = false;
  DriveCommand cruise_command_;
  DriveCommand last_scenario_;
  bool paused_ = false;
  bool help_ = false;
  bool quit_ = false;
  bool restart_ = false;
  bool screenshot_ = false;
  double sim_speed_ = 1.0;
  std::string message_;
};

// "posture terrain movement -": the levels running, bottom up, a dash for each one off.
std::string LevelsText(const Levels& levels);

}  // namespace terrapod::sim
