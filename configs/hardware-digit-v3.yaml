# `lipwalk hardware`: Digit v3 through the low-level API, standing then stepping in place (10 s).
# On the robot's own base estimate (Agility's; the stand-in gives the simulator's state there).
# Digit v3 does not walk reliably yet in simulation (docs/digit_v3.md): no forward command here.
robot: digit_v3
estimator: robot
sim:
  duration_s: 10
command:
  - {t_s: 0.0, vx_mps: 0.0, vy_mps: 0.0}
