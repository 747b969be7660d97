#pragma once
// Every tunable of the walking controller, one struct per stage, each declaring its fields once
// (key, allowed values, meaning; the default is the member's initializer). These structs are the
// configuration: src/config reads and writes them as the YAML sections of the same names, and
// the stages read them as they are. The why of each value is in docs/tuning.md.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "adaptation/neural_regulator.h"
#include "common/settings.h"
#include "estimation/estimator_settings.h"
#include "ik/qp_ik.h"
#include "lip/step_gains.h"

namespace lipwalk::control {

using settings::Closed;
using settings::OpenClosed;

// Each step's duration: scheduled on the speed, and moved within a window when the footstep law
// would otherwise ask for a step beyond its bounds (after a push). Both on by default; Digit v3
// has its own schedule and no adaptation (docs/step_timing.md).
struct StepTimingSettings {
  bool adapt = true;
  // A step's nominal duration, chosen at its start: gait.step_time_s - this x applied vx walking
  // forward, within [min_step_time_s, max_step_time_s]. 0.03 (both ways) walked 1.0 and -0.9 m/s
  // from stepping in place on 4 seeds each (0: 0.9 and -0.6; 0.05 and 0.1 fell on some:
  // docs/step_timing.md).
  double shortening_s_per_mps = 0.03;
  // The same walking backward, per m/s of -vx; negative lengthens the step: Digit v3 hopped
  // backward on short steps (both feet off the ground 29 % of the time at -0.6 m/s, T 0.29 s).
  double backward_shortening_s_per_mps = 0.03;
  double min_step_time_s = 0.2;
  double max_step_time_s = 0.4;  // with adapt: the latest end
  // With adapt: the end is never moved nearer than this to now (the swing must still get there).
  double min_time_to_touchdown_s = 0.05;
  // With adapt: a step longer than the nominal |u*| + this is retimed, well before the reach clamp
  // footstep.max_step_length_m (retimed only at that clamp, 20 N s forward pushes at 0.5 m/s
  // survived 50 %, at 0.4 m 90 %; docs/step_timing.md).
  double step_length_margin_m = 0.25;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = StepTimingSettings;
    f.Flag("adapt", &S::adapt, "end a step early or late when its placement would be clamped");
    f.Number("shortening_s_per_mps", &S::shortening_s_per_mps, Closed(0.0, 0.2),
             "nominal step time = gait.step_time_s - this x vx, walking forward");
    f.Number("backward_shortening_s_per_mps", &S::backward_shortening_s_per_mps, Closed(-0.2, 0.2),
             "the same x |vx| walking backward; negative: longer steps");
    f.Number("min_step_time_s", &S::min_step_time_s, Closed(0.1, 0.6),
             "shortest step (nominal and adapted)");
    f.Number("max_step_time_s", &S::max_step_time_s, Closed(0.2, 1.0), "latest adapted end");
    f.Number("min_time_to_touchdown_s", &S::min_time_to_touchdown_s, Closed(0.0, 0.2),
             "an adapted end is at least this far from now");
    f.Number("step_length_margin_m", &S::step_length_margin_m, OpenClosed(0.0, 1.0),
             "with adapt: a step longer than the nominal one + this is retimed");
    f.Invariant(
        "max_step_time_s", [](const S& s) { return s.max_step_time_s > s.min_step_time_s; },
        "must be larger than min_step_time_s");
  }
};

