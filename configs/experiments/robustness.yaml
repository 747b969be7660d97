# `lipwalk experiment robustness`, the model-mismatch and terrain cases: 30 s at vx 0.2 m/s,
# each run with the frontal neural regulator on and off (the experiment sets
# footstep.frontal.adapt). The cases themselves (payload, friction, noise, latency, terrain) are
# in robustness-cases.yaml, each a set of keys applied on top of this file, in the simulated
# world only. sim.seed seeds the noise, the bumps and (with robustness-push.yaml) the push times.
sim:
  duration_s: 30
  seed: 1
command:
  - {t_s: 0.0, vx_mps: 0.2, vy_mps: 0.0}
