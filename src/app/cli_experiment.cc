// `lipwalk experiment NAME [--out DIR]`: the paper's experiments, one command each. Every run of
// an experiment is a walk (configs/experiments/NAME.yaml, plus per-run overrides) written to
// DIR/<run>/ exactly as `lipwalk walk` writes it; then scripts/report.py draws each run and
// scripts/experiment_results.py computes the experiment's numbers from the runs' log.csv and
// summary.json (the one place each number is computed) into DIR/results.json and DIR/report.md,
// with the paper's number beside ours. DIR/experiment.json lists the runs for that script.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/experiment_plans.h"
#include "app/walk_setup.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "config/config_cases.h"
#include "config/walk_config.h"
#include "sim/robustness.h"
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
      // Not a list of logged walks: dozens of unlogged ones, run by RunEnvelope below.
      {"envelope",
       "Speed envelope: forward, backward, left, right, turning in place and turning while "
       "walking at 0.5 m/s; each command ramped to at the rate limit from stepping in place, "
       "then held 20 s, from --trials starts a level (3) spread over a step. Per direction: the "
       "largest command every trial walked without a fall (every smaller one too) and its steady "
       "error (mean over the last 10 s).",
       {},
       {}},
      // Not a list of logged walks: hundreds of short ones, run by RunRobustness below.
      {"robustness",
       "Push recovery at 0.5 m/s (torso impulses at random gait phases, sagittal +x/-x and "
       "lateral +y, survival rate per impulse level), model mismatch (payload, friction, sensor "
       "noise, actuation latency) and terrain (slopes, bumps) at 0.2 m/s for 30 s with the "
       "frontal regulator on and off.",
       {},
       {}},
      // Not a list of logged walks: many unlogged ones, run by RunTerrain below.
      {"terrain",
       "Blind walking on uneven ground at 0.3 m/s for 30 s (no map): slopes up and down along "
       "the walking direction, a cross slope, single steps up and down, seeded random bumps; "
       "each case over several seeds (sensor noise and bumps), survival and speed per case.",
       {},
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
  throw InputError("experiment: unknown NAME '" + name +
                   "'; the experiments are: " + ExperimentNames());
}

constexpr int kTerrainTrials = 20;  // seeds per case

struct ExperimentOptions {
  std::string name;
  std::string out_dir;  // empty: out/experiments/NAME
  std::vector<std::string> overrides;
  bool quiet = false;
  bool quick = false;  // robustness, envelope, terrain: a few walks only (the ctest's version)
  int trials = 0;      // terrain: seeds per case, envelope: walks per level; 0: the default
  int threads = 2;     // robustness, envelope: walks in parallel (the results do not depend on it)
};

// --- `lipwalk experiment robustness` -------------------------------------------------------

nlohmann::json SafetyJson(const sim::WalkSummary& s) {
  return nlohmann::json::parse(sim::SummaryJson(s))["safety"];
}

// The output folder of a sweep experiment, created, with no old result left in it.
fs::path PrepareExperimentDir(const Experiment& experiment, const ExperimentOptions& options) {
  const fs::path out_dir = options.out_dir.empty()
                               ? fs::path("out") / "experiments" / experiment.name
                               : fs::path(options.out_dir);
  PrepareOutputFolder(out_dir, "--out");
  std::error_code error;
  for (const char* name : {"experiment.json", "results.json", "report.md"}) {
    fs::remove(out_dir / name, error);  // no old result beside a new run
  }
  return out_dir;
}

// Writes DIR/experiment.json (renamed into place once complete), then DIR/results.json and
// DIR/report.md from it. Falls are results of a sweep, not failures: 0 unless a script failed.
int WriteManifestAndResults(const nlohmann::json& manifest, const fs::path& out_dir, bool quiet) {
  {
    std::ofstream file(out_dir / "experiment.json.partial");
    if (!file) throw InputError("--out: cannot write " + (out_dir / "experiment.json").string());
    file << manifest.dump(2) << "\n";
  }
  fs::rename(out_dir / "experiment.json.partial", out_dir / "experiment.json");
  const int results_code = RunDataScript("experiment_results.py", {out_dir.string()});
  if (results_code != 0) {
    std::cerr << "lipwalk: experiment: computing the results failed (exit " << results_code
              << ")\n";
    return results_code;
  }
  if (!quiet) {
    std::cerr << "lipwalk: wrote " << (out_dir / "results.json").string() << " and "
              << (out_dir / "report.md").string() << "\n";
  }
  return 0;
}

