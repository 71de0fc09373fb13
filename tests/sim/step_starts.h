// The steps a scenario run starts, tick by tick, read from the movement level's step counts
// (a step counts when it lifts; a leg passing its tokens on without lifting does not).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "sim/scenario_runner.h"

namespace terrapod::sim {

class StepStarts {
 public:
  // After each tick: the legs whose step count rose.
  void Record(const TickView& tick) {
    std::vector<int> started;
    for (int i = 0; i < tick.frame.leg_count; ++i) {
      if (tick.state.steps[i] > last_[i]) started.push_back(i);
      last_[i] = tick.state.steps[i];
    }
    if (!started.empty()) ticks_.push_back(started);
  }

  // Per tick with a start, its legs (0-based) in increasing order.
  const std::vector<std::vector<int>>& ticks() const { return ticks_; }

  int count() const {
    int n = 0;
    for (const std::vector<int>& t : ticks_) n += static_cast<int>(t.size());
    return n;
  }

  // Success if the steps follow `order` (0-based legs, repeated from its first entry): the legs
  // that start in one tick are the next entries of the order, in any order among themselves.
  ::testing::AssertionResult Follow(const std::vector<int>& order) const {
    std::size_t next = 0;
    for (std::size_t t = 0; t < ticks_.size(); ++t) {
      std::vector<int> expected;
      for (std::size_t k = 0; k < ticks_[t].size(); ++k) {
        expected.push_back(order[next++ % order.size()]);
      }
      std::sort(expected.begin(), expected.end());
      if (expected != ticks_[t]) {
        return ::testing::AssertionFailure()
               << "start " << next - ticks_[t].size() + 1 << ": legs " << Text(ticks_[t])
               << " stepped, legs " << Text(expected) << " were due";
      }
    }
    return ::testing::AssertionSuccess() << count() << " steps in order";
  }

 private:
  static std::string Text(const std::vector<int>& legs) {
    std::string text;
    for (int leg : legs) text += (text.empty() ? "" : " ") + std::to_string(leg + 1);
    return text;
  }

  std::array<int, kMaxLegs> last_{};
  std::vector<std::vector<int>> ticks_;
};

}  // namespace terrapod::sim
