// The per-tick CSV log (`terrapod run --log`): its columns line up, and what it says of the feet
// and of the body biases agrees with the terrain the robot stands on.
#include "sim/tick_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shipped_scenario.h"
#include "sim/scenario_runner.h"
#include "terrapod/io/csv_table.h"
#include "terrapod/io/leg_events.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/io/sensing_report.h"

namespace terrapod::sim {
namespace {

// Standing across a 15 degree slope: at the end every foot is read as loaded, touches the ground
// and lies on the slope's surface (its tip's centre a foot radius above it), and slope adaptation
// has shifted the body uphill while nothing touches the body. The sensing report reads the log.
TEST(TickLog, SaysWhereTheFeetAreWhatTheLevelReadsAndHowTheBodyIsBiased) {
  const Scenario scenario = LoadShippedScenario("terrain-adaptation/slope15-on-genghis2");
  const std::string path = ::testing::TempDir() + "tick_log_test.csv";
  const RobotModel robot = LoadRobotFile(scenario.robot_file);
  {
    TickLog log(path, robot);
    RunScenario(scenario, [&](const TickView& tick) { log.Write(tick); });
  }
  const CsvTable table = ReadCsvTable(path);  // every row as many cells as the header
  for (const char* name :
       {"leg1_support", "leg6_foot_x", "leg6_foot_z", "leg1_mode", "leg6_search", "leg6_foothold",
        "leg6_link_contact", "slope_bias_x", "obstacle_bias_z", "extreme_bias_roll", "token_1_3"}) {
    EXPECT_GE(table.Column(name), 0) << name;
  }
  EXPECT_EQ(table.header.back(), "token_2_1");  // the tokens stay last
  const int rows = static_cast<int>(table.rows.size());
  ASSERT_EQ(rows, static_cast<int>(std::lround(scenario.duration / 0.01)));
  const std::vector<std::string>& last = table.rows.back();
  auto cell = [&](const std::string& name) { return last.at(table.RequireColumn(name, name)); };
  auto value = [&](const std::string& name) { return std::stod(cell(name)); };

  const double slope_start = -1.0, angle = 15.0 * M_PI / 180.0;
  for (int i = 1; i <= robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i - 1];
    const double foot_radius = leg.links[leg.joint_count - 1].radius;
    const std::string l = "leg" + std::to_string(i) + "_";
    EXPECT_EQ(cell(l + "support"), "loaded") << l;
    EXPECT_EQ(cell(l + "contact"), "1") << l;
    // standing: held on the ground by the terrain level, no search, no foothold stepped onto,
    // and the leg on its foot, not on a link
    EXPECT_EQ(cell(l + "mode"), "support") << l;
    EXPECT_EQ(cell(l + "search"), "0") << l;
    EXPECT_EQ(cell(l + "foothold"), "-") << l;
    EXPECT_EQ(cell(l + "link_contact"), "0") << l;
    const double surface = (value(l + "foot_x") - slope_start) * std::tan(angle);
    EXPECT_NEAR(value(l + "foot_z"), surface + foot_radius / std::cos(angle), 0.01) << l;
  }
  EXPECT_GT(value("slope_bias_x"), 0.005);  // uphill is ahead: the body moves forward
  for (const char* dof : {"x", "y", "z", "yaw", "pitch", "roll"}) {
    EXPECT_EQ(value(std::string("obstacle_bias_") + dof), 0.0) << dof;
  }

