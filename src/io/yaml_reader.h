// Checked reading of a YAML input file, for the io loaders only (it keeps yaml-cpp out of every
// public header). A YamlReader is one node of the document together with the file name and the
// field path that leads to it, such as legs[2].joints[1].range_deg, so that every complaint says
// where it is, together with its line. Anything missing, of the wrong kind, not finite or not asked
// for throws InputError ("FILE:LINE: FIELD: expected X, got Y", LINE 1-based: the line of the key,
// of the list element, or for a missing key the line of the enclosing map); no yaml-cpp exception
// escapes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "terrapod/model/robot_model.h"

namespace terrapod {

class YamlReader {
 public:
  // The single document in `text`. A syntax error throws InputError with the file, line and column.
  static YamlReader Parse(const std::string& text, const std::string& file);

  const std::string& file() const { return file_; }
  // The field path of this node; empty for the whole document.
  const std::string& path() const { return path_; }
  // The 1-based line of this node's key (or list element); of the enclosing map when absent.
  int line() const { return line_; }
  // False when the key is absent or its value is empty (null): optional fields are then unset.
  bool present() const;
  bool IsMap() const;     // a map (possibly empty)
  bool IsScalar() const;  // a single value, such as a number or a word

  // The value of `key` in this map. It may be absent; reading it then says the key is missing.
  YamlReader operator[](std::string_view key) const;
  // Throws unless this is a map whose keys are all in `allowed`, each at most once. The message
  // for an unknown key names it and lists the allowed ones.
  void ExpectKeys(std::initializer_list<std::string_view> allowed) const;

  // This node read as one value.
  double AsDouble() const;                   // a finite number (not quoted)
  int AsInt() const;                         // a decimal whole number
  std::uint64_t AsUnsigned() const;          // a decimal whole number >= 0
  std::string AsString() const;              // any scalar, as written
  bool AsBool() const;                       // true or false
  Eigen::Vector2d AsVec2() const;            // a list of 2 finite numbers
  Vec3 AsVec3() const;                       // a list of 3 finite numbers
  std::array<double, 2> AsInterval() const;  // a list [min, max] of finite numbers, min < max
  std::vector<int> AsIntList() const;        // a list of whole numbers, any length
  std::vector<YamlReader> AsList() const;    // the elements of a list, with paths "path[i]"
  // The entries of a map in file order, with paths "path.key".
  std::vector<std::pair<std::string, YamlReader>> AsEntries() const;

  // The same for the value of a required key of this map.
  double Double(std::string_view key) const { return (*this)[key].AsDouble(); }
  int Int(std::string_view key) const { return (*this)[key].AsInt(); }
  std::string String(std::string_view key) const { return (*this)[key].AsString(); }
  bool Bool(std::string_view key) const { return (*this)[key].AsBool(); }
  Vec3 Vector3(std::string_view key) const { return (*this)[key].AsVec3(); }
  std::array<double, 2> Interval(std::string_view key) const { return (*this)[key].AsInterval(); }

  // Optional keys: nullopt when absent or empty.
  std::optional<double> OptionalDouble(std::string_view key) const;
  std::optional<int> OptionalInt(std::string_view key) const;
  std::optional<std::string> OptionalString(std::string_view key) const;
  std::optional<bool> OptionalBool(std::string_view key) const;
  // The value of an optional boolean key, or `fallback` when absent.
  bool BoolOr(std::string_view key, bool fallback) const {
    return OptionalBool(key).value_or(fallback);
  }

  // Throws InputError for this field: "expected `expected`, got" the value as written in the file
  // (or `got` when given).
  [[noreturn]] void Fail(const std::string& expected) const;
  [[noreturn]] void Fail(const std::string& expected, const std::string& got) const;

 private:
  YamlReader(YAML::Node node, std::string file, std::string path, int line);

  // The value as written, shortened to one line, for messages.
  std::string Written() const;
  // The numbers of a list of exactly n of them.
  std::vector<double> AsDoubles(std::size_t n) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_ = 1;
};

}  // namespace terrapod
