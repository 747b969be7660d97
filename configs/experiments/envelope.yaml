# `lipwalk experiment envelope`: the base walk of every run of the speed-envelope sweep. The
# experiment replaces the command with {0 s: stand}, {3 s: the run's command} and sets the
# duration to 3 s + the ramp at the acceleration limit + 20 s at the command. The controller's
# clamp is opened to the configuration's widest values here so that the sweep, not the clamp,
# finds where walking ends; the rate limits are the controller's defaults.
sim:
  duration_s: 30
  seed: 1
envelope:
  max_forward_mps: 2.0
  max_backward_mps: 2.0
  max_lateral_mps: 0.6
  max_yaw_rate_radps: 1.0
command:
  - {t_s: 0.0}
