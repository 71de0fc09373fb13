// The tripod fraction of a scenario run (docs/walking-experiments.md): the fraction of steps
// taken in tripod groups. A leg's step (the time it is off support) counts when both other legs
// of its tripod (every other leg round the ring) are off support during it too.
#pragma once

#include <array>
#include <vector>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

// Runs `scenario` (its result into `result`) and returns its tripod fraction; `also`, if given,
// watches every tick too.
inline double TripodFraction(const Scenario& scenario, RunResult* result,
                             const TickObserver& also = {}) {
  struct Interval {
    double from, to;
  };
  std::vector<std::vector<Interval>> steps(kMaxLegs);
  std::array<double, kMaxLegs> since{};
  since.fill(-1.0);
  std::array<int, kMaxLegs> ring{};
  int n = 0;
  *result = RunScenario(scenario, [&](const TickView& tick) {
    if (also) also(tick);
    const RobotModel& robot = tick.world.robot();
    n = robot.leg_count;
    ring = robot.neighbour_ring;
    for (int i = 0; i < n; ++i) {
      const bool off = tick.state.phase[i] != LegPhase::kSupport;
      if (off && since[i] < 0) since[i] = tick.t;
      if (!off && since[i] >= 0) {
        steps[i].push_back({since[i], tick.t});
        since[i] = -1.0;
      }
    }
  });
  int total = 0, in_tripod = 0;
  for (int k = 0; k < n; ++k) {
    const int leg = ring[k];
    for (const Interval& s : steps[leg]) {
      ++total;
      bool all = true;
      for (int other = (k + 2) % n; other != k; other = (other + 2) % n) {
        bool overlaps = false;
        for (const Interval& o : steps[ring[other]]) overlaps |= o.from < s.to && s.from < o.to;
        all &= overlaps;
      }
      in_tripod += all;
    }
  }
  return total > 0 ? static_cast<double>(in_tripod) / total : 0.0;
}

}  // namespace terrapod::sim