// Step timing, the LIP template and the swing foot's path.
struct GaitSettings {
  double step_time_s = 0.3;
  double step_width_m = 0.22;
  // Walking sideways the two widths are w +- |vy| T: the narrow one shrinks with the speed. The
  // nominal width w grows so that the narrow step stays at least this wide (0: w is fixed).
  double min_narrow_step_width_m = 0.0;
  double com_height_m = 0.95;  // LIP z0
  double swing_clearance_m = 0.09;
  double landing_depth_m = 0.003;  // the swing target ends this far below the stance foot
  // Deeper at forward speed: at 1 m/s Digit v3's swing foot met the ground late and the gait
  // hopped (both feet off the ground 13 % of the time); backward a deeper target hopped instead.
  double landing_depth_m_per_mps = 0.0;
  // Waits for the swing foot to finish its motion: switching at the first contact (~0.83 T)
  // landed every step short, a constant mismatch the deadbeat law turns into a speed error.
  double touchdown_min_phase = 0.95;
  double late_touchdown_phase = 1.3;
  // Where the LIP planning takes the step to end, x T (the swing keeps its T). A foot that meets
  // the ground before T switches at touchdown_min_phase: planned at T, those steps are short and
  // the robot walks faster than the template (Digit v3: contact at 0.8 T, 18 % fast).
  double planned_touchdown_phase = 1.0;
  double swing_target_freeze_phase = 0.85;
  // The horizontal motion ends early so that the foot is over its target before it can touch.
  double swing_horizontal_finish_phase = 0.85;
  double stand_s = 1.0;
  double step_in_place_s = 2.0;
  // The CoM velocity keeps its world direction through a stance while the heading turns: plan in
  // the heading half a step past touchdown (the mean heading of the next stance).
  double turn_lookahead_steps = 0.5;
  // Arm swing: each arm's shoulder pitch moves against the leg on its side, by this much per
  // metre of the swing foot's lead over the stance foot (heading frame), so that the arms' yaw
  // momentum offsets the swing leg's instead of the stance foot's friction (at 1 m/s the stance
  // foot twisted up to 0.5 rad a step without it). 0: arms held.
  double arm_swing_rad_per_m = 2.0;
  StepTimingSettings timing;

  // The nominal width w of the frontal orbit at lateral speed `vy_mps` and step time `step_s`.
  double NominalStepWidth_m(double vy_mps, double step_s) const {
    return std::max(step_width_m, min_narrow_step_width_m + std::abs(vy_mps) * step_s);
  }

  // How far below the stance foot the swing target ends at applied forward speed `vx_mps`.
  double LandingDepth_m(double vx_mps) const {
    return landing_depth_m + landing_depth_m_per_mps * std::max(vx_mps, 0.0);
  }

  // Whether the step time follows the speed (timing.*shortening_s_per_mps).
  bool StepTimeScheduled() const {
    return timing.shortening_s_per_mps > 0.0 || timing.backward_shortening_s_per_mps != 0.0;
  }

  // The nominal duration of a step started at applied forward speed `vx_mps`, within
  // [timing.min_step_time_s, timing.max_step_time_s] when scheduled.
  double NominalStepTime_s(double vx_mps) const {
    if (!StepTimeScheduled()) return step_time_s;
    const double shortening_s = vx_mps >= 0.0 ? timing.shortening_s_per_mps * vx_mps
                                              : timing.backward_shortening_s_per_mps * -vx_mps;
    return std::clamp(step_time_s - shortening_s, timing.min_step_time_s, timing.max_step_time_s);
  }

