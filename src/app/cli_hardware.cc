// `lipwalk hardware`: the walking controller on Digit v3 through Agility's low-level API
// (src/hardware), or a dry run that connects and prints observations at 10 Hz without commanding
// anything. In a build without -DLIPWALK_LLAPI_DIR it talks to lipwalk's MuJoCo stand-in of the
// API, a simulated robot, not a real one.

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/walk_setup.h"
#include "common/error.h"
#include "hardware/hardware_run.h"

namespace lipwalk::app {
namespace {

#ifdef LIPWALK_LLAPI_STANDIN
constexpr const char* kBackendNote =
    " THIS BUILD has no Agility library (no -DLIPWALK_LLAPI_DIR): it talks to lipwalk's MuJoCo "
    "stand-in of the low-level API, a simulated Digit v3, not a robot.";
#else
constexpr const char* kBackendNote = " This build talks to a robot through Agility's library.";
#endif

std::atomic<bool> g_stop{false};
extern "C" void OnInterrupt(int) { g_stop.store(true); }

struct HardwareCliOptions {
  std::string config_path;
  std::vector<std::string> overrides;
  bool dry_run = false;
  double duration_s = 0.0;  // 0: sim.duration_s of the configuration
  hardware::LlapiSettings llapi;
};

int RunHardwareCommand(const HardwareCliOptions& options) {
  const config::WalkConfig config = ResolveWalkConfig(options.config_path, options.overrides, 0.0);
  hardware::HardwareOptions run;
  run.source = "--config '" + options.config_path + "'";
  run.llapi = options.llapi;
  run.dry_run = options.dry_run;
  run.duration_s = options.duration_s > 0.0 ? options.duration_s : config.sim.duration_s;
  run.stop = &g_stop;
  g_stop.store(false);
  // Ctrl-C ends the run cleanly: the loop stops and the robot is left in damping.
  void (*previous)(int) = std::signal(SIGINT, OnInterrupt);
  hardware::HardwareReport report;
  try {
    report = hardware::RunHardware(config, run);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  std::cout << hardware::HardwareReportJson(report) << "\n";
  if (report.fault != hardware::FaultCause::kNone &&
      report.fault != hardware::FaultCause::kEndOfRun) {
    std::cerr << "lipwalk hardware: the watchdog stopped the run: "
              << hardware::FaultCauseName(report.fault) << " at tick " << report.fault_tick
              << "; the robot was left in damping\n";
    return kExitInternal;
  }
  return kExitSuccess;
}

}  // namespace

void RegisterHardwareCommand(CLI::App& app) {
  auto options = std::make_shared<HardwareCliOptions>();
  CLI::App* command = app.add_subcommand(
      "hardware",
      std::string("Run the walking controller on Digit v3 through Agility's low-level API at "
                  "1 kHz (robot: digit_v3, estimator: onboard or robot), or --dry-run: connect, "
                  "print observations at 10 Hz, command nothing. Read the README's safety "
                  "checklist first. Prints a JSON report; exit 1 if the watchdog stopped it.") +
          kBackendNote);
  command->add_option("--config", options->config_path, "YAML configuration (see configs/)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--set", options->overrides, "override one key (repeatable)");
  command->add_flag("--dry-run", options->dry_run, "read and print only; command nothing");
  command->add_option("--duration", options->duration_s, "seconds to run (default sim.duration_s)")
      ->check(PositiveNumber());
  command->add_option("--address", options->llapi.address, "the robot's address")
      ->capture_default_str();
  command->add_option("--listen-port", options->llapi.listen_port, "observations arrive here")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  command->add_option("--send-port", options->llapi.send_port, "commands go to this port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  command
      ->add_option("--drive-damping", options->llapi.drive_damping_fraction,
                   "drive damping on moving motors, fraction of each damping limit")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command->callback([options]() {
    const int code = RunHardwareCommand(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
