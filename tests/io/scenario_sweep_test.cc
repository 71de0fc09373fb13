#include "terrapod/io/scenario_sweep.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "temp_file.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod {
namespace {

namespace fs = std::filesystem;

const char* kHole = R"(name: hole
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.15, 0.15], size: [0.10, 0.10], depth: 0.08}
goal: none
)";

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  fs::remove_all(dir);
  return dir;
}

TEST(ScenarioSweep, WritesEveryCombinationWithTheFieldsSet) {
  const std::string file = WriteTemp("sweep-hole.yaml", kHole);
  const std::string dir = FreshDir("sweep-out");
  const std::vector<std::string> written = WriteScenarioSweep(
      file, {{"terrain.0.depth", {"0.06", "0.07"}}, {"start.x", {"0.01", "-0.01"}}}, dir);
  ASSERT_EQ(written.size(), 4u);
  EXPECT_EQ(fs::path(written[1]).filename(), "sweep-hole_terrain.0.depth-0.06_start.x--0.01.yaml");
  const double depths[] = {0.06, 0.06, 0.07, 0.07};
  const double xs[] = {0.01, -0.01, 0.01, -0.01};
  for (std::size_t k = 0; k < written.size(); ++k) {
    const Scenario s = LoadScenarioFile(written[k]);
    EXPECT_DOUBLE_EQ(s.terrain.at(0).depth, depths[k]);
    EXPECT_DOUBLE_EQ(s.start_x, xs[k]);
    EXPECT_EQ(s.name, fs::path(written[k]).stem().string());
    EXPECT_DOUBLE_EQ(s.duration, 15.0);  // the rest as it was
  }
}

TEST(ScenarioSweep, ARobotGivenAsAFileIsStillFoundFromTheNewFolder) {
  const fs::path robot = fs::path(TERRAPOD_SOURCE_DIR) / "robots" / "genghis2.yaml";
  const fs::path here = fs::path(WriteTemp("sweep-robot.yaml", "")).parent_path();  // its folder
  std::string text = kHole;
  text.replace(text.find("genghis2"), 8, fs::relative(robot, here).string());
  const std::string file = WriteTemp("sweep-robot.yaml", text);
  const std::vector<std::string> written =
      WriteScenarioSweep(file, {{"seed", {"4"}}}, FreshDir("sweep-robot-out/deeper"));
  ASSERT_EQ(written.size(), 1u);
  const Scenario s = LoadScenarioFile(written[0]);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_TRUE(fs::equivalent(s.robot_file, robot));
}

TEST(ScenarioSweep, AnIndexPastTheListIsRefusedNamingTheField) {
  const std::string file = WriteTemp("sweep-index.yaml", kHole);
  try {
    WriteScenarioSweep(file, {{"terrain.2.depth", {"0.05"}}}, FreshDir("sweep-index-out"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain.2: expected an index below 1"), std::string::npos)
        << e.what();
  }
  // too long to be an index at all: bad input too, not an internal failure
  EXPECT_THROW(WriteScenarioSweep(file, {{"terrain.99999999999999999999.depth", {"0.05"}}},
                                  FreshDir("sweep-index-out")),
               InputError);
}

TEST(ScenarioSweep, AValueTheScenarioRefusesNamesTheVariantAndLeavesNoFile) {
  const std::string file = WriteTemp("sweep-range.yaml", kHole);
  const std::string dir = FreshDir("sweep-range-out");
  try {
    WriteScenarioSweep(file, {{"terrain.0.depth", {"0.05", "-1"}}}, dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sweep-range_terrain.0.depth--1.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("depth"), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::exists(dir + "/sweep-range_terrain.0.depth-0.05.yaml"));
  EXPECT_FALSE(fs::exists(dir + "/sweep-range_terrain.0.depth--1.yaml"));
}

// 200 x 200 combinations: refused before a file is written
TEST(ScenarioSweep, ACrossProductOfMoreThanTenThousandIsRefused) {
  const std::string file = WriteTemp("sweep-hole.yaml", kHole);
  const std::string dir = FreshDir("sweep-huge");
  std::vector<std::string> values;
  for (int k = 0; k < 200; ++k) values.push_back(std::to_string(0.05 + 0.0001 * k));
  try {
    WriteScenarioSweep(file, {{"terrain.0.depth", values}, {"start.x", values}}, dir);
    ADD_FAILURE() << "wrote 40000 variants";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000 combinations in all, got 40000"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(WriteScenarioSweep(file, {{"terrain.0.depth", values}}, dir).size(), 200u);
}

TEST(ScenarioSweep, ParsesKeyEqualsValuesAndRefusesAnythingElse) {
  const SweepAxis axis = ParseSweepAxis("--set", "terrain.0.height=0.1,0.12");
  EXPECT_EQ(axis.key, "terrain.0.height");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"0.1", "0.12"}));
  for (const char* bad : {"seed", "=1", "seed=", "seed=1,,2", ".seed=1", "a..b=1"}) {
    EXPECT_THROW(ParseSweepAxis("--set", bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace terrapod