  template <class Fields>
  static void Describe(Fields& f) {
    using S = GaitSettings;
    f.Number("step_time_s", &S::step_time_s, Closed(0.2, 0.6), "step duration T");
    f.Number("step_width_m", &S::step_width_m, Closed(0.1, 0.4), "nominal step width");
    f.Number("com_height_m", &S::com_height_m, Closed(0.6, 1.1), "LIP height z0");
    f.Number("min_narrow_step_width_m", &S::min_narrow_step_width_m, Closed(0.0, 0.3),
             "walking sideways the nominal width grows to keep the narrow step this wide");
    f.Number("swing_clearance_m", &S::swing_clearance_m, Closed(0.02, 0.25),
             "swing apex above the higher of lift-off and landing");
    f.Number("landing_depth_m", &S::landing_depth_m, Closed(0.0, 0.03),
             "swing target below the stance foot");
    f.Number("landing_depth_m_per_mps", &S::landing_depth_m_per_mps, Closed(0.0, 0.03),
             "walking forward the swing target is this much deeper per m/s");
    f.Number("touchdown_min_phase", &S::touchdown_min_phase, Closed(0.3, 1.0),
             "earliest switch on contact, x the swing's duration (T)");
    f.Number("late_touchdown_phase", &S::late_touchdown_phase, Closed(1.0, 2.0),
             "switch anyway, x the swing's duration (T)");
    f.Number("planned_touchdown_phase", &S::planned_touchdown_phase, Closed(0.5, 1.0),
             "the step's end the LIP plans for, x T");
    f.Number("swing_target_freeze_phase", &S::swing_target_freeze_phase, Closed(0.3, 1.0),
             "the landing point stops moving, x T");
    f.Number("swing_horizontal_finish_phase", &S::swing_horizontal_finish_phase, Closed(0.5, 1.0),
             "swing foot's horizontal motion done at, x T");
    f.Number("stand_s", &S::stand_s, Closed(0.0, 10.0), "balance before stepping");
    f.Number("step_in_place_s", &S::step_in_place_s, Closed(0.0, 30.0),
             "stepping in place before the command");
    f.Number("turn_lookahead_steps", &S::turn_lookahead_steps, Closed(0.0, 2.0),
             "turning: steps planned in the heading of touchdown + this x T");
    f.Number("arm_swing_rad_per_m", &S::arm_swing_rad_per_m, Closed(0.0, 5.0),
             "shoulder pitch against the same-side leg, per metre of swing-foot lead");
    f.Section("timing", &S::timing, "step duration: speed schedule and push adaptation");
    f.Invariant(
        "step_time_s",
        [](const S& s) {
          const bool used = s.timing.adapt || s.StepTimeScheduled();
          return !used || (s.timing.min_step_time_s <= s.step_time_s &&
                           s.step_time_s <= s.timing.max_step_time_s);
        },
        "must lie in [timing.min_step_time_s, timing.max_step_time_s] when timing.adapt or "
        "timing.shortening_s_per_mps or backward_shortening_s_per_mps is set");
  }
};

// Blind walking on uneven ground (no map): the ground plane is fitted to the last footholds,
// the CoM and the swing foot's landing are referenced to it, contact is taken where it is made.
struct GroundSettings {
  // Off by default: on flat ground the sole's centre is up to 1-3 cm above the floor after
  // touchdown (the foot rests on an edge), and footholds that noisy tilted the fitted plane by
  // 2-5 % and made the shortened world-mismatch walk fall. false: the flat-floor walker exactly.
  bool adapt = false;
  int footholds = 4;  // fitted: 4 span a step back and forth on each side
  // A slope is estimated only along directions the footholds span by at least this (RMS): in
  // place, the fore-aft slope is unobservable and taken as level.
  double min_spread_m = 0.04;
  double max_slope_deg = 30.0;
  // A step up or down moves the CoM height reference over this time constant, not at once.
  double height_filter_s = 0.1;
  // The sole is taken as a foothold this long after touchdown, once it is flat on the ground.
  double foothold_delay_s = 0.04;
  // Contact this far above the planned landing ends the step from early_touchdown_min_phase on
  // (on flat ground the sole's centre is up to 2.4 cm up at first contact: the foot lands on an
  // edge; 3.5 cm is what the terrain experiment uses). 0: off, the default: the onboard
  // estimator's leg-load contact fires during the swing and ended steps at 0.5 T (fell in 2 s).
  double early_contact_height_m = 0.0;
  double early_touchdown_min_phase = 0.5;
  // An early contact counts once it has lasted this long: a load estimate's blip in the swing
  // (the onboard estimator's) is not a touchdown.
  double early_contact_confirm_s = 0.01;
  // After the planned touchdown without contact the swing foot keeps descending at this speed.
  double late_descent_mps = 0.5;  // with adapt only