int RunRobustness(const Experiment& experiment, const ExperimentOptions& options) {
  const RobustnessPlan plan = PlanRobustness(options.overrides, options.quick);
  const fs::path out_dir = PrepareExperimentDir(experiment, options);
  const int threads = std::clamp(options.threads, 1, 2);
  const std::vector<sim::PushTrial>& trials = plan.trials;
  const sim::PushSweep& sweep = plan.sweep;
  const config::WalkConfig& push_base = plan.push_base;
  for (const auto& [index, reason] : plan.skipped_cases) {
    std::cerr << "lipwalk: warning: experiment robustness: case '" << plan.cases[index].name
              << "' not run: " << reason << "\n";
  }
  if (!options.quiet) {
    std::cerr << "lipwalk: experiment robustness: " << trials.size() << " push trials and "
              << plan.case_runs.size() << " mismatch / terrain walks on " << threads << " thread(s)"
              << (options.quick ? " (--quick)" : "") << "\n";
  }
  const std::vector<sim::WalkOutcome> outcomes = sim::RunWalks(plan.jobs, threads, !options.quiet);

  nlohmann::json manifest;
  manifest["experiment"] = experiment.name;
  manifest["description"] = experiment.description;
  manifest["configs"] = {"configs/experiments/robustness-push.yaml",
                         "configs/experiments/robustness.yaml",
                         "configs/experiments/robustness-cases.yaml"};
  manifest["overrides"] = options.overrides;
  manifest["quick"] = options.quick;
  manifest["seed"] = push_base.sim.seed;
  manifest["threads"] = threads;
  manifest["push"] = {{"vx_mps", push_base.command.back().vx_mps},
                      {"duration_s", sweep.push_duration_s},
                      {"settle_s", sweep.settle_s},
                      {"phase_window_s", sweep.phase_window_s},
                      {"survive_s", sweep.survive_s},
                      {"trials_per_level", sweep.trials},
                      {"directions", sweep.directions},
                      {"impulses_Ns", sweep.impulses_Ns}};
  manifest["push_trials"] = nlohmann::json::array();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const sim::WalkSummary& s = outcomes[i].summary;
    manifest["push_trials"].push_back(
        {{"direction", trials[i].direction},
         {"impulse_Ns", trials[i].impulse_Ns},
         {"index", trials[i].index},
         {"push_time_s", trials[i].push_time_s},
         {"push_phase", outcomes[i].push_phase},
         {"push_stance", std::string(1, outcomes[i].push_stance)},
         {"fell", s.fell},
         {"fall_time_s", s.fell ? nlohmann::json(s.fall_time_s) : nlohmann::json()},
         {"duration_s", s.duration_s}});
  }
  manifest["cases"] = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.case_runs.size(); ++k) {
    const config::ConfigCase& spec = plan.cases[plan.case_runs[k].case_index];
    const sim::WalkSummary& s = outcomes[trials.size() + k].summary;
    const sim::SegmentResult& segment = s.segments.back();
    manifest["cases"].push_back(
        {{"name", spec.name},
         {"group", spec.group},
         {"label", spec.label},
         {"frontal_regulator", plan.case_runs[k].regulator},
         {"fell", s.fell},
         {"fall_time_s", s.fell ? nlohmann::json(s.fall_time_s) : nlohmann::json()},
         {"duration_s", s.duration_s},
         {"cmd_vx_mps", segment.cmd_vx_mps},
         {"window_s", {segment.window_start_s, segment.t_end_s}},
         {"mean_vx_mps", segment.complete ? nlohmann::json(segment.mean_vx_mps) : nlohmann::json()},
         {"mean_vy_mps", segment.complete ? nlohmann::json(segment.mean_vy_mps) : nlohmann::json()},
         {"mean_lateral_error_after_10s",
          s.fell ? nlohmann::json() : nlohmann::json(s.mean_lateral_error)},
         {"steps", s.steps},
         {"safety", SafetyJson(s)}});
  }
  manifest["skipped_cases"] = nlohmann::json::array();
  for (const auto& [index, reason] : plan.skipped_cases) {
    manifest["skipped_cases"].push_back({{"name", plan.cases[index].name}, {"reason", reason}});
  }
  return WriteManifestAndResults(manifest, out_dir, options.quiet);
}

