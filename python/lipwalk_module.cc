// The compiled part of the Python package `lipwalk` (python/lipwalk/__init__.py wraps it): the
// configuration, one simulated walk a tick at a time (sim::WalkSession), a whole walk, the LIP
// numbers and the sweep experiments' walks, bound through the same functions the command line
// uses, so that a binding's run is the CLI's run bit for bit. Bad input (lipwalk::InputError)
// is raised as lipwalk.ConfigError, other failures (lipwalk::RunError) as lipwalk.RunError, each
// with the command line's message.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/experiment_plans.h"
#include "app/lip_numbers.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "config/walk_config.h"
#include "sim/walk_log.h"
#include "sim/walk_session.h"
#include "sim/walk_summary.h"

namespace py = pybind11;

namespace lipwalk::python {
namespace {

py::object JsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

// A scalar of ToYaml's text as the Python value it means: quoted -> str; true/false -> bool;
// an integer -> int; a number -> float; anything else (enum names) -> str.
py::object ScalarToPython(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  if (text == "null" || text == "~") return py::none();
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && text[0] == '-') {
    std::int64_t value = 0;
    const auto result = std::from_chars(first, last, value);
    if (result.ec == std::errc() && result.ptr == last) return py::int_(value);
  } else {
    std::uint64_t value = 0;
    const auto result = std::from_chars(first, last, value);
    if (result.ec == std::errc() && result.ptr == last) return py::int_(value);
  }
  if (text == ".nan") return py::float_(std::nan(""));
  if (text == ".inf") return py::float_(HUGE_VAL);
  if (text == "-.inf") return py::float_(-HUGE_VAL);
  double value = 0.0;
  const auto result = std::from_chars(first, last, value);
  if (result.ec == std::errc() && result.ptr == last) return py::float_(value);
  return py::str(text);
}

py::object NodeToPython(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict dict;
      for (const auto& entry : node)
        dict[py::str(entry.first.Scalar())] = NodeToPython(entry.second);
      return dict;
    }
    case YAML::NodeType::Sequence: {
      py::list list;
      for (const YAML::Node& item : node) list.append(NodeToPython(item));
      return list;
    }
    case YAML::NodeType::Scalar: return ScalarToPython(node);
    default: return py::none();
  }
}

// The effective configuration as a dict: the schema's own writer (ToYaml), read back. ToYaml
// writes every number in its shortest round-trip form, so the dict holds the exact values.
py::dict ConfigToDict(const config::WalkConfig& walk_config) {
  return NodeToPython(YAML::Load(config::ToYaml(walk_config)));
}

// A configuration from what __init__.py passes: a file path (empty: the demo profile) with the
// CLI's --set assignments (config::ResolveWalkConfig, the CLI's own), or top-level assignments
// "key=<json>" applied to the defaults (a dict), errors naming `source`.
config::WalkConfig ResolveConfig(const std::string& path, bool from_assignments,
                                 const std::vector<std::string>& top_level,
                                 const std::vector<std::string>& overrides,
                                 const std::string& source) {
  if (!from_assignments) return app::ResolveWalkConfig(path, overrides, 0.0);
  config::WalkConfig walk_config;
  for (const std::string& assignment : top_level) {
    config::ApplyOverride(walk_config, assignment, source);
  }
  for (const std::string& assignment : overrides) {
    config::ApplyOverride(walk_config, assignment, "--set " + assignment);
  }
  return walk_config;
}

py::object SummaryToPython(const sim::WalkSummary& summary) {
  return JsonLoads(sim::SummaryJson(summary));
}

