// `terrapod gait LOG.csv --svg FILE`: the paper's gait diagram from a saved tick log.
#include <memory>
#include <string>

#include "subcommands.h"
#include "terrapod/io/gait_diagram.h"

namespace terrapod::cli {

void AddGaitCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("gait", "Draw the gait diagram of a tick log (terrapod run --log)");
  auto log = std::make_shared<std::string>();
  auto svg = std::make_shared<std::string>();
  cmd->add_option("log", *log, "A CSV tick log written by terrapod run --log")->required();
  cmd->add_option("--svg", *svg, "Write the diagram to this SVG file")->required();
  cmd->callback([log, svg] {
    WriteTextFile(*svg, GaitDiagramSvg(ReadGaitLog(*log), "Gait diagram: " + *log));
  });
}

}  // namespace terrapod::cli
