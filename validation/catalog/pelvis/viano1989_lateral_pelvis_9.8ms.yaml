# Viano 1989 lateral pendulum, pelvis at 9.8 m/s (group label): individual PMHS force-time curves
# and, where published, the corridors.
id: viano1989_lateral_pelvis_9.8ms
title: Lateral pelvis pendulum impact, 23.4 kg 15 cm flat impactor at 9.8 m/s (Viano 1989)
body_region: pelvis
subjects:
  type: PMHS
  count: 4
  anthropometry:
    reference: as tested (unscaled)
    mass: 68.7 kg
    stature: 173.2 cm
    age: 29-62 y
    sex: 3 M, 1 F
citation:
  authors: [Viano D.C.]
  year: 1989
  title: Biomechanical responses and injuries in blunt lateral impact
  venue: Proceedings of the 33rd Stapp Car Crash Conference, Washington D.C., pp. 113-142, SAE 892432
  url: https://swov.nl/nl/publicatie/biomechanical-responses-and-injuries-blunt-lateral-impact
setup:
  hub_impact:
    impactor: {mass: 23.4 kg, diameter: 15 cm, face: rigid flat circular}
    speed: 9.8 m/s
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
    file: corridors/data/lateral_hub_viano1989/PL_9.8.csv
    specimens: ["22", "27", "32", "39"]
    construct: {method: meansd, step: 0.1 ms}
    description: >
      pointwise mean +- 1 SD (sample) that biofid builds from the 4 individual impactor
      force-time curves (runs 22, 27, 32, 39), over the interval all of them cover
ratings:
  - {method: iso18571, corridor: pmhs_force_time, weight: 0.5}
  - {method: cora, corridor: pmhs_force_time, weight: 0.2}
  - {method: peak, corridor: pmhs_force_time, weight: 0.3}
notes: >
  9.8 m/s is the group label of the data file, not a run speed: individual run speeds differ
  within a group. The SAFER notebook lists no run speeds for the pelvis impacts. The SAFER run
  metadata are partly inconsistent (reference README, Caveats); subjects here by run: 22: 986, 27:
  047, 32: 008, 39: UOM1. Curves digitised by the SAFER HBM team, unscaled. The 5.2 m/s pelvis
  curves start between -0.10 and 0.11 ms (digitisation). The model's deflection is the impactor's
  displacement relative to the rest of the body; no force-deflection corridor is published for the
  pelvis.