// The log columns a state holds (the others are in log()): looked up by name once.
const std::vector<std::size_t>& StateColumns() {
  static const std::vector<std::size_t> indices = [] {
    const char* const names[] = {"t",
                                 "base_x",
                                 "base_y",
                                 "base_z",
                                 "base_yaw",
                                 "base_roll",
                                 "base_pitch",
                                 "base_vx",
                                 "base_vy",
                                 "com_x",
                                 "com_y",
                                 "com_z",
                                 "cmd_vx",
                                 "cmd_vy",
                                 "cmd_yaw_rate",
                                 "cmd_applied_vx",
                                 "cmd_applied_vy",
                                 "cmd_applied_yaw_rate",
                                 "heading",
                                 "stance",
                                 "mode",
                                 "steps",
                                 "lateral_error",
                                 "sagittal_error",
                                 "lip_x_p",
                                 "lip_x_v",
                                 "lip_y_p",
                                 "lip_y_v",
                                 "x_star_p",
                                 "x_star_v",
                                 "y_star_p",
                                 "y_star_v",
                                 "u_x",
                                 "u_y",
                                 "phi_x",
                                 "phi_y",
                                 "stance_foot_x",
                                 "stance_foot_y",
                                 "push_fx",
                                 "push_fy",
                                 "push_fz",
                                 "qp_status"};
    std::vector<std::size_t> found;
    const std::vector<sim::LogColumn>& columns = sim::LogColumns();
    for (const char* name : names) {
      for (std::size_t c = 0; c < columns.size(); ++c) {
        if (columns[c].name == name) found.push_back(c);
      }
    }
    return found;
  }();
  return indices;
}

py::object ColumnValue(const sim::LogColumn& column, double value) {
  switch (column.kind) {
    case sim::LogValueKind::kInteger: return py::int_(static_cast<long long>(value));
    case sim::LogValueKind::kCharacter: return py::str(std::string(1, static_cast<char>(value)));
    case sim::LogValueKind::kReal:
    default: return py::float_(value);
  }
}

// One walk, a tick at a time, as the CLI runs it (sim::WalkSession), with the log kept in
// memory; the command and pushes may be changed from Python between steps.
class Simulation {
 public:
  explicit Simulation(const config::WalkConfig& walk_config) : config_(walk_config) { Start(); }

  void Reset(std::optional<std::uint64_t> seed) {
    if (seed) config_.sim.seed = *seed;
    session_.reset();  // the old walk's models go before the new ones load
    Start();
  }

  void SetCommand(double vx_mps, double vy_mps, double yaw_rate_radps) {
    Running();
    const config::CommandSegment segment{session_->time_s(), vx_mps, vy_mps, yaw_rate_radps};
    // The schema's ranges, as a configuration's command would be checked.
    config::WalkConfig probe;
    probe.command = {config::CommandSegment{0.0, vx_mps, vy_mps, yaw_rate_radps}};
    config::ValidateWalkConfig(probe, "set_command");
    session_->schedule().AddCommand(segment);
  }

  void Push(const std::array<double, 3>& force_N, double duration_s) {
    Running();
    config::WalkConfig probe;
    probe.disturbances = {config::Disturbance{0.0, force_N, duration_s}};
    config::ValidateWalkConfig(probe, "push");
    session_->schedule().AddPush(config::Disturbance{session_->time_s(), force_N, duration_s});
  }

  // Runs round(seconds / control period) ticks, fewer if the walk ends (its duration, a fall).
  py::dict Step(double seconds) {
    Running();
    if (!(seconds >= 0.0) || !std::isfinite(seconds)) {
      throw InputError("step: seconds " + std::to_string(seconds) +
                       " is out of range: must be a finite number >= 0");
    }
    const long ticks = std::lround(seconds / config_.control_period_s);
    {
      py::gil_scoped_release release;  // other Python threads run while this walks
      for (long i = 0; i < ticks && !session_->done(); ++i) session_->Tick();
    }
    return State();
  }

  py::dict State() const {
    Running();
    py::dict state;
    state["time_s"] = session_->time_s();
    state["ticks"] = session_->loop().ticks();
    state["done"] = session_->done();
    state["fell"] = session_->judge().fell();
    state["fault_stop"] = session_->judge().fault_stop();
    if (session_->loop().ticks() > 0) {
      const sim::TickContext& tick = session_->loop().last_tick();
      const sim::LogRow row = sim::MakeLogRow(tick, session_->controller_model());
      const std::vector<sim::LogColumn>& columns = sim::LogColumns();
      for (std::size_t c : StateColumns()) {
        state[py::str(columns[c].name)] = ColumnValue(columns[c], columns[c].value(row));
      }
      const sim::BaseState& base = tick.base;
      state["base_position_W"] =
          py::make_tuple(base.position_W.x(), base.position_W.y(), base.position_W.z());
      state["base_quaternion_W"] = py::make_tuple(base.orientation_W.w(), base.orientation_W.x(),
                                                  base.orientation_W.y(), base.orientation_W.z());
      state["base_velocity_W"] = py::make_tuple(
          base.linear_velocity_W.x(), base.linear_velocity_W.y(), base.linear_velocity_W.z());
      state["com_W"] = py::make_tuple(row.com_W.x(), row.com_W.y(), row.com_W.z());
    }
    return state;
  }