// --- `lipwalk experiment terrain` ----------------------------------------------------------

int RunTerrain(const Experiment& experiment, const ExperimentOptions& options) {
  const fs::path config_dir = DataDir() / "configs" / "experiments";
  const config::WalkConfig base_config =
      LoadExperimentConfig(config_dir / "terrain.yaml", options.overrides);
  const fs::path cases_path = config_dir / "terrain-cases.yaml";
  if (!fs::is_regular_file(cases_path)) {
    throw RunError("the experiment's configuration " + cases_path.string() + " is missing");
  }
  const std::vector<config::ConfigCase> cases =
      config::LoadConfigCases(cases_path.string(), DataDir().string());
  for (const config::ConfigCase& spec : cases) {  // before any walk: each would end the run
    const std::string mismatch = CaseSceneRobotMismatch(base_config, spec, cases_path.string());
    if (!mismatch.empty()) {
      throw InputError("experiment terrain: case '" + spec.name + "': " + mismatch);
    }
  }
  const fs::path out_dir = PrepareExperimentDir(experiment, options);
  const int threads = std::clamp(options.threads, 1, 2);
  const int trials = options.quick ? 1 : (options.trials > 0 ? options.trials : kTerrainTrials);

  // Trial i of every case walks with seed sim.seed + i (the sensor noise, the bumps) and the
  // terrain starting a seeded distance further (within one stride), so that the robot meets it
  // at a different gait phase: the walks are otherwise deterministic.
  struct TerrainRun {
    const config::ConfigCase* spec;
    int trial;
    std::uint64_t seed;
    double start_x_m;
  };
  constexpr double kStartJitter_m = 0.3;
  std::mt19937_64 start_rng(base_config.sim.seed);
  std::uniform_real_distribution<double> start_jitter(0.0, kStartJitter_m);
  std::vector<double> start_offsets_m;
  for (int i = 0; i < trials; ++i)
    start_offsets_m.push_back(i == 0 ? 0.0 : start_jitter(start_rng));
  std::vector<TerrainRun> runs;
  std::vector<sim::WalkJob> jobs;
  for (const config::ConfigCase& c : cases) {
    for (int i = 0; i < trials; ++i) {
      config::WalkConfig walk_config = base_config;
      ApplyExperimentCase(c, cases_path.string(), walk_config);
      walk_config.sim.seed = base_config.sim.seed + static_cast<std::uint64_t>(i);
      walk_config.world.terrain.start_x_m += start_offsets_m[static_cast<std::size_t>(i)];
      if (options.quick) {
        config::ApplyOverride(walk_config, "sim.duration_s=12", "experiment terrain --quick");
      }
      config::ValidateWalkConfig(walk_config, "experiment terrain, case " + c.name);
      jobs.push_back({walk_config, walk_config});
      runs.push_back({&c, i, walk_config.sim.seed, walk_config.world.terrain.start_x_m});
    }
  }
  if (!options.quiet) {
    std::cerr << "lipwalk: experiment terrain: " << cases.size() << " cases x " << trials
              << " seeds = " << jobs.size() << " walks on " << threads << " thread(s)"
              << (options.quick ? " (--quick)" : "") << "\n";
  }
  const std::vector<sim::WalkOutcome> outcomes = sim::RunWalks(jobs, threads, !options.quiet);

  nlohmann::json manifest;
  manifest["experiment"] = experiment.name;
  manifest["description"] = experiment.description;
  manifest["configs"] = {"configs/experiments/terrain.yaml",
                         "configs/experiments/terrain-cases.yaml"};
  manifest["overrides"] = options.overrides;
  manifest["quick"] = options.quick;
  manifest["seed"] = base_config.sim.seed;
  manifest["trials_per_case"] = trials;
  manifest["threads"] = threads;
  manifest["cases"] = nlohmann::json::array();
  for (const config::ConfigCase& c : cases) {
    manifest["cases"].push_back({{"name", c.name}, {"group", c.group}, {"label", c.label}});
  }
  manifest["runs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const sim::WalkSummary& s = outcomes[k].summary;
    const sim::SegmentResult& segment = s.segments.back();
    manifest["runs"].push_back(
        {{"case", runs[k].spec->name},
         {"trial", runs[k].trial},
         {"seed", runs[k].seed},
         {"terrain_start_x_m", runs[k].start_x_m},
         {"duration_s", jobs[k].scenario.sim.duration_s},
         {"fell", s.fell},
         {"fall_time_s", s.fell ? nlohmann::json(s.fall_time_s) : nlohmann::json()},
         {"end_xy_m", {s.end_xy_m.x(), s.end_xy_m.y()}},
         {"cmd_vx_mps", segment.cmd_vx_mps},
         {"mean_vx_mps", segment.complete ? nlohmann::json(segment.mean_vx_mps) : nlohmann::json()},
         {"mean_vy_mps", segment.complete ? nlohmann::json(segment.mean_vy_mps) : nlohmann::json()},
         {"steps", s.steps},
         {"early_touchdowns", s.counters.early_touchdowns},
         {"safety", SafetyJson(s)}});
  }
  return WriteManifestAndResults(manifest, out_dir, options.quiet);
}

