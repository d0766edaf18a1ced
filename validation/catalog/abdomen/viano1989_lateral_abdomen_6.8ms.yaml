# Viano 1989 lateral pendulum, abdomen at 6.8 m/s (group label): individual PMHS force-time curves
# and, where published, the corridors.
id: viano1989_lateral_abdomen_6.8ms
title: Lateral abdomen pendulum impact, 23.4 kg 15 cm flat impactor at 6.8 m/s (Viano 1989)
body_region: abdomen
subjects:
  type: PMHS
  count: 3
  anthropometry:
    reference: as tested (unscaled)
    mass: 58.1 kg
    stature: 165.5 cm
    age: 38-66 y
    sex: male
citation:
  authors: [Viano D.C.]
  year: 1989
  title: Biomechanical responses and injuries in blunt lateral impact
  venue: Proceedings of the 33rd Stapp Car Crash Conference, Washington D.C., pp. 113-142, SAE 892432
  url: https://swov.nl/nl/publicatie/biomechanical-responses-and-injuries-blunt-lateral-impact
setup:
  hub_impact:
    impactor: {mass: 23.4 kg, diameter: 15 cm, face: rigid flat circular}
    speed: 6.8 m/s
    location: lateral abdomen, oblique (30 deg per the SAFER set-up; impact location not stated in the notebook)
    duration: 60 ms
model:
  part: abdomen_lateral
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: kN, description: force on the impactor face}
  - {name: deflection, quantity: length, unit: mm,
     description: "impactor displacement relative to the rest of the body (total compression of the abdomen)"}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: pmhs_force_time
    kind: specimens
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/AB_6.8.csv
    specimens: ["6", "8", "10"]
    construct: {method: meansd, step: 0.1 ms}
    description: >
      pointwise mean +- 1 SD (sample) that biofid builds from the 3 individual impactor
      force-time curves (runs 6, 8, 10), over the interval all of them cover
  - id: published_force_time
    kind: time_band
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/abdomen.csv
    lower: MS_force_time_lower
    upper: MS_force_time_upper
    description: Viano 1989 force-time corridor at medium speed (MS), as digitised by SAFER
  - id: published_force_deflection
    kind: xy_band
    x: deflection
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/abdomen.csv
    lower: MS_force_deflection_lower
    upper: MS_force_deflection_upper
    description: Viano 1989 force-deflection boundaries at medium speed (MS; deflection in cm in the file)
ratings:
  - {method: iso18571, corridor: pmhs_force_time, weight: 0.4}
  - {method: peak, corridor: pmhs_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_deflection, weight: 0.2}
notes: >
  6.8 m/s is the group label of the data file, not a run speed: individual run speeds differ
  within a group. Run speeds in the SAFER injury tables: 6: 6.79 m/s, 8: 6.73 m/s, 10: 6.76 m/s.
  The SAFER run metadata are partly inconsistent (reference README, Caveats); subjects here by
  run: 6: 947, 8: 954, 10: RNY2. Curves digitised by the SAFER HBM team, unscaled. The model's
  deflection is the impactor's displacement relative to the rest of the body; the published force-
  deflection boundaries are labelled "Impactor Deflection" by the SAFER notebook, in cm in the
  file.