  template <class Fields>
  static void Describe(Fields& f) {
    using S = GroundSettings;
    f.Flag("adapt", &S::adapt, "fit the ground to the footholds (false: level at the stance foot)");
    f.Int("footholds", &S::footholds, 2, kMaxFootholds, "footholds the ground plane is fitted to");
    f.Number("min_spread_m", &S::min_spread_m, Closed(0.005, 0.5),
             "slope estimated along directions the footholds span this much (RMS)");
    f.Number("max_slope_deg", &S::max_slope_deg, Closed(0.0, 45.0), "estimated slope bound");
    f.Number("height_filter_s", &S::height_filter_s, Closed(0.0, 2.0),
             "time constant of the CoM height after a step up or down");
    f.Number("foothold_delay_s", &S::foothold_delay_s, Closed(0.0, 0.2),
             "a foothold is the sole this long after touchdown");
    f.Number("early_contact_height_m", &S::early_contact_height_m, Closed(0.0, 0.2),
             "contact this far above the planned landing is an early touchdown (0: off)");
    f.Number("early_touchdown_min_phase", &S::early_touchdown_min_phase, Closed(0.3, 1.0),
             "earliest switch on an early touchdown, x the swing's duration (T)");
    f.Number("early_contact_confirm_s", &S::early_contact_confirm_s, Closed(0.0, 0.1),
             "an early contact counts once it has lasted this long");
    f.Number("late_descent_mps", &S::late_descent_mps, Closed(0.0, 2.0),
             "swing foot descent after the planned touchdown without contact");
  }
  static constexpr int kMaxFootholds = 8;
};

// Commands outside the envelope (or not finite: taken as 0) are clamped, counted and warned
// about; changes are rate limited. Defaults: the largest commands `lipwalk experiment envelope`
// walked 20 s, each ramped to at these rate limits.
struct CommandEnvelope {
  double max_forward_mps = 1.0;
  double max_backward_mps = 0.9;  // |vx| for vx < 0 (walked on onboard with gait.timing)
  double max_lateral_mps = 0.6;   // |vy|
  double max_yaw_rate_radps = 1.0;
  double acceleration_mps2 = 0.5;  // rate limit on vx and vy
  double yaw_acceleration_radps2 = 1.0;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = CommandEnvelope;
    f.Number("max_forward_mps", &S::max_forward_mps, Closed(0.0, 2.0), "largest vx");
    f.Number("max_backward_mps", &S::max_backward_mps, Closed(0.0, 2.0), "largest -vx");
    f.Number("max_lateral_mps", &S::max_lateral_mps, Closed(0.0, 0.6), "largest |vy|");
    f.Number("max_yaw_rate_radps", &S::max_yaw_rate_radps, Closed(0.0, 1.0), "largest |yaw rate|");
    f.Number("acceleration_mps2", &S::acceleration_mps2, Closed(0.01, 5.0),
             "rate limit on vx and vy");
    f.Number("yaw_acceleration_radps2", &S::yaw_acceleration_radps2, Closed(0.01, 10.0),
             "rate limit on the yaw rate");
  }
};

enum class VelocitySource {
  kAngularMomentum,  // ALIP: L about the contact point / (m z0); smooth under leg swing
  kComVelocity,      // the CoM velocity itself; jumps when the 12.9 kg leg swings
};
inline const settings::Names<VelocitySource>& VelocitySourceNames() {
  static const settings::Names<VelocitySource> names = {
      {"angular_momentum", VelocitySource::kAngularMomentum},
      {"com_velocity", VelocitySource::kComVelocity}};
  return names;
}

struct PlaneAdaptation {
  bool adapt = true;

  template <class Fields>
  static void Describe(Fields& f) {
    f.Flow();
    f.Flag("adapt", &PlaneAdaptation::adapt, "the neural regulator corrects the footstep");
  }
};

// Integral action on the walked speed (control/velocity_trim.h): the stride's speed error,
// integrated at gain_per_s, is added to the command the footstep law gets. Forward only: on
// digit_like it cut the drift in place from 0.246 to 0.064 m in 60 s and the overspeed at 0.5
// m/s from 5 % to 1 % (docs/tuning.md); sideways it fought the CoM's circle when Digit v3 turned
// in place (docs/digit_v3.md, "The stance knee's damping and the speed trim").
struct VelocityTrimSettings {
  std::array<double, 2> gain_per_s{0.3, 0.0};  // (x, y) in the heading frame; 0: off
  double limit_mps = 0.1;                      // bound on |trim| per axis
  double max_yaw_rate_radps = 0.05;            // learns on strides turning no faster

