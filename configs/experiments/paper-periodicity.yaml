# `lipwalk experiment paper-periodicity`: constant vx 0.1 m/s for 60 s; the report draws the
# joint phase portraits over the last 20 s. Keys not given take their defaults (configs/demo.yaml).
sim:
  duration_s: 60
command:
  - {t_s: 0.0, vx_mps: 0.1, vy_mps: 0.0}
