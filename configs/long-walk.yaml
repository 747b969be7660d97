# Endurance: 10 minutes (600 s) of walking at vx 0.2 m/s.
# Keys not given take their defaults (configs/demo.yaml lists them all).
sim:
  duration_s: 600
command:
  - {t_s: 0.0, vx_mps: 0.2}
