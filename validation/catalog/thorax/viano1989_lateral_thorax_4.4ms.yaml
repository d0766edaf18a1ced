# Viano 1989 lateral pendulum, thorax at 4.4 m/s (group label): individual PMHS force-time curves
# and, where published, the corridors.
id: viano1989_lateral_thorax_4.4ms
title: Lateral thorax pendulum impact, 23.4 kg 15 cm flat impactor at 4.4 m/s (Viano 1989)
body_region: thorax
subjects:
  type: PMHS
  count: 3
  anthropometry:
    reference: as tested (unscaled)
    mass: 71.2 kg
    stature: 179.3 cm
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
    speed: 4.4 m/s
    location: lateral thorax, centre of the pendulum aligned with the xiphoid process, rotated 30 deg (SAFER set-up)
    duration: 60 ms
model:
  part: thorax_lateral
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: kN, description: force on the impactor face}
  - {name: deflection, quantity: length, unit: mm,
     description: "impactor displacement relative to the rest of the body (total compression of the thorax)"}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: pmhs_force_time
    kind: specimens
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/TX_4.4.csv
    specimens: ["17", "36", "40", "41"]
    construct: {method: meansd, step: 0.1 ms}
    description: >
      pointwise mean +- 1 SD (sample) that biofid builds from the 4 individual impactor
      force-time curves (runs 17, 36, 40, 41), over the interval all of them cover
  - id: published_force_time
    kind: time_band
    x: time
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/Thorax.csv
    lower: LS_force_time_lower
    upper: LS_force_time_upper
    description: Viano 1989 force-time corridor at low speed (LS), as digitised by SAFER
  - id: published_force_deflection
    kind: xy_band
    x: deflection
    y: impactor_force
    file: corridors/data/lateral_hub_viano1989/Thorax.csv
    lower: LS_force_deflection_lower
    upper: LS_force_deflection_upper
    description: Viano 1989 force-deflection boundaries at low speed (LS; deflection in cm in the file)
ratings:
  - {method: iso18571, corridor: pmhs_force_time, weight: 0.4}
  - {method: peak, corridor: pmhs_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_time, weight: 0.2}
  - {method: containment, corridor: published_force_deflection, weight: 0.2}
injury_criteria:
  - {criterion: chest_deflection, channels: [deflection]}
notes: >
  4.4 m/s is the group label of the data file, not a run speed: individual run speeds differ
  within a group. Run speeds in the SAFER injury tables: 17: 5.5 m/s, 36: 4 m/s, 40: 3.82 m/s, 41:
  3.8 m/s. The SAFER run metadata are partly inconsistent (reference README, Caveats); subjects
  here by run: 17: 986, 36: UOM1, 40: UOM2, 41: UOM2 (runs 41-43 on UOM2 per the SAFER injury
  tables). Curves digitised by the SAFER HBM team, unscaled. The model's deflection is the
  impactor's displacement relative to the rest of the body; the published force-deflection
  boundaries are labelled "Impactor Deflection" by the SAFER notebook, in cm in the file. The
  chest_deflection criterion's 63 mm limit is FMVSS 208's frontal Hybrid III value; Viano's own
  lateral tolerances (C = 38 %, VC = 1.47 m/s for 25 % risk) need the chest width Viano normalised
  by, which the reference data does not give.
