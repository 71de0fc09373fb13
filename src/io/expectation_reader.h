// Reading a scenario's `expect` map (io/expectation.h), for the scenario loader.
#pragma once

#include <vector>

#include "terrapod/io/expectation.h"
#include "yaml_reader.h"

namespace terrapod {

// The expectations of an `expect` map, in file order (a measure with two bounds gives two).
// Anything not understood throws InputError naming the file, the line and the field.
std::vector<Expectation> ReadExpectations(const YamlReader& map, int leg_count);

}  // namespace terrapod
