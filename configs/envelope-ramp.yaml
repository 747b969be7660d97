# The speed envelope in one walk: forward to 1.0 m/s, backward to -0.5 m/s, sideways +-0.3 m/s;
# every change is ramped by the controller's rate limit (envelope.acceleration_mps2) and each
# command is held 20 s, so its steady mean velocity is measured over the last 10 s.
sim:
  duration_s: 203
command:
  - {t_s: 0.0}
  - {t_s: 3.0, vx_mps: 0.5}
  - {t_s: 23.0, vx_mps: 1.0}
  - {t_s: 43.0, vx_mps: 0.5}
  - {t_s: 63.0, vx_mps: 0.0}
  - {t_s: 83.0, vx_mps: -0.5}
  - {t_s: 103.0, vx_mps: 0.0}
  - {t_s: 123.0, vy_mps: 0.3}
  - {t_s: 143.0, vy_mps: -0.3}
  - {t_s: 163.0, vx_mps: 0.5, yaw_rate_radps: 0.3}
  - {t_s: 183.0, vx_mps: 0.0}
