#pragma once
// Test helper: runs a shell command, capturing stdout, stderr and the exit code. Used by the tests
// that drive the real `lipwalk` binary (LIPWALK_BINARY, defined for those test targets).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace lipwalk::testing {

struct CommandOutcome {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

inline CommandOutcome RunCommand(const std::string& command_line) {
  char err_path[] = "/tmp/lipwalk_test_stderr_XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  const std::string command = command_line + " 2>" + err_path;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  CommandOutcome outcome;
  char buffer[4096];
  std::size_t read = 0;
  while ((read = fread(buffer, 1, sizeof(buffer), pipe)) > 0) outcome.out.append(buffer, read);
  const int status = pclose(pipe);
  std::ifstream err_file(err_path);
  std::stringstream err;
  err << err_file.rdbuf();
  std::remove(err_path);
  outcome.err = err.str();
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

#ifdef LIPWALK_BINARY
inline CommandOutcome RunLipwalk(const std::string& args) {
  return RunCommand(std::string(LIPWALK_BINARY) + " " + args);
}
#endif

}  // namespace lipwalk::testing
