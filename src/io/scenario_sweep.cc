#include "terrapod/io/scenario_sweep.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "input_file.h"
#include "split_fields.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/scenario_file.h"

namespace terrapod {
namespace {

namespace fs = std::filesystem;

// a list index as typed: digits only, and few enough to be a list's
bool IsIndex(const std::string& part) {
  return !part.empty() && part.size() <= 6 &&
         part.find_first_not_of("0123456789") == std::string::npos;
}

// Sets the field at the dotted path `key` of `root` to the scalar `value`.
void SetField(YAML::Node root, const std::string& file, const std::string& key,
              const std::string& value) {
  const std::vector<std::string> parts = SplitFields(key, '.');
  YAML::Node node = root;
  std::string so_far;  // the path down to this part, for a message
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    so_far += (k > 0 ? "." : "") + part;
    if (node.IsSequence()) {
      if (!IsIndex(part) || std::stoul(part) >= node.size()) {
        throw InputError(file, so_far,
                         "an index below " + std::to_string(node.size()) + " (the list's length)",
                         part);
      }
      node.reset(node[std::stoul(part)]);
    } else if (node.IsMap() || node.IsNull()) {
      if (k + 1 == parts.size()) {
        node[part] = value;
        return;
      }
      if (!node[part]) node[part] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[part]);
    } else {
      throw InputError(file, so_far, "a map or a list to set " + key + " in", "a single value");
    }
  }
  node = value;  // the last part was a list index
}

// "terrain.0.depth" and "0.06" -> "terrain.0.depth-0.06", safe in a file name
std::string NamePart(const std::string& key, const std::string& value) {
  std::string part = key + "-" + value;
  for (char& c : part) {
    if (c == '/' || c == ' ' || c == '[' || c == ']' || c == ',' || c == ':') c = '_';
  }
  return part;
}

}  // namespace

SweepAxis ParseSweepAxis(const std::string& option, const std::string& spec) {
  const std::size_t eq = spec.find('=');
  SweepAxis axis;
  if (eq != std::string::npos) {
    axis.key = spec.substr(0, eq);
    axis.values = SplitFields(spec.substr(eq + 1), ',');
  }
  bool empty_value = axis.values.empty();
  for (const std::string& v : axis.values) empty_value |= v.empty();
  if (axis.key.empty() || empty_value || axis.key.front() == '.' || axis.key.back() == '.' ||
      axis.key.find("..") != std::string::npos) {
    throw InputError("command line", option, "KEY=VALUE[,VALUE...] with a dotted KEY", spec);
  }
  return axis;
}

std::vector<std::string> WriteScenarioSweep(const std::string& scenario_file,
                                            const std::vector<SweepAxis>& axes,
                                            const std::string& out_dir) {
  // the original must be good: its errors name it (and it then parses as YAML)
  const std::string text = ReadInputFile(scenario_file);
  ParseScenarioYaml(text, scenario_file, fs::path(scenario_file).parent_path().string());
  YAML::Node root = YAML::Load(text);
  // a robot given as a file is found relative to the scenario's folder: keep pointing at it
  const std::string robot = root["robot"] ? root["robot"].as<std::string>() : "";
  const fs::path robot_path = fs::path(scenario_file).parent_path() / robot;
  std::error_code error;
  if (!robot.empty() && fs::is_regular_file(robot_path, error)) {
    root["robot"] = fs::absolute(robot_path).lexically_normal().string();
  }
  // a cross product past this is a slip of the command line (it would write files by the
  // hundred thousand), not a sweep anyone would bench
  double combinations = 1;
  for (const SweepAxis& axis : axes) combinations *= static_cast<double>(axis.values.size());
  if (combinations > kMaxSweepVariants) {
    throw InputError("command line", "--set",
                     "at most " + std::to_string(kMaxSweepVariants) + " combinations in all",
                     FormatNumber(combinations));
  }

  fs::create_directories(out_dir, error);
  if (error) throw InputError(out_dir, "", "a folder that can be written", error.message());

  const std::string stem = fs::path(scenario_file).stem().string();
  std::vector<std::string> written;
  std::vector<std::size_t> pick(axes.size(), 0);  // the combination being written
  for (bool more = !axes.empty(); more;) {
    YAML::Node variant = YAML::Clone(root);
    std::string name = stem;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string& value = axes[a].values[pick[a]];
      SetField(variant, scenario_file, axes[a].key, value);
      name += "_" + NamePart(axes[a].key, value);
    }
    variant["name"] = name;
    const std::string path = (fs::path(out_dir) / (name + ".yaml")).string();
    std::ofstream out(path);
    out << "# " << stem << " with " << name.substr(stem.size() + 1) << " (terrapod sweep from "
        << scenario_file << ")\n"
        << variant << "\n";
    out.close();
    if (!out) throw InputError(path, "", "a file that can be written", "a write failure");
    try {
      LoadScenarioFile(path);  // a value out of range names this file and the field
    } catch (const InputError&) {
      fs::remove(path, error);  // no variant left that bench would refuse
      throw;
    }
    written.push_back(path);
    // next combination: the last axis turns fastest
    more = false;
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++pick[a] < axes[a].values.size()) {
        more = true;
        break;
      }
      pick[a] = 0;
    }
  }
  return written;
}

}  // namespace terrapod
