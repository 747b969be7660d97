# `lipwalk experiment robustness`, the model-mismatch and terrain cases. Each case is a name, a
# group (nominal, mismatch or terrain), a label for the report, and `set`: configuration keys
# applied on top of robustness.yaml (and any --set), as in a configuration file. They change the
# simulated world only (the world: section; sim.model for the terrain scene, a path relative to
# the lipwalk data folder), but for sensor-noise, whose estimator is configured for its noisier
# sensors as a robot's would be. Each case runs with the frontal regulator on and off.
cases:
  - name: nominal
    group: nominal
    label: "flat floor, friction 1, exact sensors, no latency"
    set: {}
  - name: payload
    group: mismatch
    label: "torso payload +10 kg, torso CoM +3 cm forward (world only)"
    set:
      world: {payload: {mass_kg: 10.0, com_offset_m: [0.03, 0.0, 0.0]}}
  - name: friction-0.5
    group: mismatch
    label: "ground friction 0.5"
    set:
      world: {friction: 0.5}
  - name: sensor-noise
    group: mismatch
    label: "sensor noise beyond the default sensors: encoders 1e-3 rad, joint rates 1e-2 rad/s, IMU tilt 5e-3 rad, gyro 1e-2 rad/s (Gaussian, per tick); the estimator told its joint rates' noise (0.6 rad/s)"
    set:
      world:
        sensors: {encoder_noise_rad: 1e-3, joint_velocity_noise_radps: 1e-2,
                  imu_tilt_noise_rad: 5e-3, gyro_noise_radps: 1e-2}
      # Encoders differentiated at 1 kHz through the sensors' 1 ms low pass: 1e-3 rad of noise
      # is 1e-3 / (sqrt(3) x 1 ms) = 0.58 rad/s on the rates. An estimator not told so trusts the
      # legs' odometry 8 times too much and the robot fell within 2 s (both robots).
      estimation: {joint_rate_noise_radps: 0.6}
  - name: latency-2ms
    group: mismatch
    label: "actuation latency 2 ms"
    set:
      world: {actuation_delay_ticks: 2}
  - name: latency-3ms
    group: mismatch
    label: "actuation latency 3 ms"
    set:
      world: {actuation_delay_ticks: 3}
  - name: slope-up-5
    group: terrain
    label: "slope 5 deg up (from x = 1 m)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: slope, slope_deg: 5.0, start_x_m: 1.0}}
  - name: slope-up-10
    group: terrain
    label: "slope 10 deg up (from x = 1 m)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: slope, slope_deg: 10.0, start_x_m: 1.0}}
  - name: slope-down-5
    group: terrain
    label: "slope 5 deg down (from x = 1 m)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: slope, slope_deg: -5.0, start_x_m: 1.0}}
  - name: slope-down-10
    group: terrain
    label: "slope 10 deg down (from x = 1 m)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: slope, slope_deg: -10.0, start_x_m: 1.0}}
  - name: rough-2cm
    group: terrain
    label: "rough ground: 10 cm cells, heights uniform in [0, 2 cm] (seeded)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: bumps, height_m: 0.02, cell_m: 0.1, start_x_m: 1.0}}
  - name: rough-1cm
    group: terrain
    label: "rough ground: 10 cm cells, heights uniform in [0, 1 cm] (seeded)"
    set:
      sim: {model: models/scene_terrain.xml}
      world: {terrain: {kind: bumps, height_m: 0.01, cell_m: 0.1, start_x_m: 1.0}}
