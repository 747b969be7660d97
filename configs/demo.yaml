# The default demo (what `lipwalk walk` runs with no --config): stand, step in place, then walk
# forward at 0.1 and 0.2 m/s; 30 s. Every key is listed with its default, so this file is also
# the reference of the format: a key left out of a configuration takes the value shown here.
# Units are in the key names; the comments give each key's meaning and allowed values. The
# effective configuration a run writes (config.yaml) has this same form.
#
# Commands are velocities in the heading frame; the controller clamps them to its envelope with
# a warning and rate-limits them; the first gait.stand_s + gait.step_in_place_s seconds are the
# start-up whatever the command. Disturbances are forces on the torso in the world frame, e.g.
#   disturbances:
#     - {t_s: 20.0, force_N: [0.0, 50.0, 0.0], duration_s: 0.1}
#
# The world: section is what the simulated world has that the controller's model does not
# (friction, terrain, a payload, the robot's sensor models, actuation latency, a measurement
# fault); its defaults are the world as modelled, seen through Digit-like sensors (quantized
# encoders, a noisy and biased IMU, 1 ms latency: docs/estimation.md). The controller walks on
# `estimator:` (onboard: its own state estimate from those sensors). Terrains other than flat
# need sim.model: models/scene_terrain.xml (Digit v3: models/scene_terrain_digit_v3.xml), e.g.
#   world:
#     terrain: {kind: slope, slope_deg: 10.0, start_x_m: 1.0}      # + uphill along +x
#     terrain: {kind: cross_slope, slope_deg: 5.0, start_x_m: 1.0} # + rises toward +y
#     terrain: {kind: step, height_m: 0.05, start_x_m: 1.5}        # + up, - down
#     terrain: {kind: bumps, height_m: 0.02, cell_m: 0.1, start_x_m: 1.0}  # seeded by sim.seed
# A terrain key the kind does not use is ignored.
sim:                                # simulation
  duration_s: 30                    # simulated time; (0, 3600]
  seed: 1                           # seeds every random draw of the run; integer >= 0
  model: ""                         # scene MJCF path; empty: the shipped models/scene.xml
  log_rate_hz: 100                  # rows per second of log.csv; [10, 1000]
  stop_at_end_s: 4                  # last seconds: clean stop, stepping in place (0: walk to the end); [0, 3600]
command:                            # piecewise-constant velocity schedule, sorted by t_s
  - {t_s: 0, vx_mps: 0, vy_mps: 0, yaw_rate_radps: 0}
  - {t_s: 3, vx_mps: 0.1, vy_mps: 0, yaw_rate_radps: 0}
  - {t_s: 15, vx_mps: 0.2, vy_mps: 0, yaw_rate_radps: 0}
disturbances: []                    # forces on the torso, in any order
world:                              # the simulated world's departures from the model
  friction: 1                       # ground sliding friction coefficient; [0.05, 3]
  terrain: {kind: flat, slope_deg: 0, height_m: 0.02, cell_m: 0.1, start_x_m: 1}  # the ground
  payload: {mass_kg: 0, com_offset_m: [0, 0, 0]}  # payload on the torso (world only)
  sensors:                          # the robot's sensor models, seeded by sim.seed
    encoder_resolution_rad: 2.396844980841822e-05  # joint encoder quantum (2 pi / 2^18: an 18-bit absolute encoder); 0: exact; [0, 0.1]
    encoder_noise_rad: 0            # joint position white noise, std; [0, 0.1]
    joint_velocity: differentiated  # joint rates: differentiated encoders, or the simulator's exact rates; one of differentiated | exact
    joint_velocity_filter_s: 0.001  # low-pass time constant on the differentiated encoders; [0, 0.1]
    joint_velocity_noise_radps: 0   # joint velocity white noise, std; [0, 1]
    torque_noise_Nm: 0.5            # white noise on the drives' reported torque, std; [0, 50]
    imu_tilt_noise_rad: 0.001       # IMU orientation roll / pitch white noise, std; [0, 0.1]
    imu_yaw_drift_radps: 5e-05      # IMU orientation heading drift rate; [0, 0.1]
    gyro_noise_radps: 0.002         # gyro white noise, std, each axis; [0, 1]
    gyro_bias_walk_radps_per_sqrt_s: 2e-05  # gyro bias random walk; [0, 0.1]
    accelerometer_noise_mps2: 0.05  # accelerometer white noise, std, each axis; [0, 10]
    accelerometer_bias_mps2: 0.05   # std of the accelerometer's constant bias per axis; [0, 10]
    latency_ticks: 1                # every reading is this many control ticks old; integer in [0, 20]
    robot_estimate: {velocity_noise_mps: 0.02, velocity_bias_mps: 0.01}  # error of the robot's own base estimate (estimator: robot)
  actuation_delay_ticks: 0          # torques reach the motors this many control ticks late; integer in [0, 20]
  measurement_fault: {t_s: 0, ticks: 0}  # invalid measurements from t_s on