  template <class Fields>
  static void Describe(Fields& f) {
    using S = VelocityTrimSettings;
    f.Flow();
    f.Numbers("gain_per_s", &S::gain_per_s, Closed(0.0, 5.0),
              "(forward, sideways) integral gains on the stride's speed error (0: off)");
    f.Number("limit_mps", &S::limit_mps, Closed(0.0, 0.5), "bound on the trim, per axis");
    f.Number("max_yaw_rate_radps", &S::max_yaw_rate_radps, Closed(0.0, 1.0),
             "learns only on strides whose applied yaw rate stays within this");
  }
};

// The footstep law per plane, u = u* + K (x - x*) + phi, and the bounds on the step.
struct FootstepSettings {
  // Sagittal adaptation on: it removes the template's speed undershoot.
  PlaneAdaptation sagittal;
  PlaneAdaptation frontal;
  VelocitySource velocity_source = VelocitySource::kAngularMomentum;
  lip::StepGainKind sagittal_gain = lip::StepGainKind::kDeadbeat;
  lip::StepGainKind frontal_gain = lip::StepGainKind::kDeadbeat;
  double lqr_q_position = 1.0;   // 1/m^2
  double lqr_q_velocity = 1.0;   // s^2/m^2
  double lqr_r_placement = 1.0;  // 1/m^2
  // (p, v) weights of the sagittal error the regulator descends: one correction per step cannot
  // null both components, and (1.2, 1) left the least drift at a zero command.
  std::array<double, 2> sagittal_error_weights{1.2, 1.0};
  double max_step_length_m = 0.6;
  double min_step_width_m = 0.08;  // the feet never cross
  double max_step_width_m = 0.5;
  VelocityTrimSettings velocity_trim;

  lip::StepGainConfig Gain(lip::StepGainKind kind) const {
    return lip::StepGainConfig{kind, lqr_q_position, lqr_q_velocity, lqr_r_placement};
  }

  template <class Fields>
  static void Describe(Fields& f) {
    using S = FootstepSettings;
    f.Section("sagittal", &S::sagittal, "neural regulator on the sagittal plane");
    f.Section("frontal", &S::frontal, "neural regulator on the frontal plane");
    f.Choice("velocity_source", &S::velocity_source, VelocitySourceNames(),
             "LIP velocity estimate");
    f.Choice("sagittal_gain", &S::sagittal_gain, lip::StepGainKindNames(), "footstep gain K");
    f.Choice("frontal_gain", &S::frontal_gain, lip::StepGainKindNames(), "footstep gain K");
    f.Number("lqr_q_position", &S::lqr_q_position, Closed(0.0, 1e6), "LQR weight, position");
    f.Number("lqr_q_velocity", &S::lqr_q_velocity, Closed(0.0, 1e6), "LQR weight, velocity");
    f.Number("lqr_r_placement", &S::lqr_r_placement, Closed(1e-6, 1e6),
             "LQR weight, footstep correction");
    f.Numbers("sagittal_error_weights", &S::sagittal_error_weights, Closed(0.0, 10.0),
              "(position, velocity) weights of the error the sagittal regulator descends");
    f.Number("max_step_length_m", &S::max_step_length_m, OpenClosed(0.0, 1.0), "bound on |u_x|");
    f.Number("min_step_width_m", &S::min_step_width_m, Closed(0.0, 0.3),
             "the swing foot lands at least this far to its side");
    f.Number("max_step_width_m", &S::max_step_width_m, Closed(0.1, 1.0), "bound on |u_y|");
    f.Section("velocity_trim", &S::velocity_trim,
              "integral action on the walked speed: the command the footstep law gets");
    f.Invariant(
        "max_step_width_m", [](const S& s) { return s.max_step_width_m > s.min_step_width_m; },
        "must be larger than min_step_width_m");
  }
};

