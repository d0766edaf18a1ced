# Frontal thorax hub impact at 4.3 m/s against the Lebarbé & Petit 2012 corridors.
id: lebarbe2012_hub_4.3ms
title: Frontal thorax hub impact, 23.4 kg rigid disk at 4.3 m/s (Lebarbé & Petit 2012 corridors)
body_region: thorax
subjects:
  type: PMHS
  count: 10
  anthropometry:
    reference: 50th-percentile adult male targets (Lebarbé & Petit 2012)
    sex: male
citation:
  authors: [Lebarbé M., Petit P.]
  year: 2012
  title: New biofidelity targets for the thorax of a 50th percentile adult male in frontal impact
  venue: Proceedings of the IRCOBI Conference 2012, Dublin, Ireland
  url: http://www.ircobi.org/wordpress/downloads/irc12/pdf_files/89.pdf
setup:
  hub_impact:
    impactor: {mass: 23.4 kg, diameter: 152 mm, face: rigid disk}
    speed: 4.3 m/s
    location: mid-sternum, 4th intercostal space
    duration: 80 ms
model:
  part: thorax_frontal
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: N, description: force on the impactor face}
  - {name: chest_deflection, quantity: length, unit: mm,
     description: total chest deflection (impactor relative to spine while in contact)}
processing:
  sample_interval: 0.1 ms
corridors:
  - id: force_deflection
    kind: xy_band
    x: chest_deflection
    y: impactor_force
    file: corridors/data/thorax_hub_kroell_lobdell_lebarbe/lebarbe2012_hub_corridors_4.3_6.7ms_mm_N.csv
    lower: low_speed_4_3_min
    upper: low_speed_4_3_max
    mean: low_speed_4_3_mean
    description: force-deflection corridor (mean, upper, lower) at 4.3 m/s
ratings:
  - {method: containment, corridor: force_deflection, weight: 0.5}
  - {method: peak, corridor: force_deflection, weight: 0.5}
notes: >
  The corridors were digitised by the SAFER HBM team, who call them "unnormalised"; whether they
  are the 50th-percentile-scaled targets of the paper is to be checked against it. The model's
  deflection is the total (external) one.
