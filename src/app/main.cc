// lipwalk: a LIP footstep controller with a neural adaptive regulator and a QP inverse
// kinematics that makes a Digit-like biped walk in MuJoCo. This is the one binary; every
// capability is a subcommand (see `lipwalk --help`).

#include <iostream>

#include "app/commands.h"
#include "common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"lipwalk: linear-inverted-pendulum walking with neural adaptation and QP IK"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lipwalk 0.1.0");
  lipwalk::app::RegisterLipCommands(app);
  lipwalk::app::RegisterWalkCommand(app);
  lipwalk::app::RegisterBenchCommands(app);
  lipwalk::app::RegisterVideoCommand(app);
  lipwalk::app::RegisterViewCommand(app);
  lipwalk::app::RegisterReportCommand(app);
  lipwalk::app::RegisterExperimentCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that ran and reports its outcome by exit code
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // usage errors: CLI11 prints the message, exit code is non-zero
  } catch (const lipwalk::InputError& e) {
    std::cerr << "lipwalk: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lipwalk: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
