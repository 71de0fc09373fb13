// Variants of a scenario: copies of its file with some fields set to other values, for the
// held-out style runs every controller change should survive (other heights, seeds,
// placements). `terrapod sweep` writes them; `terrapod bench DIR --starts N` runs them.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

// One field to vary: a dotted path into the scenario's YAML (map keys and list indices, as in
// `seed`, `terrain.0.depth`, `start.x`) and the values it takes.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// "KEY=V1,V2,..." -> axis; throws InputError naming `option` for anything else.
SweepAxis ParseSweepAxis(const std::string& option, const std::string& spec);

// The most variants one sweep writes.
inline constexpr int kMaxSweepVariants = 10000;

// Writes one file into out_dir for every combination of the axes' values: the scenario with
// those fields set (missing map keys are added, list indices must exist), its `name` the new
// file's stem (STEM_KEY-VALUE_...), a robot given as a file made absolute. Each file is read
// back as a scenario, so a value out of range is an InputError naming the file and field; more
// than kMaxSweepVariants combinations are an InputError before anything is written.
// Returns the paths written, in order.
std::vector<std::string> WriteScenarioSweep(const std::string& scenario_file,
                                            const std::vector<SweepAxis>& axes,
                                            const std::string& out_dir);

}  // namespace terrapod
