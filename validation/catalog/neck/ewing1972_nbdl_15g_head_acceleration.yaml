# NBDL 15 g frontal volunteer sled (Ewing & Thomas 1972): the same run as
# ewing1972_nbdl_15g_head_kinematics, rated on the head's linear and angular accelerations (held
# out of the neck controller's calibration, which fits the kinematics).
id: ewing1972_nbdl_15g_head_acceleration
title: NBDL 15 g frontal volunteer sled, head linear and angular acceleration (7 volunteers)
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
  - {name: head_cg_ax, quantity: acceleration, unit: g,
     description: "head CG x acceleration in space, forward positive (NBDL Head X acceleration)"}
  - {name: head_angular_acceleration, quantity: angular_acceleration, unit: rad/s^2,
     description: "head angular acceleration, flexion positive (NBDL Head Y angular acceleration)"}
  - {name: head_acceleration, quantity: acceleration, unit: g,
     description: resultant in-plane head CG acceleration (for HIC)}
processing:
  sample_interval: 0.5 ms
  interval: {start: 0 ms, end: 250 ms}
corridors:
  - id: head_cg_ax
    kind: specimens
    x: time
    y: head_cg_ax
    file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/Head_XAccel.csv
    specimens: [PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
    construct: {method: meansd, step: 0.5 ms}
    description: pointwise mean -+ 1 SD (sample) that biofid builds from the seven volunteers' head x acceleration
  - id: head_angular_acceleration
    kind: specimens
    x: time
    y: head_angular_acceleration
    file: corridors/data/sled_volunteer_pmhs/nbdl_15g_frontal/Head_YrotAccel.csv
    specimens: [PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
    construct: {method: meansd, step: 0.5 ms}
    description: pointwise mean -+ 1 SD of the seven volunteers' head angular acceleration (unit read as rad/s^2)
ratings:
  - {method: iso18571, corridor: head_cg_ax, weight: 0.3}
  - {method: peak, corridor: head_cg_ax, weight: 0.2}
  - {method: iso18571, corridor: head_angular_acceleration, weight: 0.3}
  - {method: peak, corridor: head_angular_acceleration, weight: 0.2}
injury_criteria:
  - {criterion: hic36, channels: [head_acceleration]}
notes: >
  Same run as ewing1972_nbdl_15g_head_kinematics (its notes give the input and the axis
  readings). The head angular acceleration is labelled deg/s^2 by ARCGen but its magnitudes
  (1300-2300) are only plausible as rad/s^2: read as rad/s^2 (data sidecar). Accelerations are
  in space (not the sled frame); the head acceleration is the in-plane resultant (the model is
  planar). Held out of calibration/problems/nbdl_neck_controller.yaml.
  Gated by the catalog's policy (validation/catalog/gate.yaml).
