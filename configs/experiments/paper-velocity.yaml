# `lipwalk experiment paper-velocity`: the paper's velocity profile, vx 0, 0.15, 0.25, 0.3 m/s,
# 20 s each, changed on the fly; 80 s. Keys not given take their defaults (configs/demo.yaml).
sim:
  duration_s: 80
command:
  - {t_s: 0.0, vx_mps: 0.0, vy_mps: 0.0}
  - {t_s: 20.0, vx_mps: 0.15, vy_mps: 0.0}
  - {t_s: 40.0, vx_mps: 0.25, vy_mps: 0.0}
  - {t_s: 60.0, vx_mps: 0.3, vy_mps: 0.0}
