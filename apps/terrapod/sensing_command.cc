// `terrapod sensing LOG.csv`: how well a run's ground contact sensing agreed with the ground
// truth, leg by leg, from its tick log.
#include <cstdio>
#include <memory>
#include <string>

#include "subcommands.h"
#include "terrapod/io/sensing_report.h"

namespace terrapod::cli {

void AddSensingCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sensing",
      "Compare what the controller read of each foot with the ground truth, from a "
      "tick log (terrapod run --log)");
  auto log = std::make_shared<std::string>();
  cmd->add_option("log", *log, "A CSV tick log written by terrapod run --log")->required();
  cmd->callback(
      [log] { std::fputs(FormatSensingReport(ReadSensingReport(*log)).c_str(), stdout); });
}

}  // namespace terrapod::cli
