// Robot files: the YAML description of a robot (docs/robot-format.md) turned into a RobotModel.
// Reads the file, writes nothing. Every field is checked, and anything wrong throws InputError
// naming the file, the field, what was expected and what was found; a model that loads is one the
// controller can use (reachable reference feet, joint ranges in order, a valid neighbour ring).
#pragma once

#include <string>

#include "terrapod/model/robot_model.h"

namespace terrapod {

// Loads the robot file at `path`.
RobotModel LoadRobotFile(const std::string& path);

// Parses robot YAML held in memory; `file_name_for_messages` stands for the file in errors.
RobotModel ParseRobotYaml(const std::string& yaml_text, const std::string& file_name_for_messages);

// `name_or_path` itself when that file exists, else robots/NAME.yaml in the source tree (so
// "genghis2" finds the shipped robot). Throws InputError when neither exists.
std::string ResolveRobotPath(const std::string& name_or_path);

}  // namespace terrapod
