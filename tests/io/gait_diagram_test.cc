#include "terrapod/io/gait_diagram.h"

#include <gtest/gtest.h>

#include "temp_file.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// two legs, ring 2-1, leg 1 steps between 0.1 and 0.3 s
constexpr const char* kLog =
    "time,leg1_phase,leg1_contact,leg2_phase,leg2_contact,token_2_1,token_1_2\n"
    "0.1,transfer,0,support,1,2,2\n"
    "0.2,transfer,0,support,1,2,2\n"
    "0.3,descend,0,support,1,1,1\n"
    "0.4,support,1,support,1,1,1\n";

TEST(GaitDiagram, ReadsPhasesContactsAndTheRingFromALog) {
  const GaitLog log = ReadGaitLog(WriteTemp("gait.csv", kLog));
  EXPECT_EQ(log.ring, (std::vector<int>{2, 1}));
  ASSERT_EQ(log.time.size(), 4u);
  EXPECT_EQ(log.phase[0][0], "transfer");
  EXPECT_EQ(log.phase[0][2], "descend");
  EXPECT_FALSE(log.contact[0][0]);
  EXPECT_TRUE(log.contact[1][0]);
}

TEST(GaitDiagram, DrawsARowPerLegInRingOrderWithTheStepInBlack) {
  const std::string svg = GaitDiagramSvg(ReadGaitLog(WriteTemp("gait.csv", kLog)), "t");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_LT(svg.find("leg 2"), svg.find("leg 1"));  // the ring's order, top down
  EXPECT_NE(svg.find("stroke=\"#000\" stroke-width=\"6\""), std::string::npos);  // the step
  EXPECT_NE(svg.find("stroke=\"#999\" stroke-width=\"6\""), std::string::npos);  // the descent
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);                    // on the ground
}

// Rule 1 by the ground truth: a red line between two ring neighbours' rows while both their
// feet are off the ground; none while one of them is down.
TEST(GaitDiagram, MarksTwoNeighboursOffTheGroundTogetherInRed) {
  const std::string calm = GaitDiagramSvg(ReadGaitLog(WriteTemp("gait.csv", kLog)), "t");
  EXPECT_EQ(calm.find("stroke=\"#d00\""), std::string::npos);
  constexpr const char* kBothOff =
      "time,leg1_phase,leg1_contact,leg2_phase,leg2_contact,token_2_1,token_1_2\n"
      "0.0,support,0,support,0,2,2\n"  // the release's drop: not marked
      "0.05,support,1,support,1,2,2\n"
      "0.1,transfer,0,support,1,2,2\n"
      "0.2,transfer,0,support,0,2,2\n"
      "0.3,descend,0,support,0,1,1\n"
      "0.4,support,1,support,1,1,1\n";
  const std::string svg = GaitDiagramSvg(ReadGaitLog(WriteTemp("gait.csv", kBothOff)), "t");
  const std::size_t red = svg.find("stroke=\"#d00\" stroke-width=\"3\"");
  ASSERT_NE(red, std::string::npos);
  EXPECT_EQ(svg.find("stroke=\"#d00\" stroke-width=\"3\"", red + 1), std::string::npos);  // one run
  // from 0.2 s to 0.4 s of the 0 to 0.4 s axis (x 60 to 980)
  EXPECT_NE(svg.find("x1=\"520\""), std::string::npos);
}

TEST(GaitDiagram, RejectsALogWithoutTheColumnsOrWithABadRow) {
  EXPECT_THROW(ReadGaitLog(WriteTemp("bad1.csv", "a,b\n1,2\n")), InputError);
  EXPECT_THROW(ReadGaitLog(WriteTemp("bad2.csv", "time,leg1_phase\n0.1\n")), InputError);
  EXPECT_THROW(ReadGaitLog(WriteTemp("bad3.csv", "time,leg1_phase\nx,support\n")), InputError);
  EXPECT_THROW(ReadGaitLog(WriteTemp("bad4.csv", "")), InputError);
}

}  // namespace
}  // namespace terrapod
