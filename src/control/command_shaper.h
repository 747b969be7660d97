#pragma once
// Stage 1 of the controller: the user's command becomes the applied command. Clamped to the
// envelope (every clamped tick counted; a command that is not finite is taken as 0), held at
// zero until the start-up is over or once a stop is requested, rate limited, and its yaw rate
// integrated into the commanded heading while stepping.

#include "control/walking_settings.h"

namespace lipwalk::control {

// Velocities in the heading frame H (x forward along the commanded heading, z up), yaw rate
// about z.
struct WalkCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

class CommandShaper {
 public:
  explicit CommandShaper(const CommandEnvelope& envelope) : envelope_(envelope) {}

  // One tick, `dt_s` after the last. `follow` false: the wanted command is zero (start-up or
  // stopping); `stepping`: the heading integrates the applied yaw rate.
  void Update(const WalkCommand& requested, bool follow, bool stepping, double dt_s);

  const WalkCommand& applied() const { return applied_; }
  const WalkCommand& requested() const { return requested_; }
  double heading_rad() const { return heading_rad_; }
  // The commanded heading `lookahead_s` from now, at the current yaw rate.
  double HeadingAhead_rad(double lookahead_s) const {
    return heading_rad_ + applied_.yaw_rate_radps * lookahead_s;
  }
  int clamps() const { return clamps_; }

 private:
  CommandEnvelope envelope_;
  WalkCommand requested_;
  WalkCommand applied_;
  double heading_rad_ = 0.0;
  int clamps_ = 0;
};

}  // namespace lipwalk::control
