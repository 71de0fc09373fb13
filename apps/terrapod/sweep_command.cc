// `terrapod sweep SCENARIO --set KEY=V1,V2 ... --out DIR`: variants of a scenario for held-out
// style runs (other seeds, heights, placements), one file per combination, for terrapod bench.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "scenario_path.h"
#include "subcommands.h"
#include "terrapod/io/scenario_sweep.h"

namespace terrapod::cli {
namespace {

struct SweepOptions {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
};

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "Write variants of a scenario with fields set to other values (one file per "
      "combination), to run with terrapod bench");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("scenario", o->scenario, "A scenario file, or the name of one in scenarios/")
      ->required();
  cmd->add_option("--set", o->sets,
                  "KEY=V1,V2,...: a dotted path into the file (seed, terrain.0.height, "
                  "start.x) and its values; repeat for more fields")
      ->required();
  cmd->add_option("--out", o->out, "The folder to write the variants into")->required();
  cmd->callback([o] {
    std::vector<SweepAxis> axes;
    for (const std::string& spec : o->sets) axes.push_back(ParseSweepAxis("--set", spec));
    for (const std::string& path :
         WriteScenarioSweep(ResolveScenarioPath(o->scenario), axes, o->out)) {
      std::printf("%s\n", path.c_str());
    }
  });
}

}  // namespace terrapod::cli
