# Viano 1989 lateral pendulum, abdomen at 9.4 m/s (group label): individual PMHS force-time curves
# and, where published, the corridors.
id: viano1989_lateral_abdomen_9.4ms
title: Lateral abdomen pendulum impact, 23.4 kg 15 cm flat impactor at 9.4 m/s (Viano 1989)
body_region: abdomen
subjects:
  type: PMHS
  count: 4
  anthropometry:
    reference: as tested (unscaled)
    mass: 68.4 kg
    stature: 173.9 cm
    age: 29-64 y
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
    speed: 9.4 m/s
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
    file: corridors/data/lateral_hub_viano1989/AB_9.4.csv
    specimens: ["15", "20", "28", "34"]
    construct: {method: meansd, step: 0.1 ms}
    description: >
      pointwise mean +- 1 SD (sample) that biofid builds from the 4 individual impactor
      force-time curves (runs 15, 20, 28, 34), over the interval all of them cover
  - id: published_force_time
    kind: time_band
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/abdomen.csv
    lower: HS_force_time_lower
    upper: HS_force_time_upper
    description: Viano 1989 force-time corridor at high speed (HS), as digitised by SAFER
  - id: published_force_deflection
    kind: xy_band
    x: deflection
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/abdomen.csv
    lower: HS_force_deflection_lower
    upper: HS_force_deflection_upper
    description: Viano 1989 force-deflection boundaries at high speed (HS; deflection in cm in the file)
ratings:
  - {method: iso18571, corridor: pmhs_force_time, weight: 0.4}
  - {method: peak, corridor: pmhs_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_deflection, weight: 0.2}
notes: >
  9.4 m/s is the group label of the data file, not a run speed: individual run speeds differ
  within a group. Run speeds in the SAFER injury tables: 15: 8.1 m/s, 20: 9.8 m/s, 28: 9.9 m/s,
  34: 9.8 m/s. The SAFER run metadata are partly inconsistent (reference README, Caveats);
  subjects here by run: 15: 993, 20: 986, 28: 047, 34: 063. Curves digitised by the SAFER HBM
  team, unscaled. The model's deflection is the impactor's displacement relative to the rest of
  the body; the published force-deflection boundaries are labelled "Impactor Deflection" by the
  SAFER notebook, in cm in the file.
