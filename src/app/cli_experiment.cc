// `lipwalk experiment NAME [--out DIR]`: the paper's experiments, one command each. Every run of
// an experiment is a walk (configs/experiments/NAME.yaml, plus per-run overrides) written to
// DIR/<run>/ exactly as `lipwalk walk` writes it; then scripts/report.py draws each run and
// scripts/experiment_results.py computes the experiment's numbers from the runs' log.csv and
// summary.json (the one place each number is computed) into DIR/results.json and DIR/report.md,
// with the paper's number beside ours. DIR/experiment.json lists the runs for that script.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "sim/walk_runner.h"

namespace lipwalk::app {
namespace {

namespace fs = std::filesystem;

struct RunSpec {
  std::string name;                    // sub-folder of the experiment's output
  std::string label;                   // for the report
  std::vector<std::string> overrides;  // key=value, applied after the experiment's config
};

struct Experiment {
  std::string name;
  std::string description;
  std::vector<RunSpec> runs;
  std::vector<std::string> report_args;  // extra flags of scripts/report.py for each run
};

const std::vector<Experiment>& Experiments() {
  static const std::vector<Experiment> experiments = {
      {"paper-velocity",
       "Forward velocity tracking: vx 0, 0.15, 0.25, 0.3 m/s, 20 s each, changed on the fly "
       "(the paper's velocity-tracking figure).",
       {{"walk", "velocity profile", {}}},
       {}},
      {"paper-lateral",
       "Lateral walking: vy +0.1 m/s (left) for 30 s, then -0.1 m/s for 30 s.",
       {{"walk", "lateral walking", {}}},
       {}},
      {"paper-periodicity",
       "Constant vx 0.1 m/s for 60 s; joint phase portraits over the last 20 s and the distance "
       "between joint states one stride (two steps) apart.",
       {{"walk", "vx 0.1 m/s", {}}},
       {"--portrait-last", "20"}},
      {"paper-adaptation",
       "vx 0.1 m/s for 300 s with the frontal neural regulator off and on; lateral ||e|| at 40 s "
       "and 240 s (mean over the steps of a 10 s window).",
       {{"regulator-off", "frontal regulator off", {"footstep.frontal.adapt=false"}},
        {"regulator-on", "frontal regulator on", {"footstep.frontal.adapt=true"}}},
       {}},
  };
  return experiments;
}

std::string ExperimentNames() {
  std::string names;
  for (const Experiment& experiment : Experiments()) {
    names += (names.empty() ? "" : ", ") + experiment.name;
  }
  return names;
}

const Experiment& FindExperiment(const std::string& name) {
  for (const Experiment& experiment : Experiments()) {
    if (experiment.name == name) return experiment;
  }
  throw InputError("experiment: unknown NAME '" + name + "'; the experiments are: " +
                   ExperimentNames());
}

struct ExperimentOptions {
  std::string name;
  std::string out_dir;  // empty: out/experiments/NAME
  std::vector<std::string> overrides;
  bool quiet = false;
};

// One walk, written like `lipwalk walk --out run_dir`. Returns its summary.
sim::WalkSummary RunOne(const fs::path& config_path, const RunSpec& run,
                        const std::vector<std::string>& user_overrides, const fs::path& run_dir,
                        bool quiet) {
  config::WalkConfig walk_config = config::LoadWalkConfig(config_path.string());
  for (const std::string& assignment : run.overrides) {
    config::ApplyOverride(walk_config, assignment, "experiment run '" + run.name + "'");
  }
  for (const std::string& assignment : user_overrides) {
    config::ApplyOverride(walk_config, assignment, "--set " + assignment);
  }
  std::error_code error;
  fs::create_directories(run_dir, error);
  if (error) {
    throw InputError("--out: cannot create '" + run_dir.string() + "': " + error.message());
  }
  {
    std::ofstream effective(run_dir / "config.yaml");
    if (!effective) throw InputError("--out: '" + run_dir.string() + "' is not writable");
    effective << "# The effective configuration of this run (defaults filled in).\n"
              << config::ToYaml(walk_config);
  }
  sim::RunOptions run_options;
  run_options.out_dir = run_dir.string();
  run_options.progress = !quiet;
  return sim::RunWalk(ToScenario(walk_config), ToWalkingSettings(walk_config), run_options);
}

int RunExperimentCommand(const ExperimentOptions& options) {
  const Experiment& experiment = FindExperiment(options.name);
  const fs::path config_path =
      fs::path(LIPWALK_DATA_DIR) / "configs" / "experiments" / (experiment.name + ".yaml");
  if (!fs::is_regular_file(config_path)) {
    throw RunError("the experiment's configuration " + config_path.string() + " is missing");
  }
  const fs::path out_dir =
      options.out_dir.empty() ? fs::path("out") / "experiments" / experiment.name
                              : fs::path(options.out_dir);

  nlohmann::json manifest;
  manifest["experiment"] = experiment.name;
  manifest["description"] = experiment.description;
  manifest["config"] = fs::relative(config_path, LIPWALK_DATA_DIR).string();
  manifest["overrides"] = options.overrides;
  manifest["runs"] = nlohmann::json::array();
  bool any_fell = false;
  for (const RunSpec& run : experiment.runs) {
    if (!options.quiet) {
      std::cerr << "lipwalk: experiment " << experiment.name << ": run '" << run.name << "' ("
                << run.label << ")\n";
    }
    const sim::WalkSummary summary =
        RunOne(config_path, run, options.overrides, out_dir / run.name, options.quiet);
    any_fell = any_fell || summary.fell;
    if (!options.quiet) {
      std::cerr << "lipwalk: run '" << run.name << "': " << std::fixed << std::setprecision(1)
                << summary.duration_s << " s, "
                << summary.steps << " steps"
                << (summary.fell ? ", the robot FELL at t = " + std::to_string(summary.fall_time_s)
                                 : std::string(", no fall"))
                << "\n"
                << std::defaultfloat;
    }
    manifest["runs"].push_back({{"name", run.name},
                                {"label", run.label},
                                {"dir", run.name},
                                {"overrides", run.overrides},
                                {"fell", summary.fell}});
  }
  {
    std::ofstream file(out_dir / "experiment.json");
    if (!file) throw RunError("cannot write " + (out_dir / "experiment.json").string());
    file << manifest.dump(2) << "\n";
  }

  // Plots of each run; a failure here (e.g. no matplotlib) does not stop the numbers.
  int report_failures = 0;
  for (const RunSpec& run : experiment.runs) {
    std::vector<std::string> args{(out_dir / run.name).string()};
    args.insert(args.end(), experiment.report_args.begin(), experiment.report_args.end());
    if (RunDataScript("report.py", args) != 0) {
      ++report_failures;
      std::cerr << "lipwalk: experiment: the plots of run '" << run.name << "' failed (see "
                << "above); the numbers are still computed\n";
    }
  }
  const int results_code = RunDataScript("experiment_results.py", {out_dir.string()});
  if (results_code != 0) {
    std::cerr << "lipwalk: experiment: computing the results failed (exit " << results_code
              << ")\n";
    return results_code;
  }
  if (!options.quiet) {
    std::cerr << "lipwalk: wrote " << (out_dir / "results.json").string() << " and "
              << (out_dir / "report.md").string() << "\n";
  }
  if (report_failures > 0) return 1;
  return any_fell ? 3 : 0;
}

}  // namespace

void RegisterExperimentCommand(CLI::App& app) {
  auto options = std::make_shared<ExperimentOptions>();
  CLI::App* command = app.add_subcommand(
      "experiment",
      "Run one of the paper's experiments (" + ExperimentNames() +
          "): its walks, the plots of each, and DIR/results.json + DIR/report.md with the "
          "paper's numbers beside ours. Exit 3 if a run fell (results are still written).");
  command->add_option("NAME", options->name, "the experiment: " + ExperimentNames())
      ->required();
  command->add_option("--out", options->out_dir, "output folder (default out/experiments/NAME)");
  command->add_option("--set", options->overrides,
                      "override one configuration key in every run (repeatable)");
  command->add_flag("--quiet", options->quiet, "no progress lines");
  command->callback([options]() {
    const int code = RunExperimentCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