// What the IK's joint velocity is integrated onto to get the next joint reference.
enum class ReferenceIntegration {
  kPreviousReference,  // q_d <- q_d + dt qdot_d, re-synchronized at stance switches
  kMeasured,           // q_d = q + dt qdot_d (the paper's text)
  // The loaded legs (the stance leg; both while standing) from the measurement, the swing leg
  // and the arms from the previous reference: a leg held by the ground must not wind its
  // reference up against it (Digit v3's springs and rods make that wind-up oscillate), a leg
  // in the air should track its path. While standing the foot motors keep their reference
  // (they hold the CoM over the feet).
  kMeasuredWhenLoaded,
};
inline const settings::Names<ReferenceIntegration>& ReferenceIntegrationNames() {
  static const settings::Names<ReferenceIntegration> names = {
      {"previous_reference", ReferenceIntegration::kPreviousReference},
      {"measured", ReferenceIntegration::kMeasured},
      {"measured_when_loaded", ReferenceIntegration::kMeasuredWhenLoaded}};
  return names;
}

struct JointGains {
  double kp_Nm_per_rad = 0.0;
  double kd_Nms_per_rad = 0.0;
  // The drive's damping limit (Digit's low-level API reports one per motor): with
  // pd.damping_in_drive the Kd above it stays in the controller's torque, on the measured rate.
  double drive_kd_max_Nms_per_rad = 500.0;

  template <class Fields>
  static void Describe(Fields& f) {
    f.Flow();
    f.Number("kp", &JointGains::kp_Nm_per_rad, Closed(0.0, 5000.0), "Nm/rad");
    f.Number("kd", &JointGains::kd_Nms_per_rad, Closed(0.0, 500.0), "Nm s/rad");
    f.Number("drive_kd_max", &JointGains::drive_kd_max_Nms_per_rad, Closed(0.0, 500.0), "Nm s/rad");
  }
};

// Joint output: the reference q_d, PD with feed-forward, the limp stance ankle.
struct PdSettings {
  ReferenceIntegration reference_integration = ReferenceIntegration::kPreviousReference;
  double max_reference_offset_rad = 0.5;  // clamp on |q_d - q|
  JointGains hip_roll{500, 100};
  JointGains hip_yaw{600, 30};  // holds the torso's yaw against the swing leg's reaction
  JointGains hip_pitch{600, 100};
  JointGains knee{600, 100};
  JointGains ankle{200, 5};  // swing ankle; the stance ankle gets zero torque
  JointGains arm{100, 10};
  // Where the Kd term runs. In the controller it acts on the measured rates, behind the sensing
  // and actuation delays, which bound Kd; in the drives (the low-level API's velocity target and
  // damping fields) it acts on the drive's own encoder at the drive's rate, beyond those delays.
  bool damping_in_drive = false;
  double stance_kd_ramp_s = 0.015;  // Kd right after touchdown would kick the new stance leg
  // Factor on the knee's Kd while its leg stands. Behind a series spring (Digit v3's shin) a
  // stiff motor-side damper holds the knee to the IK's rigid-leg rate, and the body bounces on
  // the spring; with a weak one the stance knee is nearly torque driven (the feed-forward).
  double stance_knee_kd_scale = 1.0;
  // Swing leg feed-forward: the inverse-dynamics rows of the swing leg for the low-passed rate of
  // change of the IK's qdot_d; without it the PD lags 4-5 cm at the foot.
  bool swing_feedforward = true;
  // Feed-forward on every motor through the loop closures (control/gravity_compensation.h): the
  // torques that hold the measured pose, the weight through the stance sole, and with
  // swing_feedforward the IK's acceleration too. Digit v3's compliant closed-chain legs need it.
  bool gravity_feedforward = false;
  // Gravity feed-forward while stepping: the ground's force also pushes the CoM toward its height
  // (a vertical spring-damper on the CoM, 1/s^2 and 1/s; 0: the weight only).
  double support_height_kp_per_s2 = 0.0;
  double support_height_kd_per_s = 0.0;
  double feedforward_acceleration_filter_s = 0.01;
  double feedforward_scale = 1.0;
  double damping_mode_kd_Nms_per_rad = 20.0;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = PdSettings;
    f.Choice("reference_integration", &S::reference_integration, ReferenceIntegrationNames(),
             "q_d integrates from");
    f.Number("max_reference_offset_rad", &S::max_reference_offset_rad, OpenClosed(0.0, 2.0),
             "clamp on |q_d - q|");
    f.Section("hip_roll", &S::hip_roll, "");
    f.Section("hip_yaw", &S::hip_yaw, "");
    f.Section("hip_pitch", &S::hip_pitch, "");
    f.Section("knee", &S::knee, "");
    f.Section("ankle", &S::ankle, "swing ankle; the stance ankle gets no torque");
    f.Section("arm", &S::arm, "");
    f.Flag("damping_in_drive", &S::damping_in_drive,
           "the Kd term runs in the motor drives (velocity target and damping), not in the torque");
    f.Number("stance_kd_ramp_s", &S::stance_kd_ramp_s, Closed(0.0, 0.1),
             "new stance leg's Kd ramps from 0");
    f.Number("stance_knee_kd_scale", &S::stance_knee_kd_scale, Closed(0.0, 1.0),
             "factor on the knee's Kd while its leg stands");
    f.Flag("swing_feedforward", &S::swing_feedforward, "inverse-dynamics torque on the swing leg");
    f.Flag("gravity_feedforward", &S::gravity_feedforward,
           "gravity (and with swing_feedforward the IK's acceleration) torque on every motor, "
           "through the loop closures");
    f.Number("support_height_kp_per_s2", &S::support_height_kp_per_s2, Closed(0.0, 1000.0),
             "gravity feed-forward: CoM height stiffness through the ground force");
    f.Number("support_height_kd_per_s", &S::support_height_kd_per_s, Closed(0.0, 100.0),
             "gravity feed-forward: CoM vertical damping through the ground force");
    f.Number("feedforward_acceleration_filter_s", &S::feedforward_acceleration_filter_s,
             Closed(0.0, 1.0), "low-pass time constant of the desired joint acceleration");
    f.Number("feedforward_scale", &S::feedforward_scale, Closed(0.0, 2.0),
             "factor on the feed-forward torque");
    f.Number("damping_mode_kd_Nms_per_rad", &S::damping_mode_kd_Nms_per_rad, Closed(0.0, 500.0),
             "joint damping after a fall or a fault");
  }
};

