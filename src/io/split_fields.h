// Splitting a line of text at a separator, for the io readers: "a,,b" gives "a", "", "b", and
// a trailing separator a last empty field.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

inline std::vector<std::string> SplitFields(const std::string& text, char separator) {
  std::vector<std::string> fields;
  for (std::size_t begin = 0;;) {
    const std::size_t end = text.find(separator, begin);
    fields.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) return fields;
    begin = end + 1;
  }
}

}  // namespace terrapod
