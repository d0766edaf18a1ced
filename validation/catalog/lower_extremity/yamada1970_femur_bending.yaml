# Yamada 1970 quasi-static 3-point bending of the wet femur (ages 20-39), as literature 004 uses
# it to validate Active THUMS. No public numeric data: the corridor is named, not shipped.
id: yamada1970_femur_bending
title: Femur quasi-static 3-point bending, wet bones of ages 20-39 (Yamada 1970)
body_region: lower_extremity
subjects:
  type: PMHS
  count: 1
  anthropometry:
    reference: "average load-deflection curve of wet femurs, ages 20-39 (as literature 004 describes it; the number of bones is in the book only)"
    age: 20-39 y
citation:
  authors: [Yamada H.]
  year: 1970
  title: Strength of Biological Materials (Evans F.G., ed.)
  venue: Williams & Wilkins, Baltimore
setup:
  three_point_bending:
    span: 350 mm
    rate: 1 m/s
    max_deflection: 20 mm
    dynamic: false
    direction: antero-posterior
model:
  part: femur
  state: passive
channels:
  - {name: force, quantity: force, unit: N, description: load on the loading head}
  - {name: deflection, quantity: length, unit: mm, description: deflection at the loading head}
  - {name: moment, quantity: moment, unit: N*m, description: largest section bending moment}
  - {name: fractured, quantity: dimensionless, unit: "1", description: 1 once the shaft is broken through}
corridors:
  - id: load_deflection
    kind: xy_band
    x: deflection
    y: force
    lower: lower
    upper: upper
    mean: mean
    missing_data:
      paper: Yamada H. (1970) Strength of Biological Materials, Williams & Wilkins (reproduced in literature 004, Fig. 5)
      figure: "load-deflection curve of the wet femur in 3-point bending, ages 20-39 (Yamada's average curve)"
      expected_file: corridors/data/user/yamada1970_femur_3pb.csv
      format: >-
        ';'-separated (deflection mm, load N) column pairs named lower, upper and mean, with a
        .provenance.yaml sidecar (docs/corridor-data.md); Yamada gives one average curve: its
        mean, and a band whose width the user must justify from the book (e.g. its ranges)
    description: Yamada's load-deflection curve of the femur (not public)
ratings:
  - {method: containment, corridor: load_deflection, weight: 0.5}
  - {method: peak, corridor: load_deflection, weight: 0.5}
notes: >
  No public numeric copy of Yamada's curves is known (reference README, "Tests without public
  data"): the test runs and is reported "not rated: no corridor data" until the curve is put where
  missing_data says. Literature 004 fixed the bones "fully ... at the posterior ends" and
  compressed their centre at 1.0 m/s in its simulations; Yamada supported them "by plaster or
  concrete at bottom ends": biofid uses simple supports (elastic stiffness 48 EI / L^3) and a
  quasi-static load at 1 m/s (the rate only sets the time axis). The span, 350 mm, is assumed (the
  book gives the bones' lengths). The section is biofid's AM50 mid-shaft (a circle), not Yamada's
  specimens'.
