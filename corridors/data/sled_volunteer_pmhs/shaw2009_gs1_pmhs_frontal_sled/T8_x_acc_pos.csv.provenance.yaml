# Provenance of T8_x_acc_pos.csv (verbatim copy; see ../README.md, section 6b).
original: >
  Shaw G., Parent D., Purtsezov S., Lessley D., Crandall J., Kent R., Guillemot H., Ridella
  S.A., Takhounts E., Martin P. (2009) Impact response of restrained PMHS in frontal sled tests:
  skeletal deformation patterns under seat belt loading. Stapp Car Crash Journal 53:1-48. Eight
  male PMHS (runs 1294, 1295, 1358, 1359, 1360, 1378, 1379, 1380), rigid seat, shoulder belt and
  separate lap belt, 40 km/h. This file: T8 x acceleration (forward positive): the upper corridor bound (_pos).
doi: 10.4271/2009-22-0001
source:
  by: "SAFER HBM team (\"The reference values from the paper were digitalised\")"
  repository: saferhbm/validation
  commit: 5a08553d435691bc0acb310a94bb09ce3ccee170
  path: validation/Shaw-2009-gold-standard-1/experiment_data/T8_x_acc_pos.csv
licence: >
  Apache-2.0 (saferhbm/validation); the underlying results are (c) the publisher (Stapp
  Association) / the authors.
copied_from: ../shared/reference-data/06_sled_volunteer_pmhs/shaw2009_gs1_pmhs_frontal_sled/T8_x_acc_pos.csv
notes: >
  Two columns without a header, time in ms and the value; digitised from the paper's figures by
  the SAFER team (points at irregular times). Unit: unit not stated; mean -21.2 at 73 ms, presumably g (reference README); read as g. The mean and its _neg / _pos (or
  low / high) bounds are separate files of the same channel, each with its own time points.
  Read with time_order: sorted: the digitised points step back in time at a few places (by
  at most 0.7 % of the time range: digitisation jitter), so biofid reads them ordered by time,
  points of equal time merged to their mean; the file is unchanged.
format:
  delimiter: ","
  header_rows: 0
  layout: explicit
  x_unit: ms
  y_unit: g
  curves:
    - {name: upper, x: column1, y: column2, time_order: sorted}
