# Kent 2004 table-top thorax, rigid hub: individual PMHS force-deflection curves (loading phase),
# corridor built by biofid with ARCGen.
id: kent2004_tabletop_hub
title: Thorax table-top loading by a rigid hub, 15 PMHS (Kent, Lessley, Sherwood 2004)
body_region: thorax
subjects:
  type: PMHS
  count: 15
  anthropometry:
    reference: as tested (unscaled)
    mass: 68.3 kg
    stature: 169.7 cm
    age: 54-85 y (mean 69.5)
    sex: 7 M, 8 F
citation:
  authors: [Kent R., Lessley D., Sherwood C.]
  year: 2004
  title: Thoracic response to dynamic, non-impact loading from a hub, distributed belt, diagonal belt, and double diagonal belts
  venue: Stapp Car Crash Journal 48:495 (PubMed 17230280)
setup:
  table_top:
    loading: hub
    rate: 1 m/s
    max_deflection: 39.4 mm
    location: hub centred at the mid-sagittal plane, about the 4th intercostal space (SAFER set-up)
model:
  part: thorax_tabletop_hub
  state: passive
channels:
  - {name: posterior_force, quantity: force, unit: N, description: posterior (table) reaction force}
  - {name: chest_deflection, quantity: length, unit: mm,
     description: chest deflection at the hub (anterior surface towards the table)}
  - {name: sternum_deflection, quantity: length, unit: mm, description: skeletal deflection of the sternum}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: pmhs_corridor
    kind: specimens
    x: chest_deflection
    y: posterior_force
    file: corridors/data/thorax_tabletop_kent2004/kent2004_Hub_individual_PMHS_mm_N.csv
    specimens: [Cad157, Cad186, Cad176, Cad177, Cad182, Cad147, Cad155, Cad173, Cad145, Cad170, Cad178, Cad188, Cad187, Cad190, Cad189]
    construct: {method: arcgen}
    description: >
      ARCGen corridor (characteristic average and ellipse envelope, 1 SD) that biofid builds from
      the 15 PMHS posterior force-chest deflection curves, loading phase, unscaled
ratings:
  - {method: containment, corridor: pmhs_corridor, weight: 0.4}
  - {method: iso18571_band, corridor: pmhs_corridor, weight: 0.3}
  - {method: peak, corridor: pmhs_corridor, weight: 0.3}
injury_criteria:
  - {criterion: chest_deflection, channels: [chest_deflection]}
notes: >
  Loading phase only: Kent's curves end at peak deflection, and so does the run. It ends at 39.4
  mm, where the boundaries of the ARCGen corridor end (the characteristic average ends at the mean
  peak deflection, 36.6 mm, and is extended to the envelope; `biofid corridor build --method
  arcgen` on the file), which is where the ratings expect the response to end: the x-y ratings
  rate the response up to its last sample above the corridor's final force and the peak rating
  takes the boundaries' largest deflections as the target range. A response that stops at the mean
  peak deflection is not rated at all by containment and ISO/TS 18571 (reported to the ratings
  layer). The loading rate is not in the reference data ("loading rate / target compression of
  each test - not verified"); literature 000 says the deflection was applied "at a rate similar to
  that experienced by restrained PMHS in a 48-km/h sled test"; biofid assumes 1 m/s. Deflection
  and force as digitised by the SAFER HBM team (chest deflection mm, posterior force N); the
  curves are unscaled and the subjects older than AM50 (54-85 y). The distributed-belt condition
  is not in the public data. The chest_deflection criterion reports the prescribed peak deflection
  (a controlled input here, not a response).
