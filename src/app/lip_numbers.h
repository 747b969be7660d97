#pragma once
// The LIP template's numbers that `lipwalk lip` prints (cli_lip.cc), for the command line and
// the Python binding alike.

#include <nlohmann/json.hpp>

namespace lipwalk::app {

// The inputs of `lipwalk lip`, with its defaults (the robot's: Digit-like).
struct LipInputs {
  double z0_m = 0.95;        // CoM height over the stance foot
  double step_time_s = 0.3;  // step duration T
  double vx_mps = 0.0;       // commanded forward velocity
  double vy_mps = 0.0;       // commanded lateral velocity
  double width_m = 0.22;     // nominal step width
};

// lambda, the orbital-line slopes, d2, the deadbeat gain and the P1 / P2 targets and
// placements. Each input is range-checked; InputError names it by its flag ("--z0 ...").
nlohmann::json LipNumbers(const LipInputs& inputs);

}  // namespace lipwalk::app
