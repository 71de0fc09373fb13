// terrapod: walk a legged robot on difficult terrain (Celaya & Porta's control structure).
#include <CLI/CLI.hpp>
#include <iostream>

#include "subcommands.h"
#include "terrapod/io/input_error.h"

namespace {
std::vector<std::string> g_command_line;
}  // namespace

const std::vector<std::string>& terrapod::cli::CommandLine() { return g_command_line; }

int main(int argc, char** argv) {
  g_command_line.assign(argv, argv + argc);
  CLI::App app{"terrapod: legged locomotion on difficult terrain (Celaya & Porta)"};
  app.require_subcommand(1);
  app.footer(
      "terrapod SUBCOMMAND --help lists its options. Scenarios are in scenarios/, robots in "
      "robots/; docs/ describes their formats and the results.");
  terrapod::cli::AddRobotCommand(app);
  terrapod::cli::AddPostureCommand(app);
  terrapod::cli::AddRunCommand(app);
  terrapod::cli::AddGaitCommand(app);
  terrapod::cli::AddSensingCommand(app);
  terrapod::cli::AddEventsCommand(app);
  terrapod::cli::AddSweepCommand(app);
  terrapod::cli::AddBenchCommand(app);
  terrapod::cli::AddViewCommand(app);
  terrapod::cli::AddRecordCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const terrapod::cli::ExitWith& e) {  // ran, and says so by its status alone
    return e.status;
  } catch (const CLI::ParseError& e) {  // bad input: one line, as for the files
    std::cerr << "terrapod: " << e.what() << "\n";
    return 2;
  } catch (const terrapod::InputError& e) {
    std::cerr << "terrapod: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "terrapod: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // the simulation failed: not the input's fault
    std::cerr << "terrapod: internal failure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
