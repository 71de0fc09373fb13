// How the subcommands find a scenario: a path as given, else the name of one in scenarios/.
#pragma once

#include <string>

namespace terrapod::cli {

constexpr const char* kDefaultScenario = "demo-course";

// Throws InputError if neither exists.
std::string ResolveScenarioPath(const std::string& name_or_path);

// "WxH" -> width, height; throws InputError naming the option otherwise.
void ParseSize(const std::string& option, const std::string& text, int& width, int& height);

}  // namespace terrapod::cli