// --- `lipwalk experiment envelope` ---------------------------------------------------------

int RunEnvelope(const Experiment& experiment, const ExperimentOptions& options) {
  const EnvelopePlan plan = PlanEnvelope(options.overrides, options.quick,
                                         options.trials > 0 ? options.trials : kEnvelopeTrials);
  const fs::path out_dir = PrepareExperimentDir(experiment, options);
  const config::WalkConfig& base_config = plan.base;
  const std::vector<sim::WalkJob>& jobs = plan.jobs;
  const int threads = std::clamp(options.threads, 1, 2);
  if (!options.quiet) {
    std::cerr << "lipwalk: experiment envelope: " << jobs.size() << " walks on " << threads
              << " thread(s)" << (options.quick ? " (--quick)" : "") << "\n";
  }
  const std::vector<sim::WalkOutcome> outcomes = sim::RunWalks(jobs, threads, !options.quiet);

  nlohmann::json manifest;
  manifest["experiment"] = experiment.name;
  manifest["description"] = experiment.description;
  manifest["configs"] = {"configs/experiments/envelope.yaml"};
  manifest["overrides"] = options.overrides;
  manifest["quick"] = options.quick;
  manifest["hold_s"] = plan.hold_s;
  manifest["trials_per_level"] = plan.trials;
  manifest["acceleration_limit_mps2"] = base_config.envelope.acceleration_mps2;
  manifest["yaw_acceleration_limit_radps2"] = base_config.envelope.yaw_acceleration_radps2;
  manifest["directions"] = nlohmann::json::array();
  for (const EnvelopeDirection& direction : plan.directions) {
    manifest["directions"].push_back({{"name", direction.name}, {"label", direction.label}});
  }
  manifest["runs"] = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const EnvelopePlan::Run& run = plan.runs[k];
    const sim::WalkSummary& s = outcomes[k].summary;
    const sim::SegmentResult& segment = s.segments.back();
    auto if_complete = [&segment](double value) {
      return segment.complete ? nlohmann::json(value) : nlohmann::json();
    };
    manifest["runs"].push_back(
        {{"direction", plan.directions[run.direction_index].name},
         {"level", run.level},
         {"trial", run.trial},
         {"command_start_s", run.command.t_s},
         {"cmd_vx_mps", run.command.vx_mps},
         {"cmd_vy_mps", run.command.vy_mps},
         {"cmd_yaw_rate_radps", run.command.yaw_rate_radps},
         {"duration_s", jobs[k].scenario.sim.duration_s},
         {"fell", s.fell},
         {"fall_time_s", s.fell ? nlohmann::json(s.fall_time_s) : nlohmann::json()},
         {"window_s", {segment.window_start_s, segment.t_end_s}},
         {"mean_vx_mps", if_complete(segment.mean_vx_mps)},
         {"mean_vy_mps", if_complete(segment.mean_vy_mps)},
         {"mean_yaw_rate_radps", if_complete(segment.mean_yaw_rate_radps)},
         {"steps", s.steps},
         {"safety", SafetyJson(s)}});
  }
  return WriteManifestAndResults(manifest, out_dir, options.quiet);
}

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
  PrepareOutputFolder(run_dir, "--out");
  {
    std::ofstream effective(run_dir / "config.yaml");
    if (!effective) throw InputError("--out: '" + run_dir.string() + "' is not writable");
    effective << "# The effective configuration of this run (defaults filled in).\n"
              << config::ToYaml(walk_config);
  }
  sim::RunOptions run_options;
  run_options.out_dir = run_dir.string();
  run_options.progress = !quiet;
  return sim::RunWalk(walk_config, walk_config, run_options);
}