  // name -> numpy array, one per log.csv column (reals float64, integers int64, stance 'L'/'R').
  py::dict Log() const {
    Running();
    const sim::WalkLogRecorder& recorder = *session_->recorded_log();
    const std::vector<sim::LogColumn>& columns = sim::LogColumns();
    const std::size_t rows = recorder.rows();
    py::dict log;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::vector<double>& values = recorder.columns()[c];
      switch (columns[c].kind) {
        case sim::LogValueKind::kReal: {
          py::array_t<double> array(static_cast<py::ssize_t>(rows));
          std::copy(values.begin(), values.end(), array.mutable_data());
          log[py::str(columns[c].name)] = array;
          break;
        }
        case sim::LogValueKind::kInteger: {
          py::array_t<std::int64_t> array(static_cast<py::ssize_t>(rows));
          std::int64_t* out = array.mutable_data();
          for (std::size_t r = 0; r < rows; ++r) out[r] = static_cast<std::int64_t>(values[r]);
          log[py::str(columns[c].name)] = array;
          break;
        }
        case sim::LogValueKind::kCharacter: {
          std::string text(rows, ' ');
          for (std::size_t r = 0; r < rows; ++r) text[r] = static_cast<char>(values[r]);
          log[py::str(columns[c].name)] =
              py::array(py::dtype("S1"), {static_cast<py::ssize_t>(rows)}, {1}, text.data())
                  .attr("astype")("U1");
          break;
        }
      }
    }
    return log;
  }

  // The walk's summary (summary.json's dict); ends the walk: reset() starts another.
  py::object Finish() {
    Running();
    const sim::WalkSummary summary = session_->Finish();
    session_.reset();
    return SummaryToPython(summary);
  }

  double control_period_s() const { return config_.control_period_s; }
  py::dict Config() const { return ConfigToDict(config_); }
  bool finished() const { return session_ == nullptr; }

 private:
  void Start() {
    sim::RunOptions options;
    options.record_log = true;
    session_ = std::make_unique<sim::WalkSession>(config_, config_, options);
  }
  void Running() const {
    if (!session_) throw RunError("this Simulation was finished; call reset() to walk again");
  }

  config::WalkConfig config_;
  std::unique_ptr<sim::WalkSession> session_;
};

// A walk as `lipwalk walk` runs it (app::RunWalkToFolder): with out_dir, log.csv, summary.json
// and config.yaml written there.
py::object Walk(const config::WalkConfig& walk_config, const std::string& out_dir) {
  sim::WalkSummary summary;
  {
    py::gil_scoped_release release;
    summary = app::RunWalkToFolder(walk_config, out_dir, false, "out_dir");
  }
  return SummaryToPython(summary);
}

py::list JobsToPython(const std::vector<sim::WalkJob>& jobs) {
  py::list list;
  for (const sim::WalkJob& job : jobs) list.append(ConfigToDict(job.scenario));
  return list;
}

// The walks of `lipwalk experiment robustness [--quick]`, each with what identifies it.
py::list RobustnessCases(const std::vector<std::string>& overrides, bool quick) {
  const app::RobustnessPlan plan = app::PlanRobustness(overrides, quick);
  const py::list configs = JobsToPython(plan.jobs);
  py::list cases;
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    const sim::PushTrial& trial = plan.trials[i];
    py::dict info;
    info["kind"] = "push";
    info["direction"] = trial.direction;
    info["impulse_Ns"] = trial.impulse_Ns;
    info["index"] = trial.index;
    info["push_time_s"] = trial.push_time_s;
    cases.append(py::dict(py::arg("name") = "push " + trial.direction + " " +
                                            std::to_string(trial.impulse_Ns) + " Ns #" +
                                            std::to_string(trial.index),
                          py::arg("info") = info, py::arg("config") = configs[i]));
  }
  for (std::size_t k = 0; k < plan.case_runs.size(); ++k) {
    const config::ConfigCase& spec = plan.cases[plan.case_runs[k].case_index];
    py::dict info;
    info["kind"] = "case";
    info["name"] = spec.name;
    info["group"] = spec.group;
    info["label"] = spec.label;
    info["frontal_regulator"] = plan.case_runs[k].regulator;
    cases.append(py::dict(
        py::arg("name") = spec.name + (plan.case_runs[k].regulator ? " regulator on" : " off"),
        py::arg("info") = info, py::arg("config") = configs[plan.trials.size() + k]));
  }
  return cases;
}

