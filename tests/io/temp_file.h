// For the io tests: a file with the given text in the test's temporary directory.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace terrapod {

// Writes `text` to `name` in a folder of gtest's temporary directory of the running test's own,
// so that tests run side by side (ctest -j) do not write one another's files, and returns its
// path.
inline std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string folder = ::testing::TempDir();
  if (const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info()) {
    const std::string id = std::string(test->test_suite_name()) + "." + test->name();
    for (char c : id) folder += c == '/' ? '_' : c;  // a parameterised suite's name has '/'
    folder += "/";
    std::filesystem::create_directories(folder);
  }
  const std::string path = folder + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace terrapod
