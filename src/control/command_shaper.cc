#include "control/command_shaper.h"

#include <algorithm>
#include <cmath>

namespace lipwalk::control {

void CommandShaper::Update(const WalkCommand& command, bool follow, bool stepping, double dt_s) {
  requested_ = command;
  auto bound = [](double value, double low, double high) {
    return std::isfinite(value) ? std::clamp(value, low, high) : 0.0;
  };
  WalkCommand bounded;
  bounded.vx_mps = bound(command.vx_mps, -envelope_.max_backward_mps, envelope_.max_forward_mps);
  bounded.vy_mps = bound(command.vy_mps, -envelope_.max_lateral_mps, envelope_.max_lateral_mps);
  bounded.yaw_rate_radps =
      bound(command.yaw_rate_radps, -envelope_.max_yaw_rate_radps, envelope_.max_yaw_rate_radps);
  if (bounded.vx_mps != command.vx_mps || bounded.vy_mps != command.vy_mps ||
      bounded.yaw_rate_radps != command.yaw_rate_radps) {
    ++clamps_;
  }
  const WalkCommand wanted = follow ? bounded : WalkCommand{};
  const double max_change = envelope_.acceleration_mps2 * dt_s;
  applied_.vx_mps += std::clamp(wanted.vx_mps - applied_.vx_mps, -max_change, max_change);
  applied_.vy_mps += std::clamp(wanted.vy_mps - applied_.vy_mps, -max_change, max_change);
  const double max_yaw_change = envelope_.yaw_acceleration_radps2 * dt_s;
  applied_.yaw_rate_radps +=
      std::clamp(wanted.yaw_rate_radps - applied_.yaw_rate_radps, -max_yaw_change, max_yaw_change);
  if (stepping) heading_rad_ += applied_.yaw_rate_radps * dt_s;
}

}  // namespace lipwalk::control
