#include "scenario_path.h"

#include <filesystem>
#include <regex>

#include "terrapod/io/input_error.h"

namespace terrapod::cli {

std::string ResolveScenarioPath(const std::string& name_or_path) {
  if (std::filesystem::exists(name_or_path)) return name_or_path;
  const std::string shipped =
      std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/" + name_or_path + ".yaml";
  if (std::filesystem::exists(shipped)) return shipped;
  throw InputError(name_or_path, "", "a scenario file or the name of one in scenarios/",
                   "no such file");
}

void ParseSize(const std::string& option, const std::string& text, int& width, int& height) {
  std::smatch m;
  static const std::regex kSize("([0-9]{1,5})x([0-9]{1,5})");
  if (!std::regex_match(text, m, kSize)) {
    throw InputError(option, "", "WIDTHxHEIGHT in pixels, such as 640x480", text);
  }
  width = std::stoi(m[1]);
  height = std::stoi(m[2]);
}

}  // namespace terrapod::cli
