#include "terrapod/io/sensing_report.h"

#include <gtest/gtest.h>

#include "temp_file.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// two legs, five ticks: leg 1 read loaded twice (once with the foot in the air), unloaded once
// with the foot down, unknown twice; leg 2 loaded throughout, its foot down, held supporting
constexpr const char* kLog =
    "time,leg1_phase,leg1_contact,leg1_support,leg2_phase,leg2_contact,leg2_support\n"
    "0.01,support,1,loaded,support,1,loaded\n"
    "0.02,support,0,loaded,support,1,loaded\n"
    "0.03,descend,1,unloaded,support,1,loaded\n"
    "0.04,support,1,unknown,support,1,loaded\n"
    "0.05,descend,0,unknown,support,1,loaded\n";

TEST(SensingReport, CountsEachReadingAgainstTheGroundTruth) {
  const SensingReport report = ReadSensingReport(WriteTemp("sensing.csv", kLog));
  ASSERT_EQ(report.legs.size(), 2u);
  const SensingCounts& leg1 = report.legs[0];
  EXPECT_EQ(leg1.ticks, 5);
  EXPECT_EQ(leg1.loaded_on, 1);
  EXPECT_EQ(leg1.loaded_off, 1);
  EXPECT_EQ(leg1.unloaded_on, 1);
  EXPECT_EQ(leg1.unloaded_off, 0);
  EXPECT_EQ(leg1.unknown_on, 1);
  EXPECT_EQ(leg1.unknown_off, 1);
  EXPECT_EQ(leg1.supporting, 3);
  EXPECT_EQ(leg1.supporting_off, 1);
  EXPECT_EQ(report.legs[1].loaded_on, 5);
  EXPECT_EQ(report.all.ticks, 10);
  EXPECT_EQ(report.all.loaded_on, 6);
  EXPECT_EQ(report.all.supporting, 8);
}

TEST(SensingReport, PrintsTheSharesPerLegAndForAll) {
  const std::string text = FormatSensingReport(ReadSensingReport(WriteTemp("sensing.csv", kLog)));
  // leg 1: 40% loaded, 20% unloaded, 40% unknown; half its loaded readings false, all of its
  // unloaded ones; a third of its supporting ticks off the ground
  // (the log has no link contact columns: "-" for the legs on a link)
  EXPECT_NE(text.find("1            5    40.0%     20.0%    40.0%         50.0%          -"
                      "          100.0%        33.3%"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("all         10    70.0%"), std::string::npos) << text;
}

// one leg, four ticks read loaded: the foot down, then off the ground three times, twice of
// them with the leg resting on a link (its shin)
constexpr const char* kLinkLog =
    "time,leg1_phase,leg1_contact,leg1_support,leg1_link_contact\n"
    "0.01,support,1,loaded,0\n"
    "0.02,support,0,loaded,1\n"
    "0.03,support,0,loaded,0\n"
    "0.04,support,0,loaded,1\n";

TEST(SensingReport, CountsTheFalseLoadedReadingsOfALegOnALink) {
  const SensingReport report = ReadSensingReport(WriteTemp("link.csv", kLinkLog));
  const SensingCounts& leg1 = report.legs[0];
  EXPECT_TRUE(leg1.has_link_contact);
  EXPECT_EQ(leg1.loaded_off, 3);
  EXPECT_EQ(leg1.loaded_off_on_link, 2);
  const std::string text = FormatSensingReport(report);
  EXPECT_NE(text.find("75.0%      66.7%"), std::string::npos) << text;
  // a link contact cell that is not 0 or 1 is named
  try {
    ReadSensingReport(WriteTemp("badlink.csv",
                                "time,leg1_phase,leg1_contact,leg1_support,leg1_link_contact\n"
                                "0.1,support,0,loaded,yes\n"));
    FAIL() << "a bad link contact was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 2, leg1_link_contact"), std::string::npos)
        << e.what();
  }
}

TEST(SensingReport, RejectsALogWithoutTheColumnsOrWithABadCell) {
  // an older log, before the support column
  EXPECT_THROW(
      ReadSensingReport(WriteTemp("old.csv", "time,leg1_phase,leg1_contact\n0.1,support,1\n")),
      InputError);
  EXPECT_THROW(ReadSensingReport(WriteTemp("nocontact.csv",
                                           "time,leg1_phase,leg1_support\n0.1,support,loaded\n")),
               InputError);
  try {
    ReadSensingReport(WriteTemp("bad.csv",
                                "time,leg1_phase,leg1_contact,leg1_support\n"
                                "0.1,support,1,loaded\n0.2,support,1,heavy\n"));
    FAIL() << "a bad reading was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 3, leg1_support"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadSensingReport(WriteTemp("short.csv",
                                           "time,leg1_phase,leg1_contact,leg1_support\n"
                                           "0.1,support,1\n")),
               InputError);
  EXPECT_THROW(
      ReadSensingReport(WriteTemp("empty.csv", "time,leg1_phase,leg1_contact,leg1_support\n")),
      InputError);
}

}  // namespace
}  // namespace terrapod
