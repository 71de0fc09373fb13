// The one exception type for bad input: robot and scenario files, command-line values. Its
// message is a single line naming the file, the field and what was wrong,
//   robots/genghis2.yaml:31: leg_types.genghis_leg.joints[0].range_deg: expected min < max, got
//   [40, -40]
// so the command-line tool can print it as it is and exit with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace terrapod {

class InputError : public std::runtime_error {
 public:
  // "FILE: FIELD: expected EXPECTED, got GOT" (without "FIELD: " when the field is empty, i.e.
  // the whole file is meant).
  InputError(const std::string& file, const std::string& field, const std::string& expected,
             const std::string& got);
  // A message composed by the caller, for errors that are not about one field (a file that cannot
  // be opened, a YAML syntax error).
  explicit InputError(const std::string& message);
};

// A number as it would be typed, for a message: 20, not 20.000000.
std::string FormatNumber(double value);

}  // namespace terrapod
