# `lipwalk experiment paper-adaptation`: vx 0.1 m/s for 300 s, run twice by the experiment, with
# footstep.frontal.adapt=false and =true (the frontal neural regulator off and on); the lateral
# ||e|| is compared at 40 s and 240 s. Everything else (the sagittal regulator too) takes the
# defaults (configs/demo.yaml).
sim:
  duration_s: 300
command:
  - {t_s: 0.0, vx_mps: 0.1, vy_mps: 0.0}
