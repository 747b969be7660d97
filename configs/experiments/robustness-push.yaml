# `lipwalk experiment robustness`, the push-recovery trials: walking at vx 0.5 m/s; the experiment
# sets each trial's duration and its push (a 0.1 s force pulse on the torso at a random time of a
# two-step window after 6 s, 4 s to survive after it). sim.seed seeds the push times.
sim:
  duration_s: 10.7
  seed: 1
command:
  - {t_s: 0.0, vx_mps: 0.5, vy_mps: 0.0}