  // the sensing report of the same log (terrapod sensing): standing, a foot read as loaded is
  // on the ground (under 1% of loaded readings otherwise), and most readings are loaded
  const SensingReport sensing = ReadSensingReport(path);
  const long loaded = sensing.all.loaded_on + sensing.all.loaded_off;
  EXPECT_EQ(sensing.all.ticks, rows * robot.leg_count);
  EXPECT_LT(sensing.all.loaded_off, 0.01 * loaded);
  EXPECT_GT(loaded, sensing.all.ticks / 2);
}

// A box's edge under genghis2's middle left shin (the box 6 cm high, its edge 1.5 cm inside the
// reference foot's line): ground accommodation lowers the leg until its joint loads read
// support, which the shin on the edge gives before the foot reaches the floor. The log says so
// (the leg on a link, its foot off the ground), and so does the sensing report: every false
// loaded reading of that leg is the shin. The other feet are down. The load sensing cannot tell
// a shin from a foot (docs/walking-experiments.md, "Twenty-ninth session").
TEST(TickLog, SaysWhenALegRestsOnALinkInsteadOfItsFoot) {
  Scenario scenario = LoadShippedScenario("terrain-adaptation/step-under-leg-genghis2");
  scenario.duration = 8.0;
  ASSERT_EQ(scenario.terrain.size(), 1u);
  scenario.terrain[0].center = Eigen::Vector2d(0.0, 0.085);
  scenario.terrain[0].size = Eigen::Vector2d(0.10, 0.10);
  scenario.terrain[0].height = 0.06;
  const std::string path = ::testing::TempDir() + "tick_log_link_test.csv";
  {
    TickLog log(path, LoadRobotFile(scenario.robot_file));
    RunScenario(scenario, [&](const TickView& tick) { log.Write(tick); });
  }
  const CsvTable table = ReadCsvTable(path);
  const std::vector<std::string>& last = table.rows.back();
  auto cell = [&](const std::string& name) { return last.at(table.RequireColumn(name, name)); };
  for (int i = 1; i <= 6; ++i) {
    const std::string l = "leg" + std::to_string(i) + "_";
    EXPECT_EQ(cell(l + "support"), "loaded") << l;
    EXPECT_EQ(cell(l + "contact"), i == 3 ? "0" : "1") << l;
    EXPECT_EQ(cell(l + "link_contact"), i == 3 ? "1" : "0") << l;
  }
  const SensingCounts& middle_left = ReadSensingReport(path).legs[2];
  ASSERT_TRUE(middle_left.has_link_contact);
  EXPECT_GT(middle_left.loaded_off, 300);  // most of the 8 s
  EXPECT_EQ(middle_left.loaded_off_on_link, middle_left.loaded_off);
  // and the event list (terrapod events) says how long it rested there, the others not at all
  const LegEvents events = ReadLegEvents(path);
  for (int i = 0; i < 6; ++i) {
    if (i == 2) {
      EXPECT_GT(events.per_leg[i].on_link, 3.0);
    } else {
      EXPECT_EQ(events.per_leg[i].on_link, 0.0) << "leg " << i + 1;
    }
  }
}

// Walking on smooth ground, the event list of the log counts each leg's steps as the movement
// level does, and lists a landing for every lift but perhaps the last.
TEST(TickLog, ItsEventsCountTheStepsOfAWalk) {
  Scenario scenario = LoadShippedScenario("walking/flat-genghis2");
  scenario.duration = 10.0;
  const std::string path = ::testing::TempDir() + "tick_log_walk_test.csv";
  std::array<int, kMaxLegs> steps{};
  {
    TickLog log(path, LoadRobotFile(scenario.robot_file));
    RunScenario(scenario, [&](const TickView& tick) {
      log.Write(tick);
      steps = tick.state.steps;
    });
  }
  const LegEvents events = ReadLegEvents(path);
  ASSERT_EQ(events.per_leg.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_GE(steps[i], 3) << "leg " << i + 1;
    EXPECT_EQ(events.per_leg[i].steps, steps[i]) << "leg " << i + 1;
    int lifts = 0, landings = 0;
    for (const LegEvent& e : events.events) {
      if (e.leg != i + 1) continue;
      lifts += e.what == "lifts for a step";
      landings += e.what.rfind("down", 0) == 0;
    }
    EXPECT_GE(landings, lifts - 1) << "leg " << i + 1;
    EXPECT_LE(landings, lifts) << "leg " << i + 1;
  }
}

// At a wall, the driving module on: the log shows the whiskers touching, the driving module
// leaving its cruise, and the command it executed slower than the one given.
TEST(TickLog, SaysWhatTheDrivingModuleReadAndDid) {
  Scenario scenario = LoadShippedScenario("driving/wall-hexapod3");
  scenario.duration = 30.0;
  const std::string path = ::testing::TempDir() + "tick_log_drive_test.csv";
  {
    TickLog log(path, LoadRobotFile(scenario.robot_file));
    RunScenario(scenario, [&](const TickView& tick) { log.Write(tick); });
  }
  const CsvTable table = ReadCsvTable(path);
  auto column = [&](const char* name) { return table.RequireColumn(name, name); };
  const int given = column("command_speed"), driven = column("driven_speed");
  const int mode = column("drive_mode"), left = column("whisker_left");
  const int right = column("whisker_right");
  int touching = 0, not_cruising = 0, slowed = 0;
  for (const std::vector<std::string>& row : table.rows) {
    touching += row[left] == "1" || row[right] == "1";
    not_cruising += row[mode] != "cruise";
    slowed += std::stod(row[driven]) < std::stod(row[given]) - 0.1;
    EXPECT_EQ(std::stod(row[given]), 1.0);  // the scenario's command throughout
  }
  EXPECT_GT(touching, 0);
  EXPECT_GT(not_cruising, 0);
  EXPECT_GT(slowed, 0);
  EXPECT_EQ(table.header.back(), "token_2_1");
}

}  // namespace
}  // namespace terrapod::sim
