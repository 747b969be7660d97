# Heading hold: vx 0.5 m/s with a zero yaw rate for 5 minutes; the base's heading (mean over 10 s
# windows) must stay within 0.1 rad of the commanded one (scripts/acceptance.sh).
sim:
  duration_s: 305
command:
  - {t_s: 0.0}
  - {t_s: 3.0, vx_mps: 0.5}
