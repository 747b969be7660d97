# `lipwalk experiment terrain`: blind walking on uneven ground. 30 s at vx 0.3 m/s on the terrain
# scene (a height field after a flat start area); the cases (terrain-cases.yaml) set the terrain,
# each walked with seeds sim.seed, sim.seed + 1, ... (--trials; the sensor noise and the bumps).
sim:
  duration_s: 30
  seed: 1
  model: models/scene_terrain.xml
ground:
  adapt: true                    # the fitted ground plane (off by default: docs in walking_settings.h)
  # A contact 3.5 cm above the plan (a step up, a bump) could end the step early, but the onboard
  # estimator's leg-load contact fires during the swing (every walk fell in 2-3 s): off.
  early_contact_height_m: 0
command:
  - {t_s: 0.0, vx_mps: 0.3, vy_mps: 0.0}
