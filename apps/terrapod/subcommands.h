// The terrapod command's subcommands. Each registers itself on the CLI11 app and runs when
// chosen; bad input surfaces as terrapod::InputError, which main() turns into exit status 2.
#pragma once

#include <CLI/CLI.hpp>

namespace terrapod::cli {

void AddRobotCommand(CLI::App& app);
void AddPostureCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddGaitCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);

}  // namespace terrapod::cli
