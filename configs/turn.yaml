# Turning: vx 0.3 m/s with a yaw rate of 0.3 rad/s for 30 s (the heading should turn by 9 rad).
sim:
  duration_s: 33
command:
  - {t_s: 0.0}
  - {t_s: 3.0, vx_mps: 0.3, yaw_rate_radps: 0.3}
