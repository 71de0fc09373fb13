// Judging a scenario's expectations (io/expectation.h) on the measures of its run.
#pragma once

#include <optional>
#include <vector>

#include "terrapod/io/expectation.h"

namespace terrapod::sim {

struct RunMetrics;

struct ExpectationVerdict {
  Expectation expectation;
  std::optional<double> measured;  // nullopt when the run never produced it (never settled)
  bool met = false;
};

// The value of the expectation's measure in the run, in the result JSON's units; nullopt for a
// measure the run has none of (a goal never reached, a margin never measured).
std::optional<double> Measured(const Expectation& expectation, const RunMetrics& metrics);

// True when every verdict is met (so for none).
bool AllMet(const std::vector<ExpectationVerdict>& verdicts);

// Each expectation against the run; a measure the run has none of fails its bound.
std::vector<ExpectationVerdict> Judge(const std::vector<Expectation>& expectations,
                                      const RunMetrics& metrics);

}  // namespace terrapod::sim
