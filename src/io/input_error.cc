#include "terrapod/io/input_error.h"

#include <cstdio>

namespace terrapod {

namespace {

std::string FieldMessage(const std::string& file, const std::string& field,
                         const std::string& expected, const std::string& got) {
  std::string message = file + ": ";
  if (!field.empty()) message += field + ": ";
  return message + "expected " + expected + ", got " + got;
}

}  // namespace

InputError::InputError(const std::string& file, const std::string& field,
                       const std::string& expected, const std::string& got)
    : std::runtime_error(FieldMessage(file, field, expected, got)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace terrapod
