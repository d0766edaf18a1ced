# Literature 002 Table 2 test 2: volunteers seated on a rigid sled seat with a 3-point belt, 3.8 g
# frontal sled (its refs. [21], [22]); head top, T1 and iliac crest x displacement relative to the
# sled (literature 002 Figs. 15-17: its model best at reaction time 25 ms, co-contraction 0.5). No
# public numeric data. Active: volunteers.
id: lit002_volunteer_sled_3.8g
title: Volunteers in a 3.8 g frontal sled, rigid seat, 3-point belt (literature 002 Table 2 test 2)
body_region: whole_body
subjects:
  type: volunteer
  count: 2
  anthropometry:
    reference: "as tested (literature 002's refs. [21], [22]; unscaled); the number of volunteers is not in the project's sources: at least two (literature 002 speaks of volunteers)"
citation:
  authors: ["see literature 002 (its refs. [21], [22]; authors not in the project's sources)"]
  year: 2013
  title: "Volunteer 3.8 g frontal sled tests (literature 002's references 21 and 22; full titles not in the project's sources)"
  venue: "described in: Evaluation of an active multi-body human model for braking and frontal crash events (literature 002, Table 2 test 2, Figs. 15-17)"
setup:
  frontal_sled:
    pulse:
      table: {unit_x: ms, unit_y: g, points: [[0, 0], [20, -3.8], [80, -3.8], [100, 0]]}
      source: >-
        idealised, not the measured pulse: literature 002 gives only the peak deceleration (3.8
        g, Table 2); a trapezoid of that peak with 20 ms ramps (change of velocity 10.7 km/h)
        stands in for it until the measured pulse is put here with its source
    speed: 10.7 km/h
    belt: {pretension: 50 N}
    axes: {z: down}
    duration: 300 ms
    description: rigid seat, 3-point belt, 3.8 g frontal sled pulse (literature 002 Table 2 test 2)
model:
  part: occupant_frontal
  state: active
channels:
  - {name: head_top_x, quantity: length, unit: mm, description: "head top x displacement relative to the sled (literature 002 Fig. 15)"}
  - {name: t1_x, quantity: length, unit: mm, description: "T1 x displacement relative to the sled (Fig. 16)"}
  - {name: pelvis_x, quantity: length, unit: mm, description: "pelvis x displacement relative to the sled (Fig. 17 measures the iliac crest)"}
processing:
  sample_interval: 1 ms
corridors:
  - id: head_top_x
    kind: time_band
    x: time
    y: head_top_x
    lower: lower
    upper: upper
    missing_data:
      paper: literature 002 refs. [21], [22] (volunteer 3.8 g sled), as its Fig. 15 shows them
      figure: head top x displacement w.r.t. the sled, volunteer response corridor (literature 002 Fig. 15)
      expected_file: corridors/data/user/volunteer_sled_3.8g_head_top_x.csv
      format: >-
        ';'-separated (time ms, displacement mm) column pairs named lower and upper; with a
        .provenance.yaml sidecar
    description: head top x displacement corridor of the volunteers (not public)
  - id: t1_x
    kind: time_band
    x: time
    y: t1_x
    lower: lower
    upper: upper
    missing_data:
      paper: literature 002 refs. [21], [22], as its Fig. 16 shows them
      figure: T1 x displacement w.r.t. the sled, volunteer response corridor (literature 002 Fig. 16)
      expected_file: corridors/data/user/volunteer_sled_3.8g_t1_x.csv
      format: >-
        ';'-separated (time ms, displacement mm) column pairs named lower and upper; with a
        .provenance.yaml sidecar
    description: T1 x displacement corridor of the volunteers (not public)
  - id: pelvis_x
    kind: time_band
    x: time
    y: pelvis_x
    lower: lower
    upper: upper
    missing_data:
      paper: literature 002 refs. [21], [22], as its Fig. 17 shows them
      figure: iliac crest x displacement w.r.t. the sled, volunteer response corridor (literature 002 Fig. 17)
      expected_file: corridors/data/user/volunteer_sled_3.8g_pelvis_x.csv
      format: >-
        ';'-separated (time ms, displacement mm) column pairs named lower and upper; with a
        .provenance.yaml sidecar
    description: pelvis x displacement corridor of the volunteers (not public)
ratings:
  - {method: cora, corridor: head_top_x, weight: 0.4}
  - {method: cora, corridor: t1_x, weight: 0.3}
  - {method: cora, corridor: pelvis_x, weight: 0.3}
notes: >
  No numbers of these volunteer tests are public (reference README, section 6: "only
  abstract-level numbers"): the test runs and is reported "not rated: no corridor data" until the
  curves are put where missing_data says. The pulse is idealised from the peak alone (its source
  says so). The model's pelvis point is the hip joint centre, not the iliac crest.
