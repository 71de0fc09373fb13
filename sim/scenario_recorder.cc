#include "sim/scenario_recorder.h"

#include <cmath>
#include <memory>
#include <vector>

#include "sim/gl_window.h"
#include "sim/scene_renderer.h"
#include "sim/video_encoder.h"
#include "terrapod/io/input_error.h"

namespace terrapod::sim {

int FrameCount(double duration, int fps) {
  return static_cast<int>(std::floor(duration * fps + 1e-6));
}

void CheckRecordOptions(const RecordOptions& o) {
  if (o.fps < 1 || o.fps > 240) {
    throw InputError("--fps", "", "frames per second in [1, 240]", std::to_string(o.fps));
  }
  // H.264 in yuv420p needs even sizes
  if (o.width < 16 || o.height < 16 || o.width > 4096 || o.height > 4096 || o.width % 2 ||
      o.height % 2) {
    throw InputError("--size", "", "even width and height in [16, 4096]",
                     std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  CheckWritable(o.out);
}

RecordResult RecordScenario(const Scenario& scenario, const RecordOptions& o,
                            const TickObserver& also, const RecordProgress& progress) {
  CheckRecordOptions(o);
  GlWindow window(64, 64, "terrapod record", /*visible=*/false);  // first: it may find no display
  VideoEncoder video(o.out, o.width, o.height, o.fps);
  std::unique_ptr<SceneRenderer> renderer;  // made with the first tick's world
  std::vector<unsigned char> rgb;

  RecordResult result;
  result.run = RunScenario(scenario, [&](const TickView& tick) {
    if (also) also(tick);
    // every frame whose time has come shows this tick (several if the control period is long)
    if (tick.t + 1e-9 < (video.frames() + 1.0) / o.fps) return;
    if (!renderer) renderer = std::make_unique<SceneRenderer>(tick.world, true, o.width, o.height);
    std::vector<PlacedText> texts;
    if (o.overlay) {
      OverlayContext context;
      context.command = tick.command;
      context.levels = tick.levels;
      context.sim_speed = 0;
      texts.push_back({Corner::kTopLeft, StatusText(tick, context)});
      // a small picture has room for the status only
      if (o.height >= 360) texts.push_back({Corner::kBottomRight, LegsText(tick)});
    }
    renderer->Draw(tick.world, o.width, o.height, texts);
    renderer->ReadPixels(o.width, o.height, rgb);
    while (tick.t + 1e-9 >= (video.frames() + 1.0) / o.fps) video.Write(rgb);
    if (progress) progress(tick.t, video.frames());
  });
  video.Finish();
  result.frames = video.frames();
  return result;
}

}  // namespace terrapod::sim
