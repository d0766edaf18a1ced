# The calibration behind the shipped default parameter set, solver/models/am50-calibrated.yaml:
#
#   biofid calibrate calibration/problems/am50_default.yaml --out solver/models/am50-calibrated.yaml
#
# Fitted:
#  - thorax: the frontal hub impacts of Lebarbé & Petit (2012) at 4.3 and 6.7 m/s
#    (force-deflection loops, corridor least squares);
#  - bone: the cortical yield stress (one material for every long bone) on the fracture force of
#    Ivarsson et al. (2009)'s five pure-bending femoral shafts (the mean of their peak forces,
#    their SD as the residual's scale), the sections as assumed in am50.yaml.
# Held out: every other test of the catalog on am50 ('*'): the Kroell (1971) 16 mph hub test, the
# Kent (2004) table-top tests, the lateral Viano (1989) impacts and the Harden tibia test (the
# same cortical material in another bone). A test of tests/calibration/calibrate_test.cc re-runs
# this file and requires the shipped set to match.
#
# Not fitted, and why (README "The calibrated default"): the Kent hub condition (its loading
# rate is not in the published data), the other bone parameters (a fracture force alone cannot
# tell modulus, section and strength apart), the knee (no public corridor data).
# Never tune a corridor: a model that misses a corridor after calibration is reported so.
name: am50-calibrated
description: >
  AM50 default: Lobdell thorax skin stiffness, rib-cage stiffness and damping, effective spine
  mass fitted to the Lebarbé & Petit 2012 frontal hub corridors (both speeds) by corridor least
  squares, and the cortical bone yield stress to the Ivarsson et al. 2009 femoral fracture
  forces (peak); every other am50 test of the catalog held out.
body_model: am50
parameters:
  - {path: thorax/skin_stiffness}
  - {path: thorax/stiffness}
  - {path: thorax/damping}
  - {path: thorax/spine_mass}
  - {path: bone/yield_stress}
tests:
  - {test: lebarbe2012_hub_4.3ms, corridors: [{id: force_deflection}]}
  - {test: lebarbe2012_hub_6.7ms, corridors: [{id: force_deflection}]}
  - {test: ivarsson2009_femur_bending, corridors: [{id: impactor_force, residuals: peak}]}
held_out: ['*']
objective:
  kind: corridor_least_squares
  points: 100
optimizer:
  backend: ceres
  ceres:
    derivatives: autodiff
    covariance: true
seed: 1
