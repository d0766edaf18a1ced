# Provenance of miller2013_nearside_8ms_corridors.csv (verbatim copy; see README.md here).
original: >
  Miller C.S., Madura N.H., Schneider L.W., Klinich K.D., Reed M.P., Rupp J.D. (2013) PMHS
  impact response in 3 m/s and 8 m/s nearside impacts with abdomen offset. Stapp Car Crash
  Journal 57, SAE 2013-22-0006. Near-side lateral sled impacts of seated PMHS by a rigid, padded,
  segmented wall (load plates at thorax, abdomen, pelvis - iliac wing and greater trochanter - and
  mid-thigh; abdomen plate offset towards the subject). This file: 8 m/s, three male PMHS (NBA1004, NBA1005, NBA1006); mean response
  curves and corridor polygons of the plate forces and of thorax and abdomen deflection.
source:
  by: "SAFER HBM team (digitised from the paper's figures)"
  repository: saferhbm/validation
  commit: 0e98d2e4c553666fc8a18702953aa6257462aca4
  path: validation/Miller-2013-Nearside/data/experiment_data/8ms.csv
licence: >
  Apache-2.0 (saferhbm/validation); the numbers are digitised from the publication's figures,
  (c) SAE / Stapp Association.
copied_from: ../shared/reference-data/07_lateral_sled_miller2013/miller2013_nearside_8ms_corridors.csv
notes: >
  ';'-separated, three header rows (row 1 channel, row 2 avg or cor, row 3 X or Y), columns of
  unequal lengths; the headers repeat, so the curves are declared by file column (x_index,
  y_index). Channels: TX thorax plate force, AB abdomen plate force, PLGT pelvis plate at the
  greater trochanter, PLIW pelvis plate at the iliac wing, PLComb the two pelvis plates
  combined, FM mid-thigh plate force, TX_def thorax deflection, AB_def abdomen deflection. Force
  channels are ordered cor, cor, avg, avg; the two deflection channels avg, avg, cor, cor. Units
  (reference README, from the numbers and the SAFER notebook SAFER_11.0/Miller-2013.ipynb): time in seconds in every column (the README's millisecond exception concerns the 3 m/s file only; the values here run to 0.1).
  Force in N (peaks about 1.3-2.5 kN at 3 m/s, 2.5-4.3 kN at 8 m/s). Deflection: not stated in
  the file; values 0-48, consistent with millimetres (read as mm). A cor column pair is a closed
  polygon traced as X, Y vertices: *_upper and *_lower are its branches from the leftmost to the
  rightmost vertex, *_polygon the polygon as stored; *_mean is the avg curve. Time zero is the
  wall's contact with the subject (the SAFER notebook shifts its simulation by 370 ms to align).
  Digitised corridors, not specimen curves; the averaging and corridor method are the paper's.
  Check the 8 m/s pelvis channels against the paper before drawing strong conclusions (reference
  README).
  Read with time_order: sorted: the digitised points step back in time at a few places (by
  at most a small fraction of the time range: digitisation jitter), so biofid reads them ordered by time,
  points of equal time merged to their mean; the file is unchanged.
format:
  delimiter: ";"
  header_rows: 3
  layout: explicit
  name_row: 1
  x_unit: s
  y_unit: N
  curves:
    - {name: TX_mean, x_index: 3, y_index: 4, time_order: sorted}
    - {name: TX_upper, x_index: 1, y_index: 2, part: upper, time_order: sorted}
    - {name: TX_lower, x_index: 1, y_index: 2, part: lower, time_order: sorted}
    - {name: TX_polygon, x_index: 1, y_index: 2}
    - {name: AB_mean, x_index: 7, y_index: 8, time_order: sorted}
    - {name: AB_upper, x_index: 5, y_index: 6, part: upper, time_order: sorted}
    - {name: AB_lower, x_index: 5, y_index: 6, part: lower, time_order: sorted}
    - {name: AB_polygon, x_index: 5, y_index: 6}
    - {name: PLGT_mean, x_index: 11, y_index: 12, time_order: sorted}
    - {name: PLGT_upper, x_index: 9, y_index: 10, part: upper, time_order: sorted}
    - {name: PLGT_lower, x_index: 9, y_index: 10, part: lower, time_order: sorted}
    - {name: PLGT_polygon, x_index: 9, y_index: 10}
    - {name: PLIW_mean, x_index: 15, y_index: 16, time_order: sorted}
    - {name: PLIW_upper, x_index: 13, y_index: 14, part: upper, time_order: sorted}
    - {name: PLIW_lower, x_index: 13, y_index: 14, part: lower, time_order: sorted}
    - {name: PLIW_polygon, x_index: 13, y_index: 14}
    - {name: PLComb_mean, x_index: 19, y_index: 20, time_order: sorted}
    - {name: PLComb_upper, x_index: 17, y_index: 18, part: upper, time_order: sorted}
    - {name: PLComb_lower, x_index: 17, y_index: 18, part: lower, time_order: sorted}
    - {name: PLComb_polygon, x_index: 17, y_index: 18}
    - {name: FM_mean, x_index: 23, y_index: 24, time_order: sorted}
    - {name: FM_upper, x_index: 21, y_index: 22, part: upper, time_order: sorted}
    - {name: FM_lower, x_index: 21, y_index: 22, part: lower, time_order: sorted}
    - {name: FM_polygon, x_index: 21, y_index: 22}
    - {name: TX_def_mean, x_index: 25, y_index: 26, y_unit: mm, time_order: sorted}
    - {name: TX_def_upper, x_index: 27, y_index: 28, y_unit: mm, part: upper, time_order: sorted}
    - {name: TX_def_lower, x_index: 27, y_index: 28, y_unit: mm, part: lower, time_order: sorted}
    - {name: TX_def_polygon, x_index: 27, y_index: 28, y_unit: mm}
    - {name: AB_def_mean, x_index: 29, y_index: 30, y_unit: mm, time_order: sorted}
    - {name: AB_def_upper, x_index: 31, y_index: 32, y_unit: mm, part: upper, time_order: sorted}
    - {name: AB_def_lower, x_index: 31, y_index: 32, y_unit: mm, part: lower, time_order: sorted}
    - {name: AB_def_polygon, x_index: 31, y_index: 32, y_unit: mm}
