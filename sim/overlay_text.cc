#include "sim/overlay_text.h"

#include <cmath>
#include <cstdio>

#include "sim/viewer_controls.h"
#include "sim/world.h"

namespace terrapod::sim {
namespace {

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

std::string TokenName(const RobotModel& robot, int token) {
  return std::to_string(robot.neighbour_ring[token] + 1) + "-" +
         std::to_string(robot.neighbour_ring[(token + 1) % robot.leg_count] + 1);
}

}  // namespace

OverlayBlock StatusText(const TickView& tick, const OverlayContext& context) {
  const World& world = tick.world;
  mjtNum velocity[6];  // angular then linear, world frame
  mj_objectVelocity(world.model(), world.data(), mjOBJ_BODY, world.torso_body(), velocity, 0);
  const double speed = std::hypot(velocity[3], velocity[4]);
  const mjtNum* R = world.data()->xmat + 9 * world.torso_body();
  const double heading = std::atan2(R[3], R[0]) * 180 / M_PI;

  OverlayBlock b;
  b.labels = "time\nspeed\nheading\ncommand\nlevels";
  std::string time = Format("%.2f s", tick.t);
  if (context.paused) {
    time += "  PAUSED";
  } else if (context.sim_speed > 0) {
    time += context.sim_speed >= 1 ? Format("  x%.0f", context.sim_speed)
                                   : Format("  x1/%.0f", 1 / context.sim_speed);
  }
  const char* source =
      context.cruise ? "cruise" : (context.command_from_keys ? "keys" : "scenario");
  b.values = time + "\n" +
             Format("%.1f cm/s (mean %.1f)", speed * 100,
                    tick.t > 0 ? tick.metrics.displacement.norm() / tick.t * 100 : 0.0) +
             "\n" + Format("%.0f deg", heading) + "\n" +
             Format("speed %+.2f turn %+.2f", context.command.speed, context.command.turn) + " (" +
             source + ")\n" + LevelsText(context.levels);
  if (!context.message.empty()) {
    b.labels += "\n ";
    b.values += "\n" + context.message;
  }
  return b;
}

OverlayBlock LegsText(const TickView& tick) {
  const RobotModel& robot = tick.world.robot();
  OverlayBlock b;
  b.labels = "leg";
  b.values = "phase / tokens held";
  for (int i = 0; i < robot.leg_count; ++i) {
    std::string held;
    for (int k = 0; k < robot.leg_count; ++k) {
      if (tick.state.movement.ring.Holder(k) == i) held += " " + TokenName(robot, k);
    }
    b.labels += "\n" + std::to_string(i + 1);
    b.values +=
        std::string("\n") + ToString(tick.state.phase[i]) + " /" + (held.empty() ? " -" : held);
  }
  return b;
}

OverlayBlock KeysText() {
  return {"arrows\nC\nspace\nR\n1 2 3 4\n+  -\nP\nmouse\nH\nEsc",
          "drive (speed, turn) while held\ncruise: latch the command, arrows step it\n"
          "pause\nrestart\nlevel on/off: drive, movement, terrain, posture\n"
          "simulation speed x2, /2\nscreenshot (PNG)\n"
          "left drag turn, right drag move, wheel zoom\nthis list\nquit"};
}

}  // namespace terrapod::sim