control_period_s: 0.001             # control tick: controller, IK and backend; [5e-04, 0.01]
envelope:                           # command limits: clamped beyond, rate limited
  max_forward_mps: 1                # largest vx; [0, 2]
  max_backward_mps: 0.9             # largest -vx; [0, 2]
  max_lateral_mps: 0.6              # largest |vy|; [0, 0.6]
  max_yaw_rate_radps: 1             # largest |yaw rate|; [0, 1]
  acceleration_mps2: 0.5            # rate limit on vx and vy; [0.01, 5]
  yaw_acceleration_radps2: 1        # rate limit on the yaw rate; [0.01, 10]
gait:                               # step timing and geometry
  step_time_s: 0.3                  # step duration T; [0.2, 0.6]
  step_width_m: 0.22                # nominal step width; [0.1, 0.4]
  com_height_m: 0.95                # LIP height z0; [0.6, 1.1]
  min_narrow_step_width_m: 0        # walking sideways the nominal width grows to keep the narrow step this wide; [0, 0.3]
  swing_clearance_m: 0.09           # swing apex above the higher of lift-off and landing; [0.02, 0.25]
  landing_depth_m: 0.003            # swing target below the stance foot; [0, 0.03]
  landing_depth_m_per_mps: 0        # walking forward the swing target is this much deeper per m/s; [0, 0.03]
  touchdown_min_phase: 0.95         # earliest switch on contact, x the swing's duration (T); [0.3, 1]
  late_touchdown_phase: 1.3         # switch anyway, x the swing's duration (T); [1, 2]
  planned_touchdown_phase: 1        # the step's end the LIP plans for, x T; [0.5, 1]
  swing_target_freeze_phase: 0.85   # the landing point stops moving, x T; [0.3, 1]
  swing_horizontal_finish_phase: 0.85  # swing foot's horizontal motion done at, x T; [0.5, 1]
  stand_s: 1                        # balance before stepping; [0, 10]
  step_in_place_s: 2                # stepping in place before the command; [0, 30]
  turn_lookahead_steps: 0.5         # turning: steps planned in the heading of touchdown + this x T; [0, 2]
  arm_swing_rad_per_m: 2            # shoulder pitch against the same-side leg, per metre of swing-foot lead; [0, 5]
  timing:                           # step duration: speed schedule and push adaptation
    adapt: true                     # end a step early or late when its placement would be clamped; true | false
    shortening_s_per_mps: 0.03      # nominal step time = gait.step_time_s - this x vx, walking forward; [0, 0.2]
    backward_shortening_s_per_mps: 0.03  # the same x |vx| walking backward; negative: longer steps; [-0.2, 0.2]
    min_step_time_s: 0.2            # shortest step (nominal and adapted); [0.1, 0.6]
    max_step_time_s: 0.4            # latest adapted end; [0.2, 1]
    min_time_to_touchdown_s: 0.05   # an adapted end is at least this far from now; [0, 0.2]
    step_length_margin_m: 0.25      # with adapt: a step longer than the nominal one + this is retimed; (0, 1]
