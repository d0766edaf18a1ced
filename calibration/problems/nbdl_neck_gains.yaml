# The neck controller's gains and co-contraction on the NBDL 15 g volunteers, the reaction time
# held at literature 002's 25 ms: fitted with derivatives through the simulation (Ceres, Jets),
# which exist for these (not for the reaction time: nbdl_neck_controller.yaml fits it
# derivative-free). The covariance and the identifiability analysis say whether the data can
# tell the proportional gain, the derivative gain and the co-contraction apart.
name: nbdl_neck_gains
description: >
  Neck controller proportional and derivative gains and co-contraction fitted to the NBDL 15 g
  volunteers' head rotation and head CG displacement corridors by corridor least squares (Ceres,
  derivatives through the simulation); reaction time at 25 ms; the head accelerations held out.
body_model: am50
parameters:
  - {path: control/neck/kp}
  - {path: control/neck/kd}
  - {path: control/neck/cocontraction}
tests:
  - {test: ewing1972_nbdl_15g_head_kinematics, corridors: [{id: head_rotation}, {id: head_cg_x}, {id: head_cg_z}]}
held_out: [ewing1972_nbdl_15g_head_acceleration]
objective:
  kind: corridor_least_squares
optimizer:
  backend: ceres
  ceres: {derivatives: autodiff, max_iterations: 30, max_time: 50 s, covariance: true}
seed: 1
