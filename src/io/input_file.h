// Reading an input file whole, for the io loaders: a missing, unreadable or directory path is an
// InputError naming it.
#pragma once

#include <string>

namespace terrapod {

std::string ReadInputFile(const std::string& path);

}  // namespace terrapod
