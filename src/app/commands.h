#pragma once
// Each subcommand of the `lipwalk` binary registers itself on the CLI11 app here. A command's
// callback throws lipwalk::InputError for bad input; main() turns it into a message and exit 2.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace lipwalk::app {

void RegisterLipCommands(CLI::App& app);        // `lip`, `template`   (cli_lip.cc)
void RegisterWalkCommand(CLI::App& app);        // `walk`              (cli_walk.cc)
void RegisterBenchCommands(CLI::App& app);      // `bench ik|loop`     (cli_bench.cc)
void RegisterVideoCommand(CLI::App& app);       // `video`             (cli_video.cc)
void RegisterViewCommand(CLI::App& app);        // `view`              (cli_view.cc)
void RegisterReportCommand(CLI::App& app);      // `report`            (cli_report.cc)
void RegisterExperimentCommand(CLI::App& app);  // `experiment`        (cli_experiment.cc)
void RegisterModelCommand(CLI::App& app);       // `model stand`       (cli_model.cc)
void RegisterHardwareCommand(CLI::App& app);    // `hardware`          (cli_hardware.cc)

// Runs `<python> <DataDir()>/scripts/<script> <args...>` (python: $LIPWALK_PYTHON, else
// /usr/bin/python3) and returns its exit code. Throws RunError if the script or the interpreter
// is missing. Shared by `report` and `experiment` (defined in cli_report.cc).
int RunDataScript(const std::string& script, const std::vector<std::string>& args);

// Output folders (cli_checks.cc), checked before any work so that an output that cannot be
// written is bad input (exit 2) named by its flag, not a failure at the end of a long run.
// CheckWritableFolder: `dir` is an existing folder a file can be created in; else InputError
// "<flag> '<dir>': ...". PrepareOutputFolder: creates `dir` (and its parents) first.
void CheckWritableFolder(const std::filesystem::path& dir, const std::string& flag);
void PrepareOutputFolder(const std::filesystem::path& dir, const std::string& flag);

// Number flags that must be > 0 / >= 0, rejected with the bound in the message (cli_checks.cc).
CLI::Validator PositiveNumber();
CLI::Validator NonNegativeNumber();

}  // namespace lipwalk::app
