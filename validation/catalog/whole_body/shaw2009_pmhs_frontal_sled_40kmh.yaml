# Shaw et al. 2009 "gold standard 1" PMHS frontal sled: eight male PMHS on a rigid seat with rigid
# knee and foot supports, shoulder belt and separate lap belt, about 40 km/h. Head, T1, T8 and
# pelvis x excursions relative to the buck, belt forces and T1, T8 and L2 x accelerations against
# the published corridors. Passive: PMHS.
id: shaw2009_pmhs_frontal_sled_40kmh
title: PMHS frontal sled, rigid seat, shoulder and lap belt, about 40 km/h (Shaw et al. 2009)
body_region: whole_body
subjects:
  type: PMHS
  count: 8
  anthropometry:
    reference: as tested (runs 1294, 1295, 1358, 1359, 1360, 1378, 1379, 1380; 37-76 years, 64-88 kg; unscaled)
    sex: male
citation:
  authors: [Shaw G., Parent D., Purtsezov S., Lessley D., Crandall J., Kent R., Guillemot H., Ridella S.A., Takhounts E., Martin P.]
  year: 2009
  title: "Impact response of restrained PMHS in frontal sled tests: skeletal deformation patterns under seat belt loading"
  venue: Stapp Car Crash Journal 53:1-48, doi 10.4271/2009-22-0001
setup:
  frontal_sled:
    pulse:
      table: {unit_x: ms, unit_y: g, points: [[0, 0], [10, -14], [80, -14], [90, 0]]}
      source: >-
        idealised, not the measured pulse (which is not in the public data): a square pulse of
        14 g (the middle of "a peak acceleration of about 12-15 G's", SAFER notebook of the Shaw
        2009 corridors) with 10 ms ramps, its change of velocity 39.6 km/h (the notebook's table:
        sled velocity 40 km/h)
    speed: 40 km/h
    belt: {pretension: 50 N}
    knee_support_gap: 20 mm
    axes: {z: down}
    duration: 200 ms
    description: rigid seat, rigid knee and foot supports, shoulder belt and separate lap belt (Shaw 2009)
model:
  part: occupant_frontal
  state: passive
channels:
  - {name: head_cg_x, quantity: length, unit: mm, description: "head CG x displacement relative to the buck, forward positive"}
  - {name: t1_x, quantity: length, unit: mm, description: "T1 x displacement relative to the buck"}
  - {name: t8_x, quantity: length, unit: mm, description: "T8 x displacement relative to the buck"}
  - {name: pelvis_x, quantity: length, unit: mm, description: "pelvis (H-point) x displacement relative to the buck"}
  - {name: shoulder_belt_force, quantity: force, unit: kN, description: "shoulder belt force (Shaw: upper shoulder belt, between D-ring and shoulder)"}
  - {name: lap_belt_force, quantity: force, unit: kN, description: "lap belt force (Shaw: outer lap belt)"}
  - {name: t1_ax, quantity: acceleration, unit: g, description: "T1 x acceleration in space"}
  - {name: t8_ax, quantity: acceleration, unit: g, description: "T8 x acceleration in space"}
  - {name: l2_ax, quantity: acceleration, unit: g, description: "L2 x acceleration in space"}
  - {name: head_acceleration, quantity: acceleration, unit: g, description: resultant in-plane head CG acceleration (for HIC)}
processing:
  sample_interval: 1 ms
  interval: {start: 0 ms, end: 150 ms}