footstep:                           # footstep controller
  sagittal: {adapt: true}           # neural regulator on the sagittal plane
  frontal: {adapt: true}            # neural regulator on the frontal plane
  velocity_source: angular_momentum # LIP velocity estimate; one of angular_momentum | com_velocity
  sagittal_gain: deadbeat           # footstep gain K; one of deadbeat | lqr
  frontal_gain: deadbeat            # footstep gain K; one of deadbeat | lqr
  lqr_q_position: 1                 # LQR weight, position; [0, 1000000]
  lqr_q_velocity: 1                 # LQR weight, velocity; [0, 1000000]
  lqr_r_placement: 1                # LQR weight, footstep correction; [1e-06, 1000000]
  sagittal_error_weights: [1.2, 1]  # (position, velocity) weights of the error the sagittal regulator descends; 2 numbers, each in [0, 10]
  max_step_length_m: 0.6            # bound on |u_x|; (0, 1]
  min_step_width_m: 0.08            # the swing foot lands at least this far to its side; [0, 0.3]
  max_step_width_m: 0.5             # bound on |u_y|; [0.1, 1]
  velocity_trim: {gain_per_s: [0.3, 0], limit_mps: 0.1, max_yaw_rate_radps: 0.05}  # integral action on the walked speed: the command the footstep law gets
regulator:                          # neural regulator of the footstep
  hidden_units: 24                  # neurons in the hidden layer; integer in [1, 64]
  learning_rate: 0.2                # normalized learning rate: fraction of the one-step least-squares correction; [0, 0.5]
  output_limit_m: 0.1               # bound on the footstep correction |phi|; (0, 0.5]
  position_scale_m: 0.2             # input scale of the pre-impact position; (0, 10]
  velocity_scale_mps: 0.5           # input scale of the pre-impact velocity; (0, 10]
  command_scale_mps: 0.5            # input scale of the commanded velocity; (0, 10]
  input_weight_std: 0.5             # standard deviation of the fixed input weights V; (0, 10]
  output_weight_norm_max: 1         # bound on |W|; (0, 100]
  seed: 7                           # draws the fixed input weights V; integer >= 0
ik:                                 # QP inverse kinematics: task weights and gains (1/s)
  com_height: {weight: 100, gain_per_s: 10}  # CoM height over the stance foot
  com_horizontal: {weight: 1, gain_per_s: 1}  # CoM horizontal, walking
  com_horizontal_standing: {weight: 100, gain_per_s: 5}  # CoM horizontal, standing
  torso_orientation: {weight: 100, gain_per_s: 20}  # torso upright, along the heading
  swing_position: {weight: 100, gain_per_s: 30}  # swing foot position
  swing_orientation: {weight: 30, gain_per_s: 20}  # swing foot orientation
  posture: {weight: 0.01, gain_per_s: 5}  # leg joints toward the nominal posture
  arm_posture: {weight: 1, gain_per_s: 5}  # arm joints toward the nominal posture
  damping: 0.001                    # weight on |qdot_d|^2; [0, 1000000]
  max_qp_iterations: 200            # QP iteration limit; integer in [1, 100000]
