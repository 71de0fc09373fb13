#include "terrapod/io/leg_events.h"

#include <gtest/gtest.h>

#include "temp_file.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// One leg, ticks of 0.1 s: a step onto a foothold watched for sinking, which fails; the lift
// back, blocked and skipped, and the landing; a foothold search found at its second position;
// a rest on a link for 0.3 s; and the driving module's turn to back off.
constexpr const char* kHeader =
    "time,leg1_phase,leg1_contact,leg1_foot_x,leg1_foot_y,leg1_foot_z,leg1_mode,leg1_search,"
    "leg1_foothold,leg1_link_contact,drive_mode\n";
constexpr const char* kRows =
    "0.1,support,1,0.10,0.15,0.006,support,0,-,0,cruise\n"
    "0.2,lift,0,0.10,0.15,0.020,shift,0,-,0,cruise\n"
    "0.3,transfer,0,0.13,0.15,0.030,shift,0,-,0,cruise\n"
    "0.4,descend,0,0.16,0.15,0.010,descend,0,-,0,cruise\n"
    "0.5,support,1,0.16,0.15,0.006,support,0,watched,0,cruise\n"
    "0.6,search,1,0.16,0.15,-0.030,failed,0,lift_back,0,cruise\n"
    "0.7,lift,0,0.16,0.15,-0.010,shift,0,-,0,cruise\n"
    "0.8,skip,0,0.15,0.15,0.010,shift,0,-,0,cruise\n"
    "0.9,descend,0,0.10,0.15,0.010,descend,0,-,0,cruise\n"
    "1.0,support,1,0.10,0.15,0.006,support,0,-,0,cruise\n"
    "1.1,descend,1,0.10,0.15,0.006,descend,0,-,0,cruise\n"  // accommodation: not an event
    "1.2,support,1,0.10,0.15,0.006,support,0,-,0,cruise\n"
    "1.3,lift,0,0.10,0.15,0.020,shift,0,-,0,cruise\n"
    "1.4,search,0,0.16,0.15,-0.020,search,1,-,0,cruise\n"
    "1.5,search,0,0.18,0.15,-0.020,search,2,-,0,back-off\n"
    "1.6,support,1,0.18,0.15,0.006,support,0,trial,0,back-off\n"
    "1.7,support,0,0.18,0.15,0.016,support,0,-,1,back-off\n"
    "1.8,support,0,0.18,0.15,0.016,support,0,-,1,back-off\n"
    "1.9,support,0,0.18,0.15,0.016,support,0,-,1,back-off\n"
    "2.0,support,1,0.18,0.15,0.006,support,0,-,0,back-off\n";

TEST(LegEvents, ListsWhatTheLegDidFromItsLog) {
  const LegEvents log = ReadLegEvents(WriteTemp("events.csv", std::string(kHeader) + kRows));
  std::vector<std::string> what;
  for (const LegEvent& e : log.events) what.push_back(e.what);
  const std::vector<std::string> expected = {
      "lifts for a step",
      "down, watched for sinking",
      "foothold failed (it sank, or failed its trial)",
      "lifted back toward its last foothold",
      "skips: its move is blocked",
      "down",
      "lifts for a step",
      "searches: no ground at the bottom of its reach",
      "driving: cruise -> back-off",
      "down at search position 2, on trial (lower than its last foothold)",
      "rests on a link, foot off the ground, 0.30 s",
  };
  EXPECT_EQ(what, expected);
  EXPECT_DOUBLE_EQ(log.events.front().time, 0.2);
  EXPECT_DOUBLE_EQ(log.events.back().time, 1.7);  // the rest is listed where it began
  EXPECT_DOUBLE_EQ(log.events[2].x, 0.16);        // the failed foothold, where the foot was
  EXPECT_DOUBLE_EQ(log.events[2].z, -0.030);
  ASSERT_EQ(log.per_leg.size(), 1u);
  const LegSummary& leg1 = log.per_leg[0];
  EXPECT_EQ(leg1.steps, 2);
  EXPECT_EQ(leg1.lifts_back, 1);
  EXPECT_EQ(leg1.footholds_failed, 1);
  EXPECT_EQ(leg1.skips, 1);
  EXPECT_EQ(leg1.searches, 1);
  EXPECT_EQ(leg1.searches_failed, 0);
  EXPECT_NEAR(leg1.on_link, 0.3, 1e-9);

  const std::string text = FormatLegEvents(log);
  EXPECT_NE(text.find("   0.60    1  foothold failed"), std::string::npos) << text;
  EXPECT_NE(text.find("   1.50    -  driving: cruise -> back-off"), std::string::npos) << text;
  EXPECT_NE(text.find("  1      2           1         1                0                 1      1"
                      "           0.30"),
            std::string::npos)
      << text;
}

TEST(LegEvents, CountsASearchThatFoundNoGround) {
  const LegEvents log = ReadLegEvents(
      WriteTemp("failed.csv", std::string(kHeader) + "0.1,support,1,0,0,0,support,0,-,0,cruise\n"
                                                     "0.2,search,0,0,0,0,search,1,-,0,cruise\n"
                                                     "0.3,search,0,0,0,0,search,2,-,0,cruise\n"
                                                     "0.4,search,0,0,0,0,failed,0,-,0,cruise\n"
                                                     "0.5,lift,0,0,0,0,shift,0,-,0,cruise\n"));
  ASSERT_EQ(log.events.size(), 3u);
  EXPECT_EQ(log.events[1].what, "search failed after 2 positions");
  EXPECT_EQ(log.events[2].what, "lifted back toward its last foothold");
  EXPECT_EQ(log.per_leg[0].searches_failed, 1);
}

TEST(LegEvents, RejectsALogWithoutTheTerrainColumnsOrWithABadCell) {
  // a log of before the terrain level's columns: named, with the column it lacks
  try {
    ReadLegEvents(WriteTemp("old.csv", "time,leg1_phase,leg1_contact\n0.1,support,1\n"));
    FAIL() << "an old log was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leg1_mode"), std::string::npos) << e.what();
  }
  try {
    ReadLegEvents(WriteTemp("bad.csv", std::string(kHeader) +
                                           "0.1,support,1,0,0,0,support,0,-,0,cruise\n"
                                           "0.2,support,1,0,0,0,support,two,-,0,cruise\n"));
    FAIL() << "a bad search position was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 3, leg1_search"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      ReadLegEvents(WriteTemp(
          "link.csv", std::string(kHeader) + "0.1,support,1,0,0,0,support,0,-,yes,cruise\n")),
      InputError);
  EXPECT_THROW(ReadLegEvents(WriteTemp("empty.csv", kHeader)), InputError);
}

}  // namespace
}  // namespace terrapod
