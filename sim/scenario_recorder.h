// Runs a scenario and films it off screen: a frame every 1/fps simulated seconds, drawn by the
// same renderer as the viewer (camera following the body, the status and legs overlay), encoded
// by ffmpeg. Needs a display for its OpenGL context; `terrapod record` brings its own (xvfb-run)
// where there is none.
#pragma once

#include <functional>
#include <string>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

struct RecordOptions {
  std::string out;  // .mp4 (or any extension ffmpeg knows)
  int fps = 30;
  int width = 640;
  int height = 480;
  bool overlay = true;
};

struct RecordResult {
  RunResult run;
  int frames = 0;
};

// Throws InputError for options out of range or an output file that cannot be written.
void CheckRecordOptions(const RecordOptions& options);

// Called after each frame with the simulated time and the frames so far.
using RecordProgress = std::function<void(double t, int frames)>;

// Throws InputError for bad options or an unwritable file, SimError if the simulation fails,
// std::runtime_error if ffmpeg does.
RecordResult RecordScenario(const Scenario& scenario, const RecordOptions& options,
                            const TickObserver& also = {}, const RecordProgress& progress = {});

// Frames a run of `duration` simulated seconds gets at `fps`: one for each 1/fps that ends
// within the run.
int FrameCount(double duration, int fps);

}  // namespace terrapod::sim
