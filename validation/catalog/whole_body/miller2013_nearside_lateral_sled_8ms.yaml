# Miller et al. 2013 near-side lateral sled at 8 m/s: 3 male PMHS seated upright, struck by a
# rigid padded segmented wall (thorax, offset abdomen, pelvis at iliac wing and greater trochanter,
# mid-thigh plates). Plate forces and thorax / abdomen deflection against the published mean
# curves and corridors. Passive: PMHS.
id: miller2013_nearside_lateral_sled_8ms
title: PMHS near-side lateral sled, segmented wall at 8 m/s, abdomen plate offset (Miller et al. 2013)
body_region: whole_body
subjects:
  type: PMHS
  count: 3
  anthropometry:
    reference: as tested (NBA1004, NBA1005, NBA1006; unscaled)
    sex: male
citation:
  authors: [Miller C.S., Madura N.H., Schneider L.W., Klinich K.D., Reed M.P., Rupp J.D.]
  year: 2013
  title: PMHS impact response in 3 m/s and 8 m/s nearside impacts with abdomen offset
  venue: Stapp Car Crash Journal 57, SAE 2013-22-0006
setup:
  lateral_sled:
    wall_speed: 8 m/s
    duration: 100 ms
    description: seated upright, struck on the near side by a rigid padded segmented wall, abdomen plate offset (Miller 2013)
model:
  part: occupant_lateral
  state: passive
channels:
  - {name: thorax_plate_force, quantity: force, unit: kN, description: "thorax plate force"}
  - {name: abdomen_plate_force, quantity: force, unit: kN, description: "abdomen plate force"}
  - {name: pelvis_iliac_plate_force, quantity: force, unit: kN, description: "pelvis plate force at the iliac wing"}
  - {name: pelvis_trochanter_plate_force, quantity: force, unit: kN, description: "pelvis plate force at the greater trochanter"}
  - {name: thigh_plate_force, quantity: force, unit: kN, description: "mid-thigh plate force"}
  - {name: thorax_deflection, quantity: length, unit: mm, description: "thorax deflection (struck side towards the midline)"}
  - {name: abdomen_deflection, quantity: length, unit: mm, description: "abdomen deflection (struck side towards the midline)"}
  - {name: wall_force, quantity: force, unit: kN, description: "total force of the wall (sum of the plates)"}
processing:
  sample_interval: 0.1 ms
  interval: {start: 0 ms, end: 80 ms}
corridors:
  - {id: thorax_plate_force, kind: time_band, x: time, y: thorax_plate_force, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: TX_lower, upper: TX_upper, mean: TX_mean,
     description: "thorax plate force: mean curve and corridor (Miller 2013, digitised)"}
  - {id: abdomen_plate_force, kind: time_band, x: time, y: abdomen_plate_force, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: AB_lower, upper: AB_upper, mean: AB_mean,
     description: "abdomen plate force: mean curve and corridor (Miller 2013, digitised)"}
  - {id: pelvis_iliac_plate_force, kind: time_band, x: time, y: pelvis_iliac_plate_force, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: PLIW_lower, upper: PLIW_upper, mean: PLIW_mean,
     description: "pelvis plate force at the iliac wing: mean curve and corridor (Miller 2013, digitised)"}
  - {id: pelvis_trochanter_plate_force, kind: time_band, x: time, y: pelvis_trochanter_plate_force, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: PLGT_lower, upper: PLGT_upper, mean: PLGT_mean,
     description: "pelvis plate force at the greater trochanter: mean curve and corridor (Miller 2013, digitised)"}
  - {id: thigh_plate_force, kind: time_band, x: time, y: thigh_plate_force, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: FM_lower, upper: FM_upper, mean: FM_mean,
     description: "mid-thigh plate force: mean curve and corridor (Miller 2013, digitised)"}
  - {id: thorax_deflection, kind: time_band, x: time, y: thorax_deflection, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: TX_def_lower, upper: TX_def_upper, mean: TX_def_mean,
     description: "thorax deflection (struck side towards the midline): mean curve and corridor (Miller 2013, digitised)"}
  - {id: abdomen_deflection, kind: time_band, x: time, y: abdomen_deflection, file: corridors/data/lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv,
     lower: AB_def_lower, upper: AB_def_upper, mean: AB_def_mean,
     description: "abdomen deflection (struck side towards the midline): mean curve and corridor (Miller 2013, digitised)"}
ratings:
  - {method: iso18571, corridor: thorax_plate_force, weight: 0.15}
  - {method: iso18571, corridor: abdomen_plate_force, weight: 0.15}
  - {method: iso18571, corridor: pelvis_iliac_plate_force, weight: 0.1}
  - {method: iso18571, corridor: pelvis_trochanter_plate_force, weight: 0.1}
  - {method: iso18571, corridor: thigh_plate_force, weight: 0.1}
  - {method: iso18571, corridor: thorax_deflection, weight: 0.1}
  - {method: iso18571, corridor: abdomen_deflection, weight: 0.1}
  - {method: peak, corridor: thorax_plate_force, weight: 0.05}
  - {method: peak, corridor: pelvis_trochanter_plate_force, weight: 0.05}
notes: >
  t = 0 is the wall's contact with the subject, as in the data (the part's first plate, the
  abdomen's, touches the subject at t = 0). All times in s (data sidecar). Deflection units are not
  stated in the file; read as mm. The corridors are digitised polygons, their upper and lower
  branches taken from the leftmost to the rightmost vertex (data sidecar). The body's lateral
  parameters are the Viano 1989 pendulum parts' (one set for both); the author of the body model
  notes it is much stiffer than Miller's subjects (about 10 kN wall force at 3 m/s): a miss here
  is reported as a miss. The plates' padding is represented only by the skin contacts; the
  abdomen plate offset is assumed (rig/abdomen_plate_offset). Check the 8 m/s pelvis channels
  against the paper before drawing strong conclusions (reference README). Gated by the
  catalog's policy (validation/catalog/gate.yaml), where it is a known failure: the model misses
  this test (docs/models.md, "The sled tests against their corridors").
