// Scenario files: the YAML description of one simulated experiment (docs/scenarios.md) turned
// into a Scenario. Reads the file, writes nothing; the robot file is found but not loaded. Every
// field is checked, and anything wrong throws InputError naming the file, the line and the field:
//   scenarios/x.yaml:4: terrain[0].height: expected a non-zero number in [-1, 1] (m), got 0
#pragma once

#include <string>

#include "terrapod/io/scenario.h"

namespace terrapod {

// Loads the scenario file at `path`; a relative robot path is taken from the file's folder.
Scenario LoadScenarioFile(const std::string& path);

// Parses scenario YAML held in memory; `file_name` stands for the file in errors and in
// Scenario::file, and a relative robot path is resolved against `base_dir` ("" for the current
// directory).
Scenario ParseScenarioYaml(const std::string& text, const std::string& file_name,
                           const std::string& base_dir);

}  // namespace terrapod
