# Provenance of kinematics.csv (verbatim copy; see ../README.md, section 6b). Of the SAFER
# folder's other 80 files, those the sled tests rate against are copied beside it, each with
# its own sidecar.
original: >
  Shaw G., Parent D., Purtsezov S., Lessley D., Crandall J., Kent R., Guillemot H., Ridella
  S.A., Takhounts E., Martin P. (2009) Impact response of restrained PMHS in frontal sled tests:
  skeletal deformation patterns under seat belt loading. Stapp Car Crash Journal 53:1-48. Eight
  male PMHS (runs 1294, 1295, 1358, 1359, 1360, 1378, 1379, 1380), rigid seat, shoulder belt and
  separate lap belt.
doi: 10.4271/2009-22-0001
source:
  by: "SAFER HBM team (\"The reference values from the paper were digitalised\"); origin of this file not stated"
  repository: saferhbm/validation
  commit: 5a08553d435691bc0acb310a94bb09ce3ccee170
  path: validation/Shaw-2009-gold-standard-1/experiment_data/kinematics.csv
licence: >
  Apache-2.0 (saferhbm/validation); the underlying results are (c) the publisher (Stapp
  Association) / the authors.
copied_from: ../shared/reference-data/06_sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/kinematics.csv
notes: >
  Columns: time (0-200 ms, 1 ms) and lower / mean / upper (suffix l, m, u) X, Y, Z displacement
  in mm of head (h), L2, L4, left and right acromion (la, ra), pelvis (p), T1, T8, e.g. hXl,
  hXm, hXu. The reference README infers (not stated by SAFER) that the file probably reproduces
  the Ash et al. 2012 IRCOBI corridors (IRC-12-21, eight PMHS, 40 km/h), whose channel set it
  matches; cite Ash 2012 for these corridors once confirmed against the paper. The SAFER
  notebook states "Sled velocity 40 km/h" in a table and "a change in velocity of 30km/h and a
  peak acceleration of about 12-15 G's" in the text: check the paper. Displacements relative to
  the vehicle buck (Ash 2012 abstract). Observed in the file (computed here): lower <= mean <=
  upper holds at every sample except four near the end (hX at 199 ms, l2X at 189 ms, t1Y and t8X
  at 200 ms); kept as published.
format:
  delimiter: ","
  header_rows: 1
  layout: columns
  name_row: 1
  x_column: time
  x_unit: ms
  y_unit: mm
