#pragma once
// Errors that reach the user, and the exit codes of the `lipwalk` binary. Every error names what
// was wrong (file, key, flag, value, range) so that the command line can print it as it is.

#include <stdexcept>
#include <string>

namespace lipwalk {

// The one rule of every subcommand (src/app/main.cc applies it; `lipwalk --help` and the README
// state it).
enum ExitCode : int {
  kExitSuccess = 0,    // also --help and --version
  kExitInternal = 1,   // an internal error, or the environment lacks something (display, ffmpeg,
                       // Python, a shipped data file)
  kExitBadInput = 2,   // InputError, and every command-line parse error
  kExitRobotFell = 3,  // walk, video, experiment paper-*: a run fell (outputs still written)
};

// Bad input from the user: a flag, a configuration key, an input file that is missing or
// malformed, an output folder that cannot be created or written. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something failed while running that is not the user's input (a shipped script missing, no
// display, ffmpeg failing). Exit code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lipwalk
