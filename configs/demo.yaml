# The default demo (what `lipwalk walk` runs with no --config): stand, step in place, then walk
# forward at 0.1 and 0.2 m/s; 30 s. Every key is listed with its default, so this file is also
# the reference of the format: a key left out of a configuration takes the value shown here.
# Units are in the key names; the comments give the allowed values.

sim:
  duration_s: 30          # (0, 3600]; the default is 60, the demo is shorter
  seed: 1                 # integer >= 0; seeds every random draw of the run
  model: ""               # scene MJCF path; empty: the shipped models/scene.xml
  log_rate_hz: 100        # rows per second of log.csv, [10, 1000]
  friction: 1.0           # floor sliding friction coefficient, [0.05, 3]
  stop_at_end_s: 4.0      # the last seconds: clean stop, stepping in place (0: to the end)

# Piecewise-constant velocity command: each entry holds from t_s (simulated time) until the next;
# sorted by t_s. vx [-1.5, 1.5], vy [-0.6, 0.6] (+y left), yaw_rate_radps [-1, 1], velocities in
# the heading frame. The controller clamps the command to its envelope (below) with a warning and
# rate-limits it. The first 3 s are the start-up whatever the command.
command:
  - {t_s: 0.0, vx_mps: 0.0, vy_mps: 0.0, yaw_rate_radps: 0.0}
  - {t_s: 3.0, vx_mps: 0.1, vy_mps: 0.0, yaw_rate_radps: 0.0}
  - {t_s: 15.0, vx_mps: 0.2, vy_mps: 0.0, yaw_rate_radps: 0.0}

# The controller's command envelope: the largest commands `lipwalk experiment envelope` walked
# for 20 s (beyond them: clamped, counted, one warning); changes are rate limited.
envelope:
  max_forward_mps: 1.0          # [0, 1.5]
  max_backward_mps: 0.8         # [0, 1.5], the largest -vx
  max_lateral_mps: 0.6          # [0, 0.6], the largest |vy|
  max_yaw_rate_radps: 1.0       # [0, 1]
  acceleration_mps2: 0.5        # rate limit on vx and vy, [0.01, 5]
  yaw_acceleration_radps2: 1.0  # rate limit on the yaw rate, [0.01, 10]

# External forces on the torso, world frame: |force components| <= 2000 N, duration (0, 5] s.
# For example: - {t_s: 20.0, force_N: [0.0, 50.0, 0.0], duration_s: 0.1}
disturbances: []

gait:
  step_time_s: 0.3          # step duration T, [0.2, 0.6]
  step_width_m: 0.22        # nominal step width, [0.1, 0.4]
  com_height_m: 0.95        # LIP height z0, [0.6, 1.1]
  swing_clearance_m: 0.09   # swing foot apex, [0.02, 0.25]
  landing_depth_m: 0.003    # swing target below the floor, [0, 0.03]
  touchdown_min_phase: 0.95 # earliest stance switch on contact, fraction of T, [0.3, 1]
  swing_horizontal_finish_phase: 0.85 # swing foot's horizontal motion done at, x T, [0.3, 1]
  late_touchdown_phase: 1.3 # switch without contact at this fraction of T, [1, 2]
  stand_s: 1.0              # balance before stepping, [0, 10]
  step_in_place_s: 2.0      # stepping in place before the command applies, [0, 30]
  turn_lookahead_steps: 0.5 # turning: plan in the heading of touchdown + this x T, [0, 2]

footstep:
  sagittal: {adapt: true}   # neural regulator on the sagittal footstep
  frontal: {adapt: true}    # neural regulator on the frontal footstep
  velocity_source: angular_momentum  # angular_momentum | com_velocity
  sagittal_gain: deadbeat   # footstep gain K: deadbeat (the paper) | lqr
  frontal_gain: deadbeat
  lqr_q_position: 1.0       # LQR weights on the pre-impact error, [0, 1e6]
  lqr_q_velocity: 1.0
  lqr_r_placement: 1.0      # LQR weight on the footstep correction, [1e-6, 1e6]

regulator:
  hidden_units: 24          # integer in [1, 64]
  learning_rate: 0.2        # normalized step: fraction of the one-step correction, [0, 0.5]
  output_limit_m: 0.1       # bound on the footstep correction, (0, 0.5]
  seed: 7                   # initial weights, integer >= 0

# QP inverse kinematics: task weights in [0, 1e6], task gains in 1/s in [0, 1000].
ik:
  reference_integration: previous_reference  # previous_reference | measured
  com_height_weight: 100
  com_height_gain: 10
  com_xy_weight: 1
  com_xy_gain: 1
  com_xy_weight_standing: 100
  com_xy_gain_standing: 5
  torso_weight: 100
  torso_gain: 20
  swing_position_weight: 100
  swing_position_gain: 30
  swing_orientation_weight: 30
  swing_orientation_gain: 20
  posture_weight: 0.01
  arm_posture_weight: 1
  damping: 1.0e-3
  max_reference_offset_rad: 0.5  # clamp on |q_d - q|, (0, 2]

# Joint PD: kp in Nm/rad [0, 5000], kd in Nm s/rad [0, 500].
pd:
  hip_roll: {kp: 500, kd: 100}
  hip_yaw: {kp: 600, kd: 30}
  hip_pitch: {kp: 600, kd: 100}
  knee: {kp: 600, kd: 100}
  ankle: {kp: 200, kd: 5}   # swing ankle; the stance ankle gets zero torque
  arm: {kp: 100, kd: 10}
  stance_kd_ramp_s: 0.015   # the new stance leg's Kd ramps from 0 over this time, [0, 0.1]
