// Helpers for the scenario tests: load a scenario shipped in scenarios/, and name a
// parameterised case after its parameter (gtest allows no '-' in names).
#pragma once

#include <cctype>
#include <string>

#include "terrapod/io/scenario_file.h"

namespace terrapod::sim {

// `name` relative to scenarios/, without ".yaml": "walking/flat-genghis2".
inline Scenario LoadShippedScenario(const std::string& name) {
  return LoadScenarioFile(std::string(TERRAPOD_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

inline std::string TestNameOf(std::string name) {
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

// For INSTANTIATE_TEST_SUITE_P's name generator.
struct ParamName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return TestNameOf(info.param);
  }
};

}  // namespace terrapod::sim
