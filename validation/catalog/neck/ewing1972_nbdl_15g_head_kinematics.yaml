# NBDL 15 g frontal volunteer sled (Ewing & Thomas 1972): the head and neck driven by the seven
# volunteers' mean measured T1 motion, head rotation and head CG displacement against corridors
# biofid builds from the seven volunteers' curves. Active: volunteers.
id: ewing1972_nbdl_15g_head_kinematics
title: NBDL 15 g frontal volunteer sled, head rotation and head CG displacement (7 volunteers)
body_region: neck
subjects:
  type: volunteer
  count: 7
  anthropometry:
    reference: as tested (NBDL subjects PID1635, 1636, 1637, 1638, 1639, 1641, 1644; unscaled)
    sex: male
citation:
  authors: [Ewing C.L., Thomas D.J.]
  year: 1972
  title: Human head and neck response to impact acceleration
  venue: Naval Aerospace Medical Research Laboratory, Pensacola FL; data via the NHTSA Biomechanics Test Database (2017)
setup:
  t1_motion:
    x_acceleration: {file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/T1_XAccel.csv, curve: pointwise_mean}
    x_displacement: {file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/T1_XDisp.csv, curve: pointwise_mean}
    z_displacement: {file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/T1_ZDisp.csv, curve: pointwise_mean}
    rotation: {file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/T1_YrotDisp.csv, curve: pointwise_mean}
    axes: {z: up, rotation: flexion}
    duration: 300 ms
    description: 15 g frontal sled deceleration of seated volunteers, torso restrained, head free (NBDL)
model:
  part: head_neck
  state: active
channels:
  - {name: head_rotation, quantity: angle, unit: deg,
     description: "head rotation in space since t = 0, flexion positive (NBDL Head Y rotation)"}
  - {name: head_cg_x, quantity: length, unit: mm,
     description: "head CG x displacement relative to the sled, forward positive (NBDL Head X displacement)"}
  - {name: head_cg_z, quantity: length, unit: mm,
     description: "head CG vertical displacement relative to the sled, up positive (NBDL Head Z displacement)"}
processing:
  sample_interval: 0.5 ms
  interval: {start: 0 ms, end: 250 ms}
corridors:
  - id: head_rotation
    kind: specimens
    x: time
    y: head_rotation
    file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/Head_YrotDisp.csv
    specimens: [PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
    construct: {method: arcgen}
    description: ARCGen characteristic average and corridor that biofid builds from the seven volunteers' head rotation
  - id: head_cg_x
    kind: specimens
    x: time
    y: head_cg_x
    file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/Head_XDisp.csv
    specimens: [PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
    construct: {method: arcgen}
    description: ARCGen characteristic average and corridor of the seven volunteers' head x displacement
  - id: head_cg_z
    kind: specimens
    x: time
    y: head_cg_z
    file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/Head_ZDisp.csv
    specimens: [PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
    construct: {method: arcgen}
    description: ARCGen characteristic average and corridor of the seven volunteers' head z displacement
ratings:
  - {method: iso18571, corridor: head_rotation, weight: 0.25}
  - {method: peak, corridor: head_rotation, weight: 0.15}
  - {method: iso18571, corridor: head_cg_x, weight: 0.2}
  - {method: iso18571, corridor: head_cg_z, weight: 0.25}
  - {method: peak, corridor: head_cg_z, weight: 0.15}
notes: >
  The input is the pointwise mean of the seven volunteers' T1 histories (the NHTSA database's
  processed data via ARCGen); the frame the head-neck rides on is accelerated by the mean T1 x
  acceleration (taken as the acceleration in space along the sled's x), T1's vertical
  displacement and rotation are prescribed in it, and the head's x displacement is put in the
  sled frame by adding T1's mean x displacement relative to the sled. The data document neither
  their axes nor the reference point: biofid reads them as x forward, z up, rotation flexion
  positive (the head flexes to +86 deg and drops, head Z negative), head displacements relative
  to the sled (as literature 002 Figs. 18-19 compare them) and at the head CG; both readings are
  assumptions. The rating ends at 250 ms: after the flexion the volunteers' mean curves mix
  rebounds of different timing. Active model (volunteers), literature 002's reaction time 25 ms
  and neck co-contraction 0.5; the neck controller's gains are assumed (am50.yaml); the calibration
  problem calibration/problems/nbdl_neck_controller.yaml fits the reaction time and the
  co-contraction to this test.
  Gated by the catalog's policy (validation/catalog/gate.yaml).
