# Stepping in place: 60 s of zero command (the drift test).
# Keys not given take their defaults (configs/demo.yaml lists them all).
sim:
  duration_s: 60
command:
  - {t_s: 0.0, vx_mps: 0.0, vy_mps: 0.0}
