#include "sim/viewer.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "sim/gl_window.h"
#include "sim/scenario_runner.h"
#include "sim/scene_renderer.h"
#include "sim/video_encoder.h"
#include "sim/viewer_controls.h"
#include "terrapod/io/robot_file.h"

namespace terrapod::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFrameSeconds = 1.0 / 60;
constexpr double kBehindFrameSeconds = 0.25;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// What GLFW's callbacks reach through the window's user pointer.
struct Input {
  ViewerControls* controls = nullptr;
  SceneRenderer* renderer = nullptr;
  const World* world = nullptr;
  bool left = false, right = false, middle = false;
  double x = 0, y = 0;
};

Input& InputOf(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void OnKey(GLFWwindow* w, int key, int, int action, int) {
  ViewerControls& c = *InputOf(w).controls;
  ViewerKey k;
  switch (key) {
    case GLFW_KEY_UP:
      k = ViewerKey::kUp;
      break;
    case GLFW_KEY_DOWN:
      k = ViewerKey::kDown;
      break;
    case GLFW_KEY_LEFT:
      k = ViewerKey::kLeft;
      break;
    case GLFW_KEY_RIGHT:
      k = ViewerKey::kRight;
      break;
    case GLFW_KEY_ESCAPE:
      k = ViewerKey::kQuit;
      break;
    default:
      return;  // printable keys come through OnChar, whatever the keyboard layout
  }
  if (action == GLFW_PRESS) c.Press(k);
  if (action == GLFW_RELEASE) c.Release(k);
}

void OnChar(GLFWwindow* w, unsigned int codepoint) {
  ViewerControls& c = *InputOf(w).controls;
  switch (codepoint) {
    case ' ':
      c.Press(ViewerKey::kPause);
      break;
    case 'r':
    case 'R':
      c.Press(ViewerKey::kRestart);
      break;
    case 'c':
    case 'C':
      c.Press(ViewerKey::kCruise);
      break;
    case '1':
      c.Press(ViewerKey::kLevel1);
      break;
    case '2':
      c.Press(ViewerKey::kLevel2);
      break;
    case '3':
      c.Press(ViewerKey::kLevel3);
      break;
    case '4':
      c.Press(ViewerKey::kLevel4);
      break;
    case '+':
    case '=':
      c.Press(ViewerKey::kFaster);
      break;
    case '-':
      c.Press(ViewerKey::kSlower);
      break;
    case 'h':
    case 'H':
      c.Press(ViewerKey::kHelp);
      break;
    case 'p':
    case 'P':
      c.Press(ViewerKey::kScreenshot);
      break;
    case 'q':
    case 'Q':
      c.Press(ViewerKey::kQuit);
      break;
    default:
      break;
  }
}

void OnButton(GLFWwindow* w, int, int, int) {
  Input& in = InputOf(w);
  in.left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  glfwGetCursorPos(w, &in.x, &in.y);
}

void OnMove(GLFWwindow* w, double x, double y) {
  Input& in = InputOf(w);
  const double dx = x - in.x, dy = y - in.y;
  in.x = x;
  in.y = y;
  if (!in.renderer || !in.world || !(in.left || in.right || in.middle)) return;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  int action = mjMOUSE_ZOOM;
  if (in.left) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  if (in.right) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  int width, height;
  glfwGetWindowSize(w, &width, &height);
  in.renderer->MoveCamera(*in.world, action, dx / height, dy / height);
}

void OnScroll(GLFWwindow* w, double, double yoffset) {
  Input& in = InputOf(w);
  if (in.renderer && in.world) in.renderer->MoveCamera(*in.world, mjMOUSE_ZOOM, 0, -0.05 * yoffset);
}

const char* Outcome(const RunMetrics& m) {
  return m.fell ? "fell" : (m.stuck ? "stuck" : (m.success ? "goal reached" : "time is up"));
}

}  // namespace

