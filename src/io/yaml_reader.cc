#include "yaml_reader.h"

#include <charconv>
#include <cmath>
#include <set>

#include "terrapod/io/input_error.h"

namespace terrapod {

namespace {

constexpr std::size_t kMaxWrittenChars = 60;

// quoted scalars carry the tag "!", plain ones "?"
bool IsQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string Render(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing (the key is missing)";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return IsQuoted(node) ? "\"" + node.Scalar() + "\"" : node.Scalar();
    case YAML::NodeType::Sequence: {
      std::string text = "[";
      for (std::size_t i = 0; i < node.size() && text.size() < kMaxWrittenChars; ++i) {
        text += (i > 0 ? ", " : "") + Render(node[i]);
      }
      return text + "]";
    }
    case YAML::NodeType::Map: {
      std::string text = "{";
      for (auto it = node.begin(); it != node.end() && text.size() < kMaxWrittenChars; ++it) {
        text += (text.size() > 1 ? ", " : "") + Render(it->first) + ": " + Render(it->second);
      }
      return text + "}";
    }
    default:
      return "an undefined value";
  }
}

// The 1-based line where `node` starts, or `fallback` when it has none (absent or built in code).
int LineOf(const YAML::Node& node, int fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

std::string JoinKeys(std::initializer_list<std::string_view> keys) {
  std::string text;
  for (std::string_view key : keys) text += (text.empty() ? "" : ", ") + std::string(key);
  return text;
}

}  // namespace

// parsing

YamlReader YamlReader::Parse(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) throw InputError(file + ": invalid YAML: " + e.msg);
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": invalid YAML: " + e.msg);
  }
  if (documents.empty()) throw InputError(file + ":1", "", "a YAML document", "an empty file");
  if (documents.size() > 1) {
    throw InputError(file + ":" + std::to_string(LineOf(documents[1], 1)), "", "one YAML document",
                     std::to_string(documents.size()) + " documents");
  }
  return YamlReader(documents.front(), file, "", LineOf(documents.front(), 1));
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path, int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

bool YamlReader::present() const { return node_.IsDefined() && !node_.IsNull(); }

bool YamlReader::IsMap() const { return node_.IsDefined() && node_.IsMap(); }

bool YamlReader::IsScalar() const { return node_.IsDefined() && node_.IsScalar(); }

// maps

YamlReader YamlReader::operator[](std::string_view key) const {
  if (!node_.IsDefined() || !node_.IsMap()) Fail("a map");
  std::string child_path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return YamlReader(it->second, file_, std::move(child_path), LineOf(it->first, line_));
    }
  }
  const YAML::Node& node = node_;  // const: looking up does not add the key
  return YamlReader(node[std::string(key)], file_, std::move(child_path), line_);
}

void YamlReader::ExpectKeys(std::initializer_list<std::string_view> allowed) const {
  std::set<std::string> seen;
  for (const auto& [key, value] : AsEntries()) {
    bool known = false;
    for (std::string_view name : allowed) known = known || key == name;
    if (!known) value.Fail("one of the keys " + JoinKeys(allowed), "an unknown key");
    if (!seen.insert(key).second) value.Fail("each key once", "it twice");
  }
}

std::vector<std::pair<std::string, YamlReader>> YamlReader::AsEntries() const {
  if (!node_.IsDefined() || !node_.IsMap()) Fail("a map");
  std::vector<std::pair<std::string, YamlReader>> entries;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) Fail("a map with plain keys", "the key " + Render(it->first));
    const std::string& key = it->first.Scalar();
    entries.emplace_back(key, YamlReader(it->second, file_, path_.empty() ? key : path_ + "." + key,
                                         LineOf(it->first, line_)));
  }
  return entries;
}

// scalars

double YamlReader::AsDouble() const {
  double value = 0.0;
  if (!node_.IsDefined() || !node_.IsScalar() || IsQuoted(node_) ||
      !YAML::convert<double>::decode(node_, value)) {
    Fail("a number");
  }
  if (!std::isfinite(value)) Fail("a finite number");
  return value;
}

int YamlReader::AsInt() const {
  if (!node_.IsDefined() || !node_.IsScalar() || IsQuoted(node_)) Fail("a whole number");
  const std::string& text = node_.Scalar();
  int value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) Fail("a whole number");
  return value;
}

std::uint64_t YamlReader::AsUnsigned() const {
  if (!node_.IsDefined() || !node_.IsScalar() || IsQuoted(node_)) Fail("a whole number >= 0");
  const std::string& text = node_.Scalar();
  std::uint64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) Fail("a whole number >= 0");
  return value;
}

std::string YamlReader::AsString() const {
  if (!node_.IsDefined() || !node_.IsScalar()) Fail("a string");
  return node_.Scalar();
}

bool YamlReader::AsBool() const {
  bool value = false;
  if (!node_.IsDefined() || !node_.IsScalar() || IsQuoted(node_) ||
      !YAML::convert<bool>::decode(node_, value)) {
    Fail("true or false");
  }
  return value;
}

// lists

std::vector<YamlReader> YamlReader::AsList() const {
  if (!node_.IsDefined() || !node_.IsSequence()) Fail("a list");
  std::vector<YamlReader> elements;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    elements.push_back(YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]",
                                  LineOf(node_[i], line_)));
  }
  return elements;
}

std::vector<double> YamlReader::AsDoubles(std::size_t n) const {
  std::string expected = "a list of " + std::to_string(n) + " numbers";
  if (!node_.IsDefined() || !node_.IsSequence() || node_.size() != n) Fail(expected);
  std::vector<double> values;
  for (const YamlReader& element : AsList()) values.push_back(element.AsDouble());
  return values;
}

Eigen::Vector2d YamlReader::AsVec2() const {
  std::vector<double> v = AsDoubles(2);
  return Eigen::Vector2d(v[0], v[1]);
}

Vec3 YamlReader::AsVec3() const {
  std::vector<double> v = AsDoubles(3);
  return Vec3(v[0], v[1], v[2]);
}

std::array<double, 2> YamlReader::AsInterval() const {
  std::vector<double> v = AsDoubles(2);
  if (!(v[0] < v[1])) Fail("[min, max] with min < max");
  return {v[0], v[1]};
}

std::vector<int> YamlReader::AsIntList() const {
  std::vector<int> values;
  for (const YamlReader& element : AsList()) values.push_back(element.AsInt());
  return values;
}

// optional keys

std::optional<double> YamlReader::OptionalDouble(std::string_view key) const {
  YamlReader value = (*this)[key];
  return value.present() ? std::optional(value.AsDouble()) : std::nullopt;
}

std::optional<int> YamlReader::OptionalInt(std::string_view key) const {
  YamlReader value = (*this)[key];
  return value.present() ? std::optional(value.AsInt()) : std::nullopt;
}

std::optional<std::string> YamlReader::OptionalString(std::string_view key) const {
  YamlReader value = (*this)[key];
  return value.present() ? std::optional(value.AsString()) : std::nullopt;
}

std::optional<bool> YamlReader::OptionalBool(std::string_view key) const {
  YamlReader value = (*this)[key];
  return value.present() ? std::optional(value.AsBool()) : std::nullopt;
}

// errors

std::string YamlReader::Written() const {
  std::string text = Render(node_);
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (text.size() > kMaxWrittenChars) text = text.substr(0, kMaxWrittenChars) + "...";
  return text;
}

void YamlReader::Fail(const std::string& expected) const { Fail(expected, Written()); }

void YamlReader::Fail(const std::string& expected, const std::string& got) const {
  throw InputError(file_ + ":" + std::to_string(line_), path_, expected, got);
}

}  // namespace terrapod
