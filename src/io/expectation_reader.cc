#include "expectation_reader.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

namespace terrapod {
namespace {

template <std::size_t N>
bool Listed(const std::string_view (&names)[N], const std::string& name) {
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

std::string MeasureNames() {
  std::string names;
  for (std::string_view n : kExpectableFlags) names += std::string(n) + ", ";
  for (std::string_view n : kExpectableNumbers) names += std::string(n) + ", ";
  for (std::string_view n : kExpectablePerLeg) names += std::string(n) + "[.LEG], ";
  return names + "displacement.x, displacement.y";
}

constexpr std::pair<std::string_view, Expectation::Bound> kBounds[] = {
    {"above", Expectation::Bound::kAbove},
    {"below", Expectation::Bound::kBelow},
    {"at_least", Expectation::Bound::kAtLeast},
    {"at_most", Expectation::Bound::kAtMost},
    {"equals", Expectation::Bound::kEquals}};

}  // namespace

std::vector<Expectation> ReadExpectations(const YamlReader& map, int leg_count) {
  if (!map.IsMap()) map.Fail("a map from result measures to their bounds");
  std::vector<Expectation> expectations;
  for (const auto& [measure, value] : map.AsEntries()) {
    Expectation e;
    e.measure = measure;
    const std::size_t dot = measure.find('.');
    e.field = measure.substr(0, dot);
    const std::string selector = dot == std::string::npos ? "" : measure.substr(dot + 1);
    if (Listed(kExpectableFlags, measure)) {
      if (!value.IsScalar()) value.Fail("true or false");
      e.value = value.AsBool() ? 1.0 : 0.0;
      expectations.push_back(e);
      continue;
    }
    if (e.field == "displacement" && (selector == "x" || selector == "y")) {
      e.axis = selector == "x" ? 0 : 1;
    } else if (Listed(kExpectablePerLeg, e.field)) {
      if (!selector.empty()) {
        const bool digits = std::all_of(selector.begin(), selector.end(),
                                        [](char c) { return c >= '0' && c <= '9'; });
        e.leg = digits && selector.size() < 4 ? std::stoi(selector) : 0;
        if (e.leg < 1 || e.leg > leg_count) {
          value.Fail(e.field + ".LEG with LEG a leg from 1 to " + std::to_string(leg_count),
                     measure);
        }
      }
    } else if (!Listed(kExpectableNumbers, measure)) {
      value.Fail("a measure of the result: " + MeasureNames(), measure);
    }
    if (!value.IsMap() || value.AsEntries().empty()) {
      value.Fail("a map of bounds: above, below, at_least, at_most or equals, each a number");
    }
    value.ExpectKeys({"above", "below", "at_least", "at_most", "equals"});
    for (const auto& [name, bound] : kBounds) {
      const YamlReader number = value[name];
      if (!number.present()) continue;
      e.bound = bound;
      if (number.IsScalar() && number.AsString() == "legs") {
        e.value = leg_count;
      } else {
        if (!number.IsScalar()) number.Fail("a number, or legs for the robot's leg count");
        e.value = number.AsDouble();
      }
      expectations.push_back(e);
    }
  }
  return expectations;
}

bool IsFlag(const Expectation& e) { return Listed(kExpectableFlags, e.field); }

const char* ToString(Expectation::Bound bound) {
  for (const auto& [name, b] : kBounds) {
    if (b == bound) return name.data();
  }
  return "?";
}

std::string Describe(const Expectation& e) {
  if (IsFlag(e)) return e.measure + (e.value != 0.0 ? " true" : " false");
  char number[32];
  std::snprintf(number, sizeof number, "%g", e.value);
  return e.measure + " " + ToString(e.bound) + " " + number;
}

}  // namespace terrapod
