# Viano 1989 lateral pendulum, pelvis at 5.2 m/s (group label): individual PMHS force-time curves
# and, where published, the corridors.
id: viano1989_lateral_pelvis_5.2ms
title: Lateral pelvis pendulum impact, 23.4 kg 15 cm flat impactor at 5.2 m/s (Viano 1989)
body_region: pelvis
subjects:
  type: PMHS
  count: 3
  anthropometry:
    reference: as tested (unscaled)
    mass: 69.1 kg
    stature: 168.8 cm
    age: 29-62 y
    sex: 2 M, 1 F
citation:
  authors: [Viano D.C.]
  year: 1989
  title: Biomechanical responses and injuries in blunt lateral impact
  venue: Proceedings of the 33rd Stapp Car Crash Conference, Washington D.C., pp. 113-142, SAE 892432
  url: https://swov.nl/nl/publicatie/biomechanical-responses-and-injuries-blunt-lateral-impact
setup:
  hub_impact:
    impactor: {mass: 23.4 kg, diameter: 15 cm, face: rigid flat circular}
    speed: 5.2 m/s
    location: lateral pelvis (impact location not stated in the SAFER notebook)
    duration: 60 ms
model:
  part: pelvis_lateral
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: kN, description: force on the impactor face}
  - {name: deflection, quantity: length, unit: mm,
     description: "impactor displacement relative to the rest of the body (total compression of the pelvis)"}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: pmhs_force_time
    kind: specimens
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/PL_5.2.csv
    specimens: ["21", "25", "26", "31"]
    construct: {method: meansd, step: 0.1 ms}
    description: >
      pointwise mean +- 1 SD (sample) that biofid builds from the 4 individual impactor
      force-time curves (runs 21, 25, 26, 31), over the interval all of them cover
  - id: published_force_time
    kind: time_band
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/PL_5.2.csv
    lower: corr_lower
    upper: corr_upper
    description: >
      force-time corridor polygon stored with the 5.2 m/s pelvis runs (column pair corr;
      "apparently the force-time corridor polygon of the 5.2 m/s pelvis impacts", reference README)
ratings:
  - {method: iso18571, corridor: pmhs_force_time, weight: 0.4}
  - {method: peak, corridor: pmhs_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_time, weight: 0.4}
notes: >
  5.2 m/s is the group label of the data file, not a run speed: individual run speeds differ
  within a group. The SAFER notebook lists no run speeds for the pelvis impacts. The SAFER run
  metadata are partly inconsistent (reference README, Caveats); subjects here by run: 21: 986, 25:
  047, 26: 047, 31: 008. Curves digitised by the SAFER HBM team, unscaled. The 5.2 m/s pelvis
  curves start between -0.10 and 0.11 ms (digitisation). The model's deflection is the impactor's
  displacement relative to the rest of the body; no force-deflection corridor is published for the
  pelvis. The column pair corr of the data file is taken as the force-time corridor of this
  condition, as the reference README suggests ("apparently"); it is not used by the SAFER
  notebook.
