#include "sim/viewer_controls.h"

#include <algorithm>
#include <array>
#include <utility>

namespace terrapod::sim {
namespace {

constexpr std::array<const char*, 4> kNames = {"drive", "movement", "terrain", "posture"};

// the four flags, from the top
std::array<bool*, 4> FromTop(Levels& l) { return {&l.drive, &l.movement, &l.terrain, &l.posture}; }

}  // namespace

ViewerControls::ViewerControls(const Levels& initial, LevelCheck check)
    : levels_(initial), check_(std::move(check)) {}

void ViewerControls::Press(ViewerKey key) {
  message_.clear();
  switch (key) {
    case ViewerKey::kUp:
    case ViewerKey::kDown:
    case ViewerKey::kLeft:
    case ViewerKey::kRight: {
      bool& held = key == ViewerKey::kUp     ? up_
                   : key == ViewerKey::kDown ? down_
                   : key == ViewerKey::kLeft ? left_
                                             : right_;
      held = true;
      if (cruise_) {
        double& v = (key == ViewerKey::kUp || key == ViewerKey::kDown) ? cruise_command_.speed
                                                                       : cruise_command_.turn;
        const double sign = (key == ViewerKey::kUp || key == ViewerKey::kLeft) ? 1.0 : -1.0;
        v = std::clamp(v + sign * kCruiseStep, -1.0, 1.0);
      }
      break;
    }
    case ViewerKey::kCruise:
      // the latched command starts from the one in force
      if (!cruise_) cruise_command_ = Command(last_scenario_);
      cruise_ = !cruise_;
      message_ = cruise_ ? "cruise on: arrows step the command, C returns to the scenario's"
                         : "cruise off: the scenario commands";
      break;
    case ViewerKey::kPause:
      paused_ = !paused_;
      break;
    case ViewerKey::kRestart:
      restart_ = true;
      break;
    case ViewerKey::kLevel1:
      ToggleLevel(0);
      break;
    case ViewerKey::kLevel2:
      ToggleLevel(1);
      break;
    case ViewerKey::kLevel3:
      ToggleLevel(2);
      break;
    case ViewerKey::kLevel4:
      ToggleLevel(3);
      break;
    case ViewerKey::kFaster:
      sim_speed_ = std::min(kMaxSimSpeed, sim_speed_ * 2);
      break;
    case ViewerKey::kSlower:
      sim_speed_ = std::max(kMinSimSpeed, sim_speed_ / 2);
      break;
    case ViewerKey::kHelp:
      help_ = !help_;
      break;
    case ViewerKey::kScreenshot:
      screenshot_ = true;
      break;
    case ViewerKey::kQuit:
      quit_ = true;
      break;
  }
}

void ViewerControls::Release(ViewerKey key) {
  switch (key) {
    case ViewerKey::kUp:
      up_ = false;
      break;
    case ViewerKey::kDown:
      down_ = false;
      break;
    case ViewerKey::kLeft:
      left_ = false;
      break;
    case ViewerKey::kRight:
      right_ = false;
      break;
    default:
      break;
  }
}

void ViewerControls::Restarted(const Levels& scenario_levels) {
  levels_ = scenario_levels;
  cruise_ = false;
  paused_ = false;
  up_ = down_ = left_ = right_ = false;
  message_.clear();
}

DriveCommand ViewerControls::Command(const DriveCommand& scenario) {
  last_scenario_ = scenario;
  if (cruise_) return cruise_command_;
  if (!HeldArrows()) return scenario;
  // turn > 0 turns left, as the movement level reads it
  return DriveCommand{(up_ ? 1.0 : 0.0) - (down_ ? 1.0 : 0.0),
                      (left_ ? 1.0 : 0.0) - (right_ ? 1.0 : 0.0)};
}

void ViewerControls::ToggleLevel(int from_top) {
  Levels wanted = levels_;
  const std::array<bool*, 4> flags = FromTop(wanted);
  const bool on = !*flags[from_top];
  if (on) {
    for (int k = from_top; k < 4; ++k) *flags[k] = true;  // and the levels it stands on
  } else {
    for (int k = 0; k <= from_top; ++k) *flags[k] = false;  // and the levels above it
  }
  const std::string why = check_ ? check_(wanted) : "";
  if (!why.empty()) {
    message_ = std::string(kNames[from_top]) + " level stays " + (on ? "off" : "on") + ": " + why;
    return;
  }
  levels_ = wanted;
  message_ = std::string(kNames[from_top]) + " level " + (on ? "on" : "off");
}

bool ViewerControls::TakeRestart() { return std::exchange(restart_, false); }
bool ViewerControls::TakeScreenshot() { return std::exchange(screenshot_, false); }

std::string LevelsText(const Levels& levels) {
  Levels l = levels;
  const std::array<bool*, 4> flags = FromTop(l);
  std::string text;
  for (int k = 3; k >= 0; --k) {
    if (!text.empty()) text += " ";
    text += *flags[k] ? kNames[k] : "-";
  }
  return text;
}

}  // namespace terrapod::sim
