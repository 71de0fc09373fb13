// A scenario's `expect` map: each kind of measure and bound is read, `legs` is the robot's leg
// count, and every kind of bad input is stopped with one line naming the file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod {
namespace {

const std::string kHead = "name: e\nrobot: genghis2\nexpect:\n";  // the map starts on line 3

Scenario Parse(const std::string& expect) {
  return ParseScenarioYaml(kHead + expect, "test.yaml", "");
}

std::string RejectionOf(const std::string& expect) {
  try {
    Parse(expect);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioExpectations, EachMeasureAndBoundIsRead) {
  const Scenario s = Parse(
      "  fell: false\n"
      "  settled_time: {below: 5}\n"
      "  feet_down_at_end: {equals: legs}\n"
      "  foothold_searches.1: {at_least: 1}\n"
      "  skips: {at_most: 3}\n"
      "  displacement.y: {above: -0.05, below: 0.05}\n");
  ASSERT_EQ(s.expect.size(), 7u);
  EXPECT_EQ(s.expect[0].measure, "fell");
  EXPECT_EQ(s.expect[0].bound, Expectation::Bound::kEquals);
  EXPECT_EQ(s.expect[0].value, 0.0);
  EXPECT_EQ(s.expect[1].bound, Expectation::Bound::kBelow);
  EXPECT_EQ(s.expect[1].value, 5.0);
  EXPECT_EQ(s.expect[2].value, 6.0);  // genghis2's legs
  EXPECT_EQ(s.expect[3].field, "foothold_searches");
  EXPECT_EQ(s.expect[3].leg, 1);
  EXPECT_EQ(s.expect[3].bound, Expectation::Bound::kAtLeast);
  EXPECT_EQ(s.expect[4].leg, 0);  // the sum over the legs
  EXPECT_EQ(s.expect[4].bound, Expectation::Bound::kAtMost);
  EXPECT_EQ(s.expect[5].axis, 1);
  EXPECT_EQ(s.expect[5].bound, Expectation::Bound::kAbove);
  EXPECT_EQ(s.expect[6].bound, Expectation::Bound::kBelow);
  EXPECT_EQ(Describe(s.expect[1]), "settled_time below 5");
  EXPECT_EQ(Describe(s.expect[0]), "fell false");
}

TEST(ScenarioExpectations, AScenarioWithoutThemHasNone) {
  EXPECT_TRUE(ParseScenarioYaml("name: e\nrobot: genghis2\n", "test.yaml", "").expect.empty());
}

TEST(ScenarioExpectationsReject, AnythingNotUnderstoodOnOneLineNamingTheField) {
  const struct {
    std::string expect, field;
  } cases[] = {
      {"  3\n", "expect"},
      {"  setled_time: {below: 5}\n", "expect.setled_time"},
      {"  settled_time: 5\n", "expect.settled_time"},
      {"  settled_time: {}\n", "expect.settled_time"},
      {"  settled_time: {under: 5}\n", "expect.settled_time.under"},
      {"  settled_time: {below: soon}\n", "expect.settled_time.below"},
      {"  settled_time: {below: [1, 2]}\n", "expect.settled_time.below"},
      {"  fell: maybe\n", "expect.fell"},
      {"  fell: {equals: 0}\n", "expect.fell"},
      {"  foothold_searches.7: {at_least: 1}\n", "expect.foothold_searches.7"},
      {"  foothold_searches.0: {at_least: 1}\n", "expect.foothold_searches.0"},
      {"  foothold_searches.x: {at_least: 1}\n", "expect.foothold_searches.x"},
      {"  displacement: {below: 1}\n", "expect.displacement"},
      {"  displacement.z: {below: 1}\n", "expect.displacement.z"},
      {"  settled_time.1: {below: 5}\n", "expect.settled_time.1"},
  };
  for (const auto& c : cases) {
    const std::string message = RejectionOf(c.expect);
    const int line = c.field == "expect" ? 3 : 4;
    const std::string prefix = "test.yaml:" + std::to_string(line) + ": " + c.field + ": expected ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << c.expect << " gave: " << message;
    EXPECT_NE(message.find(", got "), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace terrapod