// The regulator's footstep correction bound for walking: the sagittal mismatch to cancel is
// 5-8 cm per step at 0.2-0.3 m/s.
inline adaptation::RegulatorConfig WalkingRegulatorDefaults() {
  adaptation::RegulatorConfig config;
  config.phi_max_m = 0.10;
  return config;
}

struct WalkingSettings {
  // The one control period: the controller, the IK and the robot backend all read it.
  double control_period_s = 0.001;
  CommandEnvelope envelope;
  GaitSettings gait;
  FootstepSettings footstep;
  adaptation::RegulatorConfig regulator = WalkingRegulatorDefaults();
  ik::IkSettings ik;
  PdSettings pd;
  GroundSettings ground;
  // What the robot's sensors give (docs/estimation.md): every acceptance run passes on it.
  estimation::EstimatorKind estimator = estimation::EstimatorKind::kOnboard;
  estimation::EstimatorSettings estimation;

  template <class Fields>
  static void Describe(Fields& f) {
    using S = WalkingSettings;
    f.Number("control_period_s", &S::control_period_s, Closed(0.0005, 0.01),
             "control tick: controller, IK and backend");
    f.Section("envelope", &S::envelope, "command limits: clamped beyond, rate limited");
    f.Section("gait", &S::gait, "step timing and geometry");
    f.Section("footstep", &S::footstep, "footstep controller");
    f.Section("regulator", &S::regulator, "neural regulator of the footstep");
    f.Section("ik", &S::ik, "QP inverse kinematics: task weights and gains (1/s)");
    f.Section("pd", &S::pd, "joint reference and PD: kp [0, 5000] Nm/rad, kd [0, 500] Nm s/rad");
    f.Section("ground", &S::ground, "blind walking on uneven ground: the fitted ground plane");
    f.Choice("estimator", &S::estimator, estimation::EstimatorKindNames(),
             "what the controller walks on: truth (simulator), onboard, robot (its own estimate)");
    f.Section("estimation", &S::estimation, "the onboard state estimator");
  }
};

}  // namespace lipwalk::control
