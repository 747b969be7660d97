#include "config/config_cases.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "common/error.h"

namespace lipwalk::config {
namespace {

std::string CaseText(const YAML::Node& node, const std::string& where, const std::string& key) {
  const YAML::Node value = node[key];
  if (!value) throw InputError(where + ": missing the key " + key);
  if (!value.IsScalar() || value.Scalar().empty()) {
    throw InputError(where + "." + key + ": expected a non-empty text");
  }
  return value.Scalar();
}

}  // namespace

std::vector<ConfigCase> LoadConfigCases(const std::string& path,
                                        const std::string& model_base_dir) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(path)) throw InputError(path + ": cannot open the cases file");
  YAML::Node document;
  try {
    document = YAML::LoadFile(path);
  } catch (const YAML::Exception& error) {
    throw InputError(path + ": malformed YAML: " + error.msg);
  }
  if (!document.IsMap()) throw InputError(path + ": expected a mapping with the key cases");
  for (const auto& entry : document) {
    const std::string key = entry.first.as<std::string>();
    if (key != "cases") throw InputError(path + ": " + key + ": unknown key (expected cases)");
  }
  const YAML::Node list = document["cases"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    throw InputError(path + ": cases: expected a non-empty list");
  }
  std::vector<ConfigCase> cases;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node node = list[i];
    const std::string where = path + ": cases[" + std::to_string(i) + "]";
    if (!node.IsMap()) throw InputError(where + ": expected {name, group, label, set}");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (key != "name" && key != "group" && key != "label" && key != "set") {
        throw InputError(where + "." + key + ": unknown key (expected name, group, label, set)");
      }
    }
    ConfigCase c{CaseText(node, where, "name"),
                 CaseText(node, where, "group"),
                 CaseText(node, where, "label"),
                 {}};
    for (const ConfigCase& other : cases) {
      if (other.name == c.name) throw InputError(where + ".name: '" + c.name + "' is repeated");
    }
    YAML::Node set = node["set"];
    if (!set) throw InputError(where + ": missing the key set ({} for no change)");
    if (!set.IsNull() && !set.IsMap()) {
      throw InputError(where + ".set: expected configuration keys, as in a configuration file");
    }
    if (set.IsMap()) {
      const YAML::Node sim = set["sim"];
      if (sim && sim.IsMap() && sim["model"] && sim["model"].IsScalar() &&
          !sim["model"].Scalar().empty() && fs::path(sim["model"].Scalar()).is_relative()) {
        set["sim"]["model"] = (fs::path(model_base_dir) / sim["model"].Scalar()).string();
      }
      for (const auto& entry : set) {
        c.assignments.push_back(entry.first.as<std::string>() + "=" + YAML::Dump(entry.second));
      }
    }
    WalkConfig probe;  // every key and value checked before any walk
    ApplyCase(c, path, probe);
    cases.push_back(std::move(c));
  }
  return cases;
}

void ApplyCase(const ConfigCase& c, const std::string& source_name, WalkConfig& config) {
  for (const std::string& assignment : c.assignments) {
    ApplyOverride(config, assignment, source_name + ": case '" + c.name + "': set");
  }
}

}  // namespace lipwalk::config
