# `lipwalk experiment terrain`, the cases: each `set` is applied on top of terrain.yaml (the
# world: section, the simulated ground only; the controller has no map of it). Every terrain
# starts at x = 1 m, after a flat start area.
cases:
  - name: flat
    group: flat
    label: "flat (the terrain scene, level)"
    set:
      world: {terrain: {kind: flat}}
  - {name: slope-up-5, group: slope, label: "slope 5 deg up",
     set: {world: {terrain: {kind: slope, slope_deg: 5.0, start_x_m: 1.0}}}}
  - {name: slope-up-10, group: slope, label: "slope 10 deg up",
     set: {world: {terrain: {kind: slope, slope_deg: 10.0, start_x_m: 1.0}}}}
  - {name: slope-up-15, group: slope, label: "slope 15 deg up",
     set: {world: {terrain: {kind: slope, slope_deg: 15.0, start_x_m: 1.0}}}}
  - {name: slope-up-20, group: slope, label: "slope 20 deg up",
     set: {world: {terrain: {kind: slope, slope_deg: 20.0, start_x_m: 1.0}}}}
  - {name: slope-down-5, group: slope, label: "slope 5 deg down",
     set: {world: {terrain: {kind: slope, slope_deg: -5.0, start_x_m: 1.0}}}}
  - {name: slope-down-10, group: slope, label: "slope 10 deg down",
     set: {world: {terrain: {kind: slope, slope_deg: -10.0, start_x_m: 1.0}}}}
  - {name: slope-down-15, group: slope, label: "slope 15 deg down",
     set: {world: {terrain: {kind: slope, slope_deg: -15.0, start_x_m: 1.0}}}}
  - {name: slope-down-20, group: slope, label: "slope 20 deg down",
     set: {world: {terrain: {kind: slope, slope_deg: -20.0, start_x_m: 1.0}}}}
  - {name: cross-slope-10, group: slope, label: "cross slope 10 deg (up to the left)",
     set: {world: {terrain: {kind: cross_slope, slope_deg: 10.0, start_x_m: 1.0}}}}
  - {name: step-up-5cm, group: step, label: "a single 5 cm step up",
     set: {world: {terrain: {kind: step, height_m: 0.05, start_x_m: 1.0}}}}
  - {name: step-down-5cm, group: step, label: "a single 5 cm step down",
     set: {world: {terrain: {kind: step, height_m: -0.05, start_x_m: 1.0}}}}
  - {name: bumps-2cm, group: bumps, label: "random bumps, 10 cm cells, heights uniform in [0, 2 cm]",
     set: {world: {terrain: {kind: bumps, height_m: 0.02, cell_m: 0.1, start_x_m: 1.0}}}}
  - {name: bumps-3cm, group: bumps, label: "random bumps, 10 cm cells, heights uniform in [0, 3 cm]",
     set: {world: {terrain: {kind: bumps, height_m: 0.03, cell_m: 0.1, start_x_m: 1.0}}}}