// The walks of `lipwalk experiment envelope [--quick]`.
py::list EnvelopeCases(const std::vector<std::string>& overrides, bool quick, int trials) {
  const app::EnvelopePlan plan = app::PlanEnvelope(overrides, quick, trials);
  const py::list configs = JobsToPython(plan.jobs);
  py::list cases;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const app::EnvelopePlan::Run& run = plan.runs[k];
    const app::EnvelopeDirection& direction = plan.directions[run.direction_index];
    py::dict info;
    info["kind"] = "envelope";
    info["direction"] = direction.name;
    info["label"] = direction.label;
    info["level"] = run.level;
    info["trial"] = run.trial;
    info["command_start_s"] = run.command.t_s;
    info["cmd_vx_mps"] = run.command.vx_mps;
    info["cmd_vy_mps"] = run.command.vy_mps;
    info["cmd_yaw_rate_radps"] = run.command.yaw_rate_radps;
    info["hold_s"] = plan.hold_s;
    info["duration_s"] = plan.jobs[k].scenario.sim.duration_s;
    cases.append(py::dict(py::arg("name") = direction.name + " " + std::to_string(run.level) +
                                            " trial " + std::to_string(run.trial),
                          py::arg("info") = info, py::arg("config") = configs[k]));
  }
  return cases;
}

}  // namespace
}  // namespace lipwalk::python

PYBIND11_MODULE(_lipwalk, m) {
  using namespace lipwalk;
  using python::Simulation;
  m.doc() = "lipwalk's compiled core; use the package `lipwalk`, which wraps it.";
  py::register_exception<InputError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<RunError>(m, "RunError", PyExc_RuntimeError);

  py::class_<config::WalkConfig>(m, "Config", "A validated walk configuration (opaque).")
      .def("to_dict", &python::ConfigToDict)
      .def("to_yaml", [](const config::WalkConfig& c) { return config::ToYaml(c); });
  m.def("resolve_config", &python::ResolveConfig, py::arg("path"), py::arg("from_assignments"),
        py::arg("top_level"), py::arg("overrides"), py::arg("source"));

  m.def(
      "lip",
      [](double z0, double step_time, double vx, double vy, double width) {
        return python::JsonLoads(app::LipNumbers({z0, step_time, vx, vy, width}).dump());
      },
      py::arg("z0"), py::arg("step_time"), py::arg("vx"), py::arg("vy"), py::arg("width"));
  const app::LipInputs lip_defaults;
  m.attr("LIP_DEFAULTS") =
      py::dict(py::arg("z0") = lip_defaults.z0_m, py::arg("step_time") = lip_defaults.step_time_s,
               py::arg("vx") = lip_defaults.vx_mps, py::arg("vy") = lip_defaults.vy_mps,
               py::arg("width") = lip_defaults.width_m);

  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const config::WalkConfig&>(), py::arg("config"))
      .def("reset", &Simulation::Reset, py::arg("seed") = py::none())
      .def("set_command", &Simulation::SetCommand, py::arg("vx"), py::arg("vy") = 0.0,
           py::arg("yaw_rate") = 0.0)
      .def("push", &Simulation::Push, py::arg("force_N"), py::arg("duration_s"))
      .def("step", &Simulation::Step, py::arg("seconds"))
      .def("state", &Simulation::State)
      .def("log", &Simulation::Log)
      .def("finish", &Simulation::Finish)
      .def_property_readonly("control_period_s", &Simulation::control_period_s)
      .def_property_readonly("finished", &Simulation::finished)
      .def("config", &Simulation::Config);

  m.def("walk", &python::Walk, py::arg("config"), py::arg("out_dir"));
  m.def("robustness_cases", &python::RobustnessCases, py::arg("overrides"), py::arg("quick"));
  m.def("envelope_cases", &python::EnvelopeCases, py::arg("overrides"), py::arg("quick"),
        py::arg("trials"));
  m.attr("ENVELOPE_TRIALS") = app::kEnvelopeTrials;
  m.def("log_columns", [] {
    py::list names;
    for (const sim::LogColumn& column : sim::LogColumns()) names.append(column.name);
    return names;
  });
}
