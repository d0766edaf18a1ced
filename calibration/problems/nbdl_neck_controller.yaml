# The neck controller on the NBDL 15 g volunteers: the reaction time and the neck muscles'
# co-contraction fitted to the head rotation and head CG displacement corridors that biofid
# builds from the seven volunteers (validation/catalog/neck/ewing1972_nbdl_15g_head_kinematics),
# the head accelerations held out (ewing1972_nbdl_15g_head_acceleration).
#
# Derivative-free (NLopt BOBYQA): the reaction time is a delay, the controller's output a step in
# it, so the objective has no derivative with respect to it. Literature 002 found RT = 25 ms and
# co-contraction 0.5 best for its model on this test (its defaults here: control/reaction_time,
# control/neck/cocontraction in solver/models/am50.yaml).
name: nbdl_neck_controller
description: >
  Reaction time and neck co-contraction fitted to the NBDL 15 g volunteers' head rotation and
  head CG displacement corridors by corridor least squares (NLopt BOBYQA: the reaction time is a
  delay); the head accelerations held out.
body_model: am50
parameters:
  - {path: control/reaction_time, lower: 0 ms, upper: 150 ms}
  - {path: control/neck/cocontraction}
tests:
  - {test: ewing1972_nbdl_15g_head_kinematics, corridors: [{id: head_rotation}, {id: head_cg_x}, {id: head_cg_z}]}
held_out: [ewing1972_nbdl_15g_head_acceleration]
objective:
  kind: corridor_least_squares
optimizer:
  backend: nlopt
  nlopt: {algorithm: bobyqa, max_evaluations: 80, max_time: 50 s, initial_step: 0.1, xtol_rel: 1e-4}
seed: 1
