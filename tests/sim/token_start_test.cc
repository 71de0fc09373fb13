// Configured initial token distributions (scenario movement.start_token_holders), on flat
// ground with hexapod3: a start of winding n - 2 gives a single step running round the ring
// instead of the tripod gait, and from an arbitrary start of zero winding the tripod emerges.
#include <gtest/gtest.h>

#include <algorithm>

#include "shipped_scenario.h"
#include "sim/scenario_runner.h"
#include "step_starts.h"
#include "tripod_fraction.h"

namespace terrapod::sim {
namespace {

int LegsOffSupport(const TickView& tick) {
  int off = 0;
  for (int i = 0; i < tick.frame.leg_count; ++i) off += tick.state.phase[i] != LegPhase::kSupport;
  return off;
}

// Winding +4: leg 2 alone holds both its tokens, and each step hands the pair on to the leg
// before it on the ring 1-3-5-6-4-2. The robot walks forward one leg at a time, with no tripod
// at all, where the default start (flat-hexapod3) walks a tripod gait.
TEST(TokenStart, AStartOfWindingNMinus2StepsOneLegAtATimeRoundTheRing) {
  RunResult tripod_run, wave_run;
  const double tripod = TripodFraction(LoadShippedScenario("walking/flat-hexapod3"), &tripod_run);
  StepStarts starts;
  int winding = 0;
  long ticks = 0, ticks_two_off = 0;
  const double wave = TripodFraction(LoadShippedScenario("walking/wave-start-hexapod3"), &wave_run,
                                     [&](const TickView& tick) {
                                       starts.Record(tick);
                                       winding = tick.state.movement.ring.Winding();
                                       ++ticks;
                                       ticks_two_off += LegsOffSupport(tick) >= 2;
                                     });
  RecordProperty("tripod_fraction_default_start", std::to_string(tripod));
  RecordProperty("tripod_fraction_wave_start", std::to_string(wave));
  RecordProperty("steps", std::to_string(starts.count()));
  RecordProperty("x_cm", std::to_string(wave_run.metrics.displacement.x() * 100));
  RecordProperty("rule1_violations", std::to_string(wave_run.metrics.rule1_violations));
  EXPECT_FALSE(wave_run.metrics.fell);
  EXPECT_GT(wave_run.metrics.displacement.x(), 0.2);
  EXPECT_GE(tripod, 0.8);
  EXPECT_LE(wave, 0.05);
  EXPECT_GE(starts.count(), 24);                   // four rounds at least
  EXPECT_TRUE(starts.Follow({1, 3, 5, 4, 2, 0}));  // legs 2, 4, 6, 5, 3, 1
  EXPECT_EQ(winding, 4);                           // no step changes it
  EXPECT_LT(ticks_two_off, ticks / 20) << "more than one leg off its support";
}

// Legs 2 and 5 start holding both their tokens (winding 0, but not a tripod): the tripod gait
// emerges, as the paper says it does from an arbitrary start.
TEST(TokenStart, FromAnArbitraryStartOfZeroWindingATripodEmerges) {
  RunResult r;
  StepStarts starts;
  int winding = 1;
  const double fraction = TripodFraction(LoadShippedScenario("walking/zero-winding-start-hexapod3"),
                                         &r, [&](const TickView& tick) {
                                           starts.Record(tick);
                                           winding = tick.state.movement.ring.Winding();
                                         });
  RecordProperty("tripod_fraction", std::to_string(fraction));
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_EQ(winding, 0);
  ASSERT_FALSE(starts.ticks().empty());
  EXPECT_EQ(starts.ticks().front(), (std::vector<int>{1, 4})) << "the first steps: legs 2 and 5";
  EXPECT_GE(fraction, 0.8);
}

}  // namespace
}  // namespace terrapod::sim
