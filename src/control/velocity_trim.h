#pragma once
// Stage 1b of the controller: integral action on the walked speed. The footstep law drives the
// pre-impact LIP state to the command's orbit, but a robot that is not a LIP can sit on that
// orbit and still walk at another speed (Digit v3 walks 0.54 m/s for 0.5 and creeps 5 mm/s in
// place with a zero pre-impact error: the realized steps differ from the planned ones by a bias
// the state at impact does not show). At each touchdown the stride's measured CoM displacement
// (the last two steps, which cancels the step-to-step sway) is compared with the commanded one;
// the difference, per second of stride, is integrated into a trim added to the applied
// command the planner sees. Bounded by limit_mps per axis (touchdowns at the bound counted); a
// stride's error counts only up to that bound too (a push is not a bias). It learns only on
// steady straight strides: the applied velocity within kSteadyCommandRange_mps throughout (a
// robot lags a ramped command: learning that, digit_like overshot and fell accelerating to 1.0
// m/s) and the applied yaw rate within max_yaw_rate_radps (turning, the CoM circles the turn's
// centre: Digit v3 in place at 0.5 rad/s moves 2.8 cm/s sideways, no bias of the gait either).
// Heading frame H: x along the commanded heading, z up; W the world frame.

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "control/command_shaper.h"
#include "control/walking_settings.h"

namespace lipwalk::control {

class VelocityTrim {
 public:
  explicit VelocityTrim(const VelocityTrimSettings& settings) : settings_(settings) {}

  // Every stepping tick: the commanded displacement grows by the applied velocity (heading
  // frame at `heading_rad`) over `dt_s`.
  void Accumulate(const WalkCommand& applied, double heading_rad, double dt_s);
  // At each touchdown, the CoM where it is (world frame) and the commanded heading; `learn`
  // false: the touchdown is recorded, the trim held.
  void OnTouchdown(const Eigen::Vector2d& com_W, double heading_rad, bool learn = true);

  // The command the footstep law is given: applied + trim (the yaw rate untouched).
  WalkCommand Trimmed(const WalkCommand& applied) const;
  const Eigen::Vector2d& trim_H_mps() const { return trim_H_mps_; }
  int limits() const { return limits_; }

 private:
  // What a step's applied command did: its largest |yaw rate| and its velocity's range (heading
  // frame); empty until a tick is added.
  struct CommandRange {
    double max_yaw_rate_radps = 0.0;
    Eigen::Vector2d min_H_mps = Eigen::Vector2d::Constant(HUGE_VAL);
    Eigen::Vector2d max_H_mps = Eigen::Vector2d::Constant(-HUGE_VAL);

    void Add(const WalkCommand& applied);
    CommandRange Merged(const CommandRange& other) const;
    double VelocitySpread_mps() const { return (max_H_mps - min_H_mps).maxCoeff(); }
  };
  struct Touchdown {
    Eigen::Vector2d com_W = Eigen::Vector2d::Zero();
    Eigen::Vector2d commanded_W = Eigen::Vector2d::Zero();  // commanded displacement so far
    double time_s = 0.0;
    CommandRange step;  // the step that ended here
  };
  static constexpr double kSteadyCommandRange_mps = 0.02;
  bool SteadyStraightStride(const Touchdown& now) const;

  VelocityTrimSettings settings_;
  Eigen::Vector2d commanded_W_ = Eigen::Vector2d::Zero();
  double time_s_ = 0.0;
  CommandRange step_;                // since the latest touchdown
  std::array<Touchdown, 2> last_{};  // [0]: the latest touchdown, [1]: the one before
  int touchdowns_ = 0;
  Eigen::Vector2d trim_H_mps_ = Eigen::Vector2d::Zero();
  int limits_ = 0;
};

}  // namespace lipwalk::control
