// `terrapod record [SCENARIO] --out FILE.mp4`: film a scenario off screen. Without a display it
// runs itself again under xvfb-run, which provides one, so it works on a headless machine.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario_path.h"
#include "sim/gl_window.h"
#include "sim/scenario_recorder.h"
#include "sim/video_encoder.h"
#include "subcommands.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod::cli {
namespace {

constexpr const char* kUnderXvfb = "TERRAPOD_UNDER_XVFB";

struct RecordCommandOptions {
  std::string scenario = kDefaultScenario;
  std::string out;
  int fps = 30;
  std::string size = "640x480";
  std::optional<double> duration;
  bool no_overlay = false;
  bool quiet = false;
};

// Replaces this process with the same command under xvfb-run; returns only if it cannot.
void RunUnderXvfb() {
  if (!sim::OnPath("xvfb-run")) {
    throw InputError(
        "no display: DISPLAY is not set and xvfb-run is missing (apt-get install xvfb xauth)");
  }
  setenv(kUnderXvfb, "1", 1);
  // -a finds a free display; starting the search at one that depends on the process keeps
  // simultaneous recordings (parallel tests) from racing for the same number
  std::vector<std::string> args = {"xvfb-run",
                                   "-a",
                                   "-n",
                                   std::to_string(100 + getpid() % 800),
                                   "-s",
                                   "-screen 0 1024x768x24",
                                   std::filesystem::read_symlink("/proc/self/exe").string()};
  const std::vector<std::string>& argv = CommandLine();
  args.insert(args.end(), argv.begin() + 1, argv.end());
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  std::fflush(nullptr);
  execvp("xvfb-run", c_args.data());
  throw InputError("no display: DISPLAY is not set and xvfb-run could not be started");
}

void Record(const RecordCommandOptions& o) {
  sim::RecordOptions r;
  r.out = o.out;
  r.fps = o.fps;
  r.overlay = !o.no_overlay;
  ParseSize("--size", o.size, r.width, r.height);
  Scenario scenario = LoadScenarioFile(ResolveScenarioPath(o.scenario));
  if (o.duration) {
    if (!(*o.duration > 0)) {
      throw InputError("--duration", "", "seconds > 0", FormatNumber(*o.duration));
    }
    scenario.duration = std::min(scenario.duration, *o.duration);
  }
  sim::CheckRecordOptions(r);  // before xvfb-run, whose start takes a while
  if (!sim::MissingDisplay().empty() && !std::getenv(kUnderXvfb)) RunUnderXvfb();

  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  const int total = sim::FrameCount(scenario.duration, r.fps);
  const sim::RecordResult result = sim::RecordScenario(scenario, r, {}, [&](double t, int frames) {
    if (progress && (frames % 5 == 0 || frames == total)) {
      std::fprintf(stderr, "\r  recording: t %5.1f / %.1f s   frame %d / %d ", t, scenario.duration,
                   frames, total);
    }
  });
  if (progress) std::fprintf(stderr, "\r%70s\r", "");
  if (!o.quiet) {
    const sim::RunMetrics& m = result.run.metrics;
    std::printf("%s: %d frames, %dx%d at %d fps (%.2f s of %s); the robot %s, moved %.3f m\n",
                o.out.c_str(), result.frames, r.width, r.height, r.fps,
                static_cast<double>(result.frames) / r.fps, scenario.name.c_str(),
                m.fell ? "fell" : (m.stuck ? "got stuck" : "stayed up"), m.distance);
  }
}

}  // namespace

void AddRecordCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "record", "Film a scenario off screen into a video (ffmpeg; headless through xvfb-run)");
  auto o = std::make_shared<RecordCommandOptions>();
  cmd->add_option("scenario", o->scenario, "A scenario file, or the name of one in scenarios/")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "The video to write (.mp4; required)")->required();
  cmd->add_option("--fps", o->fps, "Frames per simulated second")->capture_default_str();
  cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT in pixels, both even")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration,
                  "Seconds to film, at most the scenario's (default: the whole scenario)");
  cmd->add_flag("--no-overlay", o->no_overlay, "Leave out the status and legs text (default: off)");
  cmd->add_flag("--quiet", o->quiet, "Print nothing but errors, no progress (default: off)");
  cmd->callback([o] { Record(*o); });
}

}  // namespace terrapod::cli
