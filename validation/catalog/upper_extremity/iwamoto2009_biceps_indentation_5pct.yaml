# Iwamoto 2009 biceps brachii indentation at 5 % activation, as literature 000 describes it. No
# public numeric data: the corridor is named, not shipped.
id: iwamoto2009_biceps_indentation_5pct
title: Biceps brachii indentation by a 7 mm indenter at 5 % activation, one volunteer (Iwamoto et al. 2009)
body_region: upper_extremity
subjects:
  type: volunteer
  count: 1
  anthropometry:
    reference: "one healthy male volunteer, close to AM50 (literature 000)"
    mass: 75 kg
    stature: 176 cm
    age: 33 y
    sex: male
citation:
  authors: [Iwamoto M. et al.]
  year: 2009
  title: "Biceps indentation of a volunteer at two activation levels (literature 000's reference 22; full title not in the project's sources)"
  venue: "described in: Investigation of pre-impact bracing effects for injury outcome using an active human FE model with 3D geometry of muscles (literature 000)"
setup:
  indentation:
    activation: 5 %
    depth: 20 mm
    rate: 10 mm/s
    indenter_diameter: 7 mm
    location: most bulging part of the biceps brachii, elbow at 90 deg, subject supine
model:
  part: biceps
  state: active
channels:
  - {name: indenter_force, quantity: force, unit: N, description: force on the indenter}
  - {name: indentation, quantity: length, unit: mm, description: indentation depth}
  - {name: muscle_force, quantity: force, unit: N, description: tension of the biceps line muscle}
corridors:
  - id: force_indentation
    kind: xy_band
    x: indentation
    y: indenter_force
    lower: lower
    upper: upper
    mean: mean
    missing_data:
      paper: Iwamoto et al. 2009 (literature 000's reference 22), reproduced in literature 000, Fig. 4
      figure: "force-displacement curve of the indentation test at 5 % activation (with the 5 kg weight), literature 000 Fig. 4"
      expected_file: corridors/data/user/iwamoto2009_biceps_indentation_5pct.csv
      format: >-
        ';'-separated (displacement mm, force N) column pairs named lower, upper and mean, with a
        .provenance.yaml sidecar (docs/corridor-data.md); one volunteer's curve is the mean, the
        band a tolerance the user states (literature 003 accepted +-15 %)
    description: the volunteer's force-indentation curve at 5 % activation (not public)
ratings:
  - {method: iso18571_band, corridor: force_indentation, weight: 0.5}
  - {method: containment, corridor: force_indentation, weight: 0.5}
notes: >
  No public numeric data are known (reference README, "Tests without public data"): the test runs
  and is reported "not rated: no corridor data" until the curve is put where missing_data says.
  Literature 000: the subject pushed the 7 mm indenter into his biceps himself, without (0.16 %)
  and with (5 %) a 5 kg weight on the wrist; the activations are the averages of the measured EMG;
  the measured displacement history drove the model's indenter. biofid drives it at a constant 10
  mm/s to 20 mm (assumed: the displacement history and the final depth are in the figure only; the
  issue quotes forces up to about 25 N). Line-muscle model: the muscle's transverse solid is a
  compression-only spring (biceps/transverse_stiffness), activation adds the tension's transverse
  component; the 7 mm diameter enters only through that spring's default.