int RunExperimentCommand(const ExperimentOptions& options) {
  const Experiment& experiment = FindExperiment(options.name);
  if (experiment.name == "robustness") return RunRobustness(experiment, options);
  if (experiment.name == "envelope") return RunEnvelope(experiment, options);
  if (experiment.name == "terrain") return RunTerrain(experiment, options);
  if (options.quick) {
    throw InputError("experiment: --quick is only for 'robustness', 'envelope' and 'terrain'");
  }
  if (options.trials != 0) {
    throw InputError("experiment: --trials is only for 'envelope' and 'terrain'");
  }
  const fs::path config_path = DataDir() / "configs" / "experiments" / (experiment.name + ".yaml");
  if (!fs::is_regular_file(config_path)) {
    throw RunError("the experiment's configuration " + config_path.string() + " is missing");
  }
  const fs::path out_dir = options.out_dir.empty()
                               ? fs::path("out") / "experiments" / experiment.name
                               : fs::path(options.out_dir);
  PrepareOutputFolder(out_dir, "--out");  // before the first walk, not after it

  nlohmann::json manifest;
  manifest["experiment"] = experiment.name;
  manifest["description"] = experiment.description;
  manifest["config"] = fs::relative(config_path, DataDir()).string();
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
                << summary.duration_s << " s, " << summary.steps << " steps"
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
    if (!file) throw InputError("--out: cannot write " + (out_dir / "experiment.json").string());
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
      "Run one of the experiments (" + ExperimentNames() +
          "): its walks, the plots of each, and DIR/results.json + DIR/report.md with the "
          "paper's numbers beside ours. Exit 3 if a run fell (results are still written; "
          "not for robustness, where falls are the result).");
  command->add_option("NAME", options->name, "the experiment: " + ExperimentNames())->required();
  command->add_option("--out", options->out_dir, "output folder (default out/experiments/NAME)");
  command->add_option("--set", options->overrides,
                      "override one configuration key in every run (repeatable)");
  command->add_flag("--quiet", options->quiet, "no progress lines");
  command->add_flag("--quick", options->quick,
                    "robustness, envelope and terrain only: a short version (robustness: 1 trial "
                    "at 5 and 30 N*s, 12 s cases; envelope: the first level of each direction, "
                    "held 4 s; terrain: 1 seed per case, 12 s)");
  command
      ->add_option("--trials", options->trials,
                   "terrain: seeds per case (default " + std::to_string(kTerrainTrials) +
                       "); envelope: walks per level, from starts spread over a step (default " +
                       std::to_string(kEnvelopeTrials) + ")")
      ->check(CLI::Range(1, 1000));
  command
      ->add_option(
          "--threads", options->threads,
          "robustness, envelope and terrain: walks in parallel, 1 or 2 (default 2; the results "
          "do not "
          "depend on it)")
      ->check(CLI::Range(1, 2));
  command->callback([options]() {
    const int code = RunExperimentCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
