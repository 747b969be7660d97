// lipwalk: a LIP footstep controller with a neural adaptive regulator and a QP inverse
// kinematics that makes a Digit-like biped walk in MuJoCo. This is the one binary; every
// capability is a subcommand (see `lipwalk --help`). Every way out of it goes through main()
// below, which applies the one exit-code rule of src/common/error.h.

#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/error.h"

namespace {

constexpr const char* kExitCodesFooter =
    "Exit codes (every subcommand):\n"
    "  0  success (also --help, --version)\n"
    "  1  internal error, or the environment lacks something (display, ffmpeg, Python, a shipped\n"
    "     data file)\n"
    "  2  bad input: a flag or its value, an unknown or missing subcommand, an input file that is\n"
    "     missing, unreadable or malformed, an output folder that cannot be created or written\n"
    "  3  the robot fell (walk, video, experiment paper-*; the outputs are still written)";

// The subcommands of `command` a user can type (CLI11's option groups are nameless subcommands).
std::vector<CLI::App*> NamedSubcommands(CLI::App* command) {
  return command->get_subcommands(
      [](CLI::App* sub) { return !sub->get_name().empty() && !sub->get_disabled(); });
}

std::string NameList(const std::vector<CLI::App*>& commands) {
  std::string names;
  for (const CLI::App* command : commands)
    names += (names.empty() ? "" : ", ") + command->get_name();
  return names;
}

// What went wrong in a command-line parse error. CLI11 says "A subcommand is required" or "The
// following arguments were not expected: foo" for a mistyped subcommand; this names it instead,
// by following the words of argv that name subcommands ("bench ik") and prefixing the message
// with the chain found ("walk: ...").
struct UsageProblem {
  std::string chain;    // "lipwalk bench": the subcommands typed, for the --help hint
  std::string message;  // "bench: unknown subcommand 'foo'; one of: ik, loop"
};

UsageProblem DescribeParseError(CLI::App& app, int argc, char** argv, const CLI::ParseError& e) {
  CLI::App* command = &app;
  std::string chain = "lipwalk";
  std::string where;  // "bench: ", empty at the top level
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') break;  // only --help/--version precede a subcommand
    const std::vector<CLI::App*> subcommands = NamedSubcommands(command);
    if (subcommands.empty()) break;  // a positional argument of the command (report DIR)
    CLI::App* next = nullptr;
    for (CLI::App* sub : subcommands) {
      if (sub->check_name(word)) next = sub;
    }
    if (next == nullptr) {
      return {chain, where + "unknown subcommand '" + word + "'; one of: " + NameList(subcommands)};
    }
    command = next;
    chain += " " + word;
    where = chain.substr(std::string("lipwalk ").size()) + ": ";
  }
  const std::vector<CLI::App*> subcommands = NamedSubcommands(command);
  if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && !subcommands.empty() &&
      command->get_require_subcommand_min() > 0) {
    std::string message = where + "missing subcommand; one of: " + NameList(subcommands);
    const std::vector<std::string> ignored = command->remaining();  // e.g. `lipwalk --bogus`
    for (std::size_t k = 0; k < ignored.size(); ++k) {
      message += (k == 0 ? " (not understood: " : " ") + ignored[k];
    }
    return {chain, message + (ignored.empty() ? "" : ")")};
  }
  return {chain, where + e.what()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lipwalk: linear-inverted-pendulum walking with neural adaptation and QP IK"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lipwalk 0.1.0");
  app.footer(kExitCodesFooter);
  lipwalk::app::RegisterLipCommands(app);
  lipwalk::app::RegisterWalkCommand(app);
  lipwalk::app::RegisterBenchCommands(app);
  lipwalk::app::RegisterVideoCommand(app);
  lipwalk::app::RegisterViewCommand(app);
  lipwalk::app::RegisterReportCommand(app);
  lipwalk::app::RegisterExperimentCommand(app);
  lipwalk::app::RegisterModelCommand(app);
  lipwalk::app::RegisterHardwareCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help (the help on stdout) and --version: 0
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that ran and reports its outcome (3: fell) by code
  } catch (const CLI::ParseError& e) {
    const UsageProblem problem = DescribeParseError(app, argc, argv, e);
    std::cerr << "lipwalk: error: " << problem.message << "\n(see `" << problem.chain
              << " --help`)\n";
    return lipwalk::kExitBadInput;
  } catch (const lipwalk::InputError& e) {
    std::cerr << "lipwalk: error: " << e.what() << "\n";
    return lipwalk::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "lipwalk: failed: " << e.what() << "\n";
    return lipwalk::kExitInternal;
  } catch (...) {
    std::cerr << "lipwalk: failed: an unknown internal error\n";
    return lipwalk::kExitInternal;
  }
  return lipwalk::kExitSuccess;
}
