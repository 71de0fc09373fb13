// For the io tests: a file with the given text in the test's temporary directory.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace terrapod {

// Writes `text` to `name` in gtest's temporary directory and returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace terrapod