corridors:
  - {id: head_x, kind: time_band, x: time, y: head_cg_x,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv,
     lower: hXl, upper: hXu, mean: hXm, description: "head x excursion, lower / mean / upper (Shaw 2009)"}
  - {id: t1_x, kind: time_band, x: time, y: t1_x,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv,
     lower: t1Xl, upper: t1Xu, mean: t1Xm, description: "T1 x excursion, lower / mean / upper"}
  - {id: t8_x, kind: time_band, x: time, y: t8_x,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv,
     lower: t8Xl, upper: t8Xu, mean: t8Xm, description: "T8 x excursion, lower / mean / upper"}
  - {id: pelvis_x, kind: time_band, x: time, y: pelvis_x,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv,
     lower: pXl, upper: pXu, mean: pXm, description: "pelvis x excursion, lower / mean / upper"}
  - {id: shoulder_belt_force, kind: time_band, x: time, y: shoulder_belt_force,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Upper_shoulder_belt.csv,
     mean: mean, lower: lower, upper: upper,
     lower_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Upper_shoulder_belt_neg.csv,
     upper_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Upper_shoulder_belt_pos.csv,
     description: "upper shoulder belt force, mean and corridor (Shaw 2009, digitised)"}
  - {id: lap_belt_force, kind: time_band, x: time, y: lap_belt_force,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Outer_lap_belt.csv,
     mean: mean, lower: lower, upper: upper,
     lower_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Outer_lap_belt_neg.csv,
     upper_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/Outer_lap_belt_pos.csv,
     description: "outer lap belt force, mean and corridor"}
  - {id: t1_ax, kind: time_band, x: time, y: t1_ax,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T1_x_acc.csv,
     mean: mean, lower: lower, upper: upper,
     lower_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T1_x_acc_neg.csv,
     upper_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T1_x_acc_pos.csv,
     description: "T1 x acceleration, mean and corridor (unit read as g)"}
  - {id: t8_ax, kind: time_band, x: time, y: t8_ax,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T8_x_acc.csv,
     mean: mean, lower: lower, upper: upper,
     lower_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T8_x_acc_neg.csv,
     upper_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T8_x_acc_pos.csv,
     description: "T8 x acceleration, mean and corridor (unit read as g)"}
  - {id: l2_ax, kind: time_band, x: time, y: l2_ax,
     file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/L2_x_acc.csv,
     mean: mean, lower: lower, upper: upper,
     lower_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/L2_x_acc_neg.csv,
     upper_file: corridors/data/sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/L2_x_acc_pos.csv,
     description: "L2 x acceleration, mean and corridor (unit read as g)"}
ratings:
  - {method: iso18571, corridor: head_x, weight: 0.15}
  - {method: iso18571, corridor: t1_x, weight: 0.15}
  - {method: iso18571, corridor: t8_x, weight: 0.1}
  - {method: iso18571, corridor: pelvis_x, weight: 0.1}
  - {method: iso18571, corridor: shoulder_belt_force, weight: 0.15}
  - {method: peak, corridor: shoulder_belt_force, weight: 0.05}
  - {method: iso18571, corridor: lap_belt_force, weight: 0.1}
  - {method: iso18571, corridor: t1_ax, weight: 0.1}
  - {method: iso18571, corridor: t8_ax, weight: 0.1}
  - {method: iso18571, corridor: l2_ax, weight: 0.1}
injury_criteria:
  - {criterion: hic36, channels: [head_acceleration]}
notes: >
  The measured sled pulse is not in the public data: the run uses an idealised square 14 g pulse
  (setup.frontal_sled.pulse.source); the SAFER notebook states both "sled velocity 40 km/h" and "a
  change in velocity of 30 km/h" (reference README: check the paper), and biofid takes 40 km/h.
  The kinematics corridors are probably Ash et al. 2012's (data sidecar). Displacements are
  relative to the buck, x forward (SAE J211; the x channels do not depend on the z convention);
  accelerations in space. The belt pretension (50 N) and the knee supports' gap (20 mm) are
  assumed. The model's belts and chest have no hysteresis (docs/models.md): a strong rebound after
  the peak excursion, which the 150 ms rating window partly excludes. Gated by the
  catalog's policy (validation/catalog/gate.yaml), where it is a known failure: the model misses
  this test (docs/models.md, "The sled tests against their corridors"). Of the published data
  two channels are not rated: the lower shoulder belt force (the model's shoulder belt is one
  belt with one force, the upper one's) and the sternum's x displacement relative to T8 (the
  model's sternum moves relative to the upper thorax body, not to a T8 of its own).
