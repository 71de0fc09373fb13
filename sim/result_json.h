// The result of a run as JSON (the fields of docs/results.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

nlohmann::json ToJson(const RunResult& result);

// Writes `json` to `path`; throws InputError naming the file if it cannot.
void WriteJson(const nlohmann::json& json, const std::string& path);

}  // namespace terrapod::sim
