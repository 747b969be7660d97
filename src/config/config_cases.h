#pragma once
// A list of named variations of one configuration, read from YAML: an experiment's cases
// (configs/experiments/robustness-cases.yaml). Each case is a name, a group, a label and `set`,
// configuration keys as in a configuration file, applied on top of the experiment's base
// configuration:
//   cases:
//     - name: friction-0.5
//       group: mismatch
//       label: "ground friction 0.5"
//       set:
//         world: {friction: 0.5}

#include <string>
#include <vector>

#include "config/walk_config.h"

namespace lipwalk::config {

struct ConfigCase {
  std::string name;  // unique in its file
  std::string group;
  std::string label;  // for reports
  // `set` as "key=value" assignments (one per top-level key, the value in YAML), for
  // ApplyOverride; in file order.
  std::vector<std::string> assignments;
};

// Reads and checks the cases: the layout, unique names, and every key and value of every `set`
// (applied to a default configuration). A relative sim.model in a `set` is taken relative to
// `model_base_dir` (the data folder of the shipped scenes), so the cases run from any working
// directory. Throws InputError naming the file, the case and the key.
std::vector<ConfigCase> LoadConfigCases(const std::string& path, const std::string& model_base_dir);

// Applies the case's assignments to `config`, errors naming `source_name` and the case.
void ApplyCase(const ConfigCase& c, const std::string& source_name, WalkConfig& config);

}  // namespace lipwalk::config
