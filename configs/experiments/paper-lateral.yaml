# `lipwalk experiment paper-lateral`: lateral walking, vy +0.1 m/s (to the left) for 30 s, then
# -0.1 m/s for 30 s; 60 s. Keys not given take their defaults (configs/demo.yaml).
sim:
  duration_s: 60
command:
  - {t_s: 0.0, vx_mps: 0.0, vy_mps: 0.1}
  - {t_s: 30.0, vx_mps: 0.0, vy_mps: -0.1}
