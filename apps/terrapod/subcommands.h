// The terrapod command's subcommands. Each registers itself on the CLI11 app and runs when
// chosen; bad input surfaces as terrapod::InputError, which main() turns into exit status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace terrapod::cli {

// Thrown by a subcommand that ran to its end but must exit with another status than 0:
// `run --check` when the run is no success (exit status 3).
struct ExitWith {
  int status;
};

void AddRobotCommand(CLI::App& app);
void AddPostureCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddGaitCommand(CLI::App& app);
void AddSensingCommand(CLI::App& app);
void AddEventsCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddViewCommand(CLI::App& app);
void AddRecordCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);

// The command line as main() received it (`record` runs itself again under xvfb-run with it).
const std::vector<std::string>& CommandLine();

}  // namespace terrapod::cli
