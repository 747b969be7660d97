#pragma once
// Each subcommand of the `lipwalk` binary registers itself on the CLI11 app here. A command's
// callback throws lipwalk::InputError for bad input; main() turns it into a message and exit 2.

#include <CLI/CLI.hpp>

namespace lipwalk::app {

void RegisterLipCommands(CLI::App& app);    // `lip`, `template`   (cli_lip.cc)
void RegisterWalkCommand(CLI::App& app);    // `walk`              (cli_walk.cc)
void RegisterBenchCommands(CLI::App& app);  // `bench ik|loop`     (cli_bench.cc)

}  // namespace lipwalk::app