pd:                                 # joint reference and PD: kp [0, 5000] Nm/rad, kd [0, 500] Nm s/rad
  reference_integration: previous_reference  # q_d integrates from; one of previous_reference | measured | measured_when_loaded
  max_reference_offset_rad: 0.5     # clamp on |q_d - q|; (0, 2]
  hip_roll: {kp: 500, kd: 100, drive_kd_max: 500}
  hip_yaw: {kp: 600, kd: 30, drive_kd_max: 500}
  hip_pitch: {kp: 600, kd: 100, drive_kd_max: 500}
  knee: {kp: 600, kd: 100, drive_kd_max: 500}
  ankle: {kp: 200, kd: 5, drive_kd_max: 500}  # swing ankle; the stance ankle gets no torque
  arm: {kp: 100, kd: 10, drive_kd_max: 500}
  damping_in_drive: false           # the Kd term runs in the motor drives (velocity target and damping), not in the torque; true | false
  stance_kd_ramp_s: 0.015           # new stance leg's Kd ramps from 0; [0, 0.1]
  stance_knee_kd_scale: 1           # factor on the knee's Kd while its leg stands; [0, 1]
  swing_feedforward: true           # inverse-dynamics torque on the swing leg; true | false
  gravity_feedforward: false        # gravity (and with swing_feedforward the IK's acceleration) torque on every motor, through the loop closures; true | false
  support_height_kp_per_s2: 0       # gravity feed-forward: CoM height stiffness through the ground force; [0, 1000]
  support_height_kd_per_s: 0        # gravity feed-forward: CoM vertical damping through the ground force; [0, 100]
  feedforward_acceleration_filter_s: 0.01  # low-pass time constant of the desired joint acceleration; [0, 1]
  feedforward_scale: 1              # factor on the feed-forward torque; [0, 2]
  damping_mode_kd_Nms_per_rad: 20   # joint damping after a fall or a fault; [0, 500]
ground:                             # blind walking on uneven ground: the fitted ground plane
  adapt: false                      # fit the ground to the footholds (false: level at the stance foot); true | false
  footholds: 4                      # footholds the ground plane is fitted to; integer in [2, 8]
  min_spread_m: 0.04                # slope estimated along directions the footholds span this much (RMS); [0.005, 0.5]
  max_slope_deg: 30                 # estimated slope bound; [0, 45]
  height_filter_s: 0.1              # time constant of the CoM height after a step up or down; [0, 2]
  foothold_delay_s: 0.04            # a foothold is the sole this long after touchdown; [0, 0.2]
  early_contact_height_m: 0         # contact this far above the planned landing is an early touchdown (0: off); [0, 0.2]
  early_touchdown_min_phase: 0.5    # earliest switch on an early touchdown, x the swing's duration (T); [0.3, 1]
  early_contact_confirm_s: 0.01     # an early contact counts once it has lasted this long; [0, 0.1]
  late_descent_mps: 0.5             # swing foot descent after the planned touchdown without contact; [0, 2]
estimator: onboard                  # what the controller walks on: truth (simulator), onboard, robot (its own estimate); one of truth | onboard | robot
estimation:                         # the onboard state estimator
  contact_on_load_fraction: 0.4     # contact starts above this vertical leg load, x weight; [0.01, 1]
  contact_off_load_fraction: 0.2    # contact ends below this vertical leg load, x weight; [0, 1]
  joint_acceleration_filter_s: 0.005  # low pass on the differentiated joint rates (contact estimate); [0, 0.1]
  accelerometer_noise_mps2_per_sqrt_hz: 0.02  # filter's process noise: accelerometer white noise density; [1e-05, 10]
  accelerometer_bias_walk_mps2_per_sqrt_s: 0.002  # filter's accelerometer bias random walk; [0, 1]
  accelerometer_bias_initial_mps2: 0.2  # filter's prior std of the accelerometer bias; [0, 10]
  leg_odometry_noise_mps: 0.05      # filter's leg odometry velocity noise, std; [1e-04, 10]
  foot_half_length_m: 0.1           # odometry noise += the foot's tilting rate x this; [0, 0.5]
  joint_rate_noise_radps: 0         # noise of the joint rates, std: odometry noise += it through the leg's Jacobian; [0, 10]
  odometry_settle_s: 0.01           # a foot's odometry is used this long after its touchdown; [0, 0.2]
  odometry_delay_s: 0.0015          # how much older the joint rates (odometry) are than the accelerometer; [0, 0.01]
  odometry_gate_chi2: 16.3          # a foot's odometry is dropped above this squared Mahalanobis distance; [0.1, 1000000000]
