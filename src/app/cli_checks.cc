// Checks shared by the subcommands: output folders (walk, video, view, report, experiment) and
// the sign of number flags.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "app/commands.h"
#include "common/error.h"

namespace lipwalk::app {

void CheckWritableFolder(const std::filesystem::path& dir, const std::string& flag) {
  const std::string named = flag + " '" + dir.string() + "'";
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw InputError(named + ": not a folder" + (error ? ": " + error.message() : ""));
  }
  // Permission bits do not tell (root, read-only mounts, /proc): create a file and remove it.
  const std::filesystem::path probe =
      dir / (".lipwalk-write-check-" + std::to_string(static_cast<long>(::getpid())));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw InputError(named + ": cannot write in the folder: " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void PrepareOutputFolder(const std::filesystem::path& dir, const std::string& flag) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw InputError(flag + " '" + dir.string() +
                     "': cannot create the folder: " + error.message());
  }
  CheckWritableFolder(dir, flag);
}

namespace {

// CLI11's PositiveNumber says "Value -3 not in range 0.000000 to 1797693...": say the bound.
CLI::Validator SignCheck(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
        const bool ok = zero_allowed ? value >= 0.0 : value > 0.0;  // NaN fails both
        return ok ? std::string()
                  : text + " is out of range: must be " + (zero_allowed ? ">= 0" : "> 0");
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace

CLI::Validator PositiveNumber() { return SignCheck(false); }
CLI::Validator NonNegativeNumber() { return SignCheck(true); }

}  // namespace lipwalk::app
