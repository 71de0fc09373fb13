#include "scenario_path.h"

#include <algorithm>
#include <filesystem>
#include <string_view>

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

namespace {
// 1 to 5 decimal digits; by hand, since <regex> made this file four times slower to build
bool IsPixelCount(std::string_view s) {
  return !s.empty() && s.size() <= 5 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
}  // namespace

void ParseSize(const std::string& option, const std::string& text, int& width, int& height) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos || !IsPixelCount(std::string_view(text).substr(0, x)) ||
      !IsPixelCount(std::string_view(text).substr(x + 1))) {
    throw InputError(option, "", "WIDTHxHEIGHT in pixels, such as 640x480", text);
  }
  width = std::stoi(text.substr(0, x));
  height = std::stoi(text.substr(x + 1));
}

}  // namespace terrapod::cli