void RunViewer(const Scenario& scenario, const ViewerOptions& o) {
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  GlWindow window(o.width, o.height, "terrapod view: " + scenario.name, /*visible=*/true);
  // a level change the controller would refuse is refused at the key
  ViewerControls controls(scenario.levels, [&](const Levels& levels) -> std::string {
    ControllerConfig config = ConfigFor(scenario);
    config.levels = levels;
    try {
      Controller probe(robot, config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  });
  for (double s = 1.0; s < o.sim_speed * 0.99 && s < ViewerControls::kMaxSimSpeed; s *= 2) {
    controls.Press(ViewerKey::kFaster);
  }
  for (double s = 1.0; s > o.sim_speed * 1.01 && s > ViewerControls::kMinSimSpeed; s /= 2) {
    controls.Press(ViewerKey::kSlower);
  }
  controls.Note("H: keys");
  Input input;
  input.controls = &controls;
  glfwSetWindowUserPointer(window.get(), &input);
  glfwSetKeyCallback(window.get(), OnKey);
  glfwSetCharCallback(window.get(), OnChar);
  glfwSetMouseButtonCallback(window.get(), OnButton);
  glfwSetCursorPosCallback(window.get(), OnMove);
  glfwSetScrollCallback(window.get(), OnScroll);

  const double period = scenario.physics.control_period;
  const auto closing = [&] { return controls.quit() || window.ShouldClose(); };
  std::vector<unsigned char> rgb;
  int shots = 0;

  while (!closing()) {
    std::unique_ptr<SceneRenderer> renderer;
    bool restart = false;
    Clock::time_point anchor_wall = Clock::now(), last_frame{};
    double anchor_t = 0.0, anchor_speed = controls.sim_speed();
    bool was_paused = false;
    bool command_from_keys = false;  // for the tick being shown

    // `final`: the last picture of this window, the one --screenshot keeps
    const auto draw = [&](const TickView& tick, bool final) {
      int width, height;
      window.FramebufferSize(width, height);
      if (width <= 0 || height <= 0) return;  // minimised
      OverlayContext context;
      context.command = tick.command;
      context.command_from_keys = command_from_keys;
      context.cruise = controls.cruise();
      context.levels = tick.levels;
      context.sim_speed = controls.sim_speed();
      context.paused = controls.paused();
      context.message = controls.message();
      std::vector<PlacedText> texts = {{Corner::kTopLeft, StatusText(tick, context)},
                                       {Corner::kBottomRight, LegsText(tick)}};
      if (controls.help()) texts.push_back({Corner::kTopRight, KeysText()});
      renderer->Draw(tick.world, width, height, texts);
      const bool shot = controls.TakeScreenshot();
      if (shot || (final && !o.screenshot.empty())) {
        renderer->ReadPixels(width, height, rgb);
        char name[256];
        std::snprintf(name, sizeof name, "terrapod-%s-%d.png", scenario.name.c_str(), ++shots);
        const std::string path = shot ? name : o.screenshot;
        WritePng(path, width, height, rgb);
        if (shot) controls.Note("screenshot: " + path);
      }
      window.SwapBuffers();
      last_frame = Clock::now();
    };

    const auto observer = [&](const TickView& tick) {
      if (!renderer) {
        renderer = std::make_unique<SceneRenderer>(tick.world, false, o.width, o.height);
        input.renderer = renderer.get();
        input.world = &tick.world;
      }
      const RunMetrics& m = tick.metrics;
      const bool last = m.fell || m.stuck || m.success || tick.t + period / 2 > scenario.duration;
      const bool quit_now = o.quit_after && (last || tick.t + 1e-9 >= *o.quit_after);
      if (last && !quit_now) {
        controls.Note(std::string(Outcome(m)) + " at " + std::to_string(tick.t).substr(0, 5) +
                      " s: R restarts, Esc quits");
      }
      for (;;) {
        glfwPollEvents();
        if (controls.TakeRestart()) restart = true;
        const Clock::time_point now = Clock::now();
        // a change of speed or the end of a pause starts the clock again from here
        if (controls.sim_speed() != anchor_speed || (was_paused && !controls.paused())) {
          anchor_wall = now;
          anchor_t = tick.t;
          anchor_speed = controls.sim_speed();
        }
        was_paused = controls.paused();
        const bool stopping = closing() || restart || quit_now;
        const double since_frame = Seconds(last_frame, now);
        if (stopping) {
          draw(tick, !restart);
          return;
        }
        if (controls.paused() || last) {
          if (since_frame >= kFrameSeconds) draw(tick, false);
          glfwWaitEventsTimeout(kFrameSeconds);
          continue;
        }
        const double ahead = (tick.t - anchor_t) / anchor_speed - Seconds(anchor_wall, now);
        if (ahead <= 0) {
          // behind the clock: simulate on, and draw only now and then so that a slow renderer
          // (Mesa in software) does not hold the simulation back to one tick per picture
          if (since_frame >= kBehindFrameSeconds) draw(tick, false);
          // too slow for the speed asked: run as fast as it can, without catching up later
          if (ahead < -0.25) {
            anchor_wall = now;
            anchor_t = tick.t;
          }
          return;
        }
        if (since_frame >= kFrameSeconds) {
          draw(tick, false);
          continue;  // drawing took time: look at the clock again
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead, kFrameSeconds)));
      }
    };

    const auto hook = [&](double t, TickInput& in) {
      in.command = controls.Command(in.command);
      command_from_keys = controls.driving();
      in.levels = controls.levels();
      in.stop = restart || closing() || (o.quit_after && t + 1e-9 >= *o.quit_after);
    };

    RunScenario(scenario, observer, hook);
    input.renderer = nullptr;
    input.world = nullptr;
    if (!restart && o.quit_after) break;  // its time is up
    if (!restart && !closing()) {
      // the run ended without the observer waiting (a zero-length scenario): wait for a key
      while (!closing() && !controls.TakeRestart()) glfwWaitEventsTimeout(0.1);
    }
    controls.Restarted(scenario.levels);
  }
}

}  // namespace terrapod::sim
