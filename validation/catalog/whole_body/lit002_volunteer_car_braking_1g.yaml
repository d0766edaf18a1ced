# Literature 002 Table 2 test 1: seated volunteers in a car braking at about 1 g for 1.7 s (the
# active human model's 1 g car braking test, ref. [2] there); chest displacement at the belt and
# neck displacement at a collar. No public numeric data. Active: volunteers.
id: lit002_volunteer_car_braking_1g
title: Volunteer passengers in 1 g car braking for 1.7 s (literature 002 Table 2 test 1)
body_region: whole_body
subjects:
  type: volunteer
  count: 2
  anthropometry:
    reference: "as tested (literature 002's ref. [2]; unscaled); the number of volunteers is not in the project's sources: at least two (literature 002 speaks of volunteers)"
citation:
  authors: ["see literature 002 (its ref. [2]; authors not in the project's sources)"]
  year: 2013
  title: "Volunteer 1 g car braking (literature 002's reference 2; full title not in the project's sources)"
  venue: "described in: Evaluation of an active multi-body human model for braking and frontal crash events (literature 002, Table 2 test 1, Figs. 13-14)"
setup:
  frontal_sled:
    speed: 0 m/s
    belt: {pretension: 50 N}
    braking: {deceleration: 9.81 m/s^2, duration: 1.7 s}
    axes: {z: down}
    duration: 100 ms
    description: car seat, 3-point belt, braking at about 1 g for 1.7 s (literature 002 Table 2 test 1)
model:
  part: occupant_frontal
  state: active
channels:
  - {name: t8_x, quantity: length, unit: mm, description: "chest (T8 level) x displacement relative to the car; literature 002 measures the chest at the belt"}
  - {name: t1_x, quantity: length, unit: mm, description: "T1 x displacement relative to the car; literature 002 measures the neck at a collar"}
processing:
  sample_interval: 1 ms
corridors:
  - id: chest_x
    kind: time_band
    x: time
    y: t8_x
    lower: lower
    upper: upper
    missing_data:
      paper: literature 002 ref. [2] (volunteer 1 g car braking), as its Fig. 13 shows it
      figure: chest displacement at the belt of the volunteers in 1 g car braking (literature 002 Fig. 13)
      expected_file: corridors/data/user/volunteer_braking_1g_chest_x.csv
      format: >-
        ';'-separated (time ms, displacement mm) column pairs named lower and upper (the
        volunteers' range), time from the end of braking (see notes); with a .provenance.yaml
        sidecar
    description: chest displacement of the volunteers (not public)
ratings:
  - {method: cora, corridor: chest_x, weight: 1}
notes: >
  Literature 002 copies the volunteers' curves (Figs. 13, 14) from its ref. [7]; no numbers are
  public. t = 0 of the outputs is the end of braking (frontal_sled's crash onset; this test has
  no crash pulse), so the braking phase is at negative times: a corridor put here must use the
  same time axis. The volunteers wore thick winter coats (literature 002), not represented.
