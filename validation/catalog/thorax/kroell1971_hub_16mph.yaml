# Frontal thorax hub impact, Kroell 1971: 50 lb striker at 16 mph, eight PMHS.
id: kroell1971_hub_16mph
title: Frontal thorax hub impact, 50 lb (22.7 kg) striker at 16 mph (Kroell 1971, Lobdell corridor)
body_region: thorax
subjects:
  type: PMHS
  count: 8
  anthropometry:
    reference: as tested (unscaled)
    sex: 6 M, 2 F
citation:
  authors: [Kroell C.K., Schneider D.C., Nahum A.M.]
  year: 1971
  title: Impact tolerance and response of the human thorax
  venue: Proceedings of the 15th Stapp Car Crash Conference, SAE 710851
  doi: 10.4271/710851  # as given in the dataset citation of IMMC-UWaterloo/ARCGen
setup:
  hub_impact:
    impactor: {mass: 50 lb, diameter: 6 in, face: rigid flat disk}
    speed: 16 mph
    location: mid-sternum
    duration: 80 ms
model:
  part: thorax_frontal
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: N, description: force on the impactor face}
  - {name: chest_deflection, quantity: length, unit: mm,
     description: total chest deflection (impactor relative to spine while in contact)}
  - {name: sternum_deflection, quantity: length, unit: mm,
     description: "skeletal deflection (sternum relative to spine), as the Lobdell corridor"}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: lobdell_skeletal
    kind: xy_band
    x: sternum_deflection
    y: impactor_force
    file: corridors/data/thorax_hub_kroell_lobdell_lebarbe/lobdell1972_16mph_corridors_skeletal_in_lb.csv
    lower: Lower
    upper: Upper
    mean: Average
    description: Lobdell et al. 1973 corridor for this condition, skeletal deflection
  - id: kroell_specimens
    kind: specimens
    x: chest_deflection
    y: impactor_force
    file: corridors/data/thorax_hub_kroell_lobdell_lebarbe/kroell1971_16mph_50lb_individual_force_deflection_in_lb_dense_ARCGen-Python.csv
    specimens: [12FF, 13FM, 14FF, 15FM, 18FM, 19FM, 20FM, 22FM]
    construct: {method: arcgen}
    description: >
      ARCGen corridor (characteristic average and ellipse envelope, 1 SD) that biofid builds from
      the eight PMHS force-deflection loops (total deflection), unscaled
ratings:
  - {method: containment, corridor: lobdell_skeletal, weight: 0.25}
  - {method: peak, corridor: lobdell_skeletal, weight: 0.25}
  - {method: containment, corridor: kroell_specimens, weight: 0.25}
  - {method: peak, corridor: kroell_specimens, weight: 0.25}
notes: >
  The Lobdell corridor is drawn in skeletal deflection; it is compared with the model's
  sternum-to-spine deflection, not with the total deflection of the Kroell curves. ARCGen's
  conversion of the corridor to total deflection (+0.5 in, -150 lb) is an interpretation and is
  not used. Subject sexes from the specimen ids (FF female, FM male).
