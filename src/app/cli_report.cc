// `lipwalk report DIR`: plots of one run (commanded vs measured velocity, joint phase portraits,
// lateral LIP states and error, footsteps from above, torques against limits) and a Markdown
// page showing them, written into DIR by scripts/report.py (matplotlib, Debian's
// python3-matplotlib). This file also holds RunDataScript, which `experiment` uses too.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/data_dir.h"
#include "common/error.h"

extern char** environ;

namespace lipwalk::app {

namespace {

constexpr const char* kDefaultPython = "/usr/bin/python3";

std::string PythonInterpreter() {
  const char* from_env = std::getenv("LIPWALK_PYTHON");
  return (from_env != nullptr && *from_env != '\0') ? std::string(from_env) : kDefaultPython;
}

}  // namespace

int RunDataScript(const std::string& script, const std::vector<std::string>& args) {
  const std::filesystem::path script_path = DataDir() / "scripts" / script;
  if (!std::filesystem::is_regular_file(script_path)) {
    throw RunError("the script " + script_path.string() +
                   " does not exist (lipwalk looks for its data in $LIPWALK_DATA_DIR, then "
                   "<prefix>/share/lipwalk beside an installed binary, then its source tree)");
  }
  const std::string python = PythonInterpreter();
  if (access(python.c_str(), X_OK) != 0) {
    throw RunError(python + " is not an executable Python 3 (" + std::strerror(errno) +
                   "); install Debian's python3, python3-matplotlib and python3-numpy "
                   "(scripts/install-deps.sh), or set LIPWALK_PYTHON");
  }
  std::vector<std::string> argv_storage{python, script_path.string()};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_storage) argv.push_back(arg.data());
  argv.push_back(nullptr);

  std::cout.flush();
  std::cerr.flush();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0) {
    throw RunError("cannot start " + python + ": " + std::strerror(spawn_error));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw RunError(std::string("waitpid failed: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::cerr << "lipwalk: " << script << " was killed by signal "
            << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n";
  return 1;
}

void RegisterReportCommand(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto portrait_last_s = std::make_shared<double>(0.0);
  CLI::App* report = app.add_subcommand(
      "report",
      "Plots of a `lipwalk walk` output folder (velocity, phase portraits, lateral LIP states, "
      "footsteps, torques) into DIR/plots/*.png and DIR/report.md. Needs /usr/bin/python3 with "
      "matplotlib and numpy.");
  report->add_option("DIR", *run_dir, "the --out folder of a walk (holds log.csv)")->required();
  report
      ->add_option("--portrait-last", *portrait_last_s,
                   "phase portraits over the last S simulated seconds only (0: whole run)")
      ->check(NonNegativeNumber());
  report->callback([run_dir, portrait_last_s]() {
    if (!std::filesystem::is_directory(*run_dir)) {
      throw InputError("report: '" + *run_dir +
                       "' is not a folder (give the --out folder of `lipwalk walk`)");
    }
    if (!std::filesystem::is_regular_file(std::filesystem::path(*run_dir) / "log.csv")) {
      throw InputError("report: '" + *run_dir + "' has no log.csv (run `lipwalk walk --out " +
                       *run_dir + "` first)");
    }
    CheckWritableFolder(*run_dir, "report: DIR");  // the plots and report.md go there
    std::vector<std::string> args{*run_dir};
    if (*portrait_last_s > 0.0) {
      args.push_back("--portrait-last");
      args.push_back(std::to_string(*portrait_last_s));
    }
    const int code = RunDataScript("report.py", args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace lipwalk::app
