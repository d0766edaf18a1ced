# Calibrated parameter set written by `biofid calibrate calibration/problems/am50_default.yaml`.
# Values not listed keep the body model's defaults. Uncertainty: 1 SD from the Ceres
# covariance of the corridor residuals (linearised; corridor half-width read as 1 SD).
#
#   parameter                               value           sd            start                      bounds
#   thorax/skin_stiffness           1523.18 lb/in    840 lb/in        600 lb/in            [50, 5000] lb/in
#   thorax/stiffness                142.585 lb/in    123 lb/in        150 lb/in            [10, 2000] lb/in
#   thorax/damping                  2.545 lb*s/in 1.22 lb*s/in        3 lb*s/in           [0.1, 50] lb*s/in
#   thorax/spine_mass                  23.0225 kg      15.8 kg          27.2 kg                  [5, 60] kg
#   bone/yield_stress                 114.176 MPa     35.2 MPa         95.4 MPa               [40, 250] MPa
#
# correlation:
#   thorax/skin_stiffness         1.000 -0.073 -0.211  0.042  0.000
#   thorax/stiffness             -0.073  1.000 -0.354 -0.370  0.000
#   thorax/damping               -0.211 -0.354  1.000  0.467  0.000
#   thorax/spine_mass             0.042 -0.370  0.467  1.000  0.000
#   bone/yield_stress             0.000  0.000  0.000  0.000  1.000
#
# scores (validation::Runner, as `biofid run` reports them):
#   test                         role       before   after    gate  status after
#   lebarbe2012_hub_4.3ms        fitted      0.998   0.997    0.58  passed
#   lebarbe2012_hub_6.7ms        fitted      0.726   0.983    0.58  passed
#   ivarsson2009_femur_bending   fitted      1.000   1.000    0.58  passed
#   ewing1972_nbdl_15g_head_acceleration held out    0.565   0.565    0.58  failed
#   ewing1972_nbdl_15g_head_kinematics held out    0.543   0.543    0.58  failed
#   harden2021_tibia_lateral_bending held out    0.296   0.277    0.58  failed
#   iwamoto2009_biceps_indentation_0.16pct held out        -       -    0.58  not_rated
#   iwamoto2009_biceps_indentation_5pct held out        -       -    0.58  not_rated
#   kajzer1997_knee_bending_40kmh held out        -       -    0.58  not_rated
#   kajzer1997_knee_shear_40kmh  held out        -       -    0.58  not_rated
#   kajzer1999_knee_bending_20kmh held out        -       -    0.58  not_rated
#   kajzer1999_knee_shear_20kmh  held out        -       -    0.58  not_rated
#   kent2004_tabletop_belt       held out    0.883   0.266    0.58  failed
#   kent2004_tabletop_double_belt held out    0.911   0.277    0.58  failed
#   kent2004_tabletop_hub        held out    0.515   0.232    0.58  failed
#   kroell1971_hub_16mph         held out    0.502   0.711    0.58  passed
#   lit002_volunteer_car_braking_1g held out        -       -    0.58  not_rated
#   lit002_volunteer_sled_3.8g   held out        -       -    0.58  not_rated
#   miller2013_nearside_lateral_sled_3ms held out    0.403   0.403    0.58  failed
#   miller2013_nearside_lateral_sled_8ms held out    0.268   0.268    0.58  failed
#   shaw2009_pmhs_frontal_sled_40kmh held out    0.383   0.376    0.58  failed
#   vezin2001_pmhs_frontal_sled_50kmh_load_limiter held out        -       -    0.58  not_rated
#   viano1989_lateral_abdomen_4.8ms held out    0.440   0.440    0.58  failed
#   viano1989_lateral_abdomen_6.8ms held out    0.838   0.838    0.58  passed
#   viano1989_lateral_abdomen_9.4ms held out    0.799   0.799    0.58  passed
#   viano1989_lateral_pelvis_5.2ms held out    0.387   0.387    0.58  failed
#   viano1989_lateral_pelvis_9.8ms held out    0.286   0.286    0.58  failed
#   viano1989_lateral_thorax_4.4ms held out    0.586   0.586    0.58  passed
#   viano1989_lateral_thorax_6.5ms held out    0.813   0.813    0.58  passed
#   viano1989_lateral_thorax_9.5ms held out    0.828   0.828    0.58  passed
#   yamada1970_femur_bending     held out        -       -    0.58  not_rated
#   yamada1970_fibula_bending    held out        -       -    0.58  not_rated
#   yamada1970_tibia_bending     held out        -       -    0.58  not_rated
name: am50-calibrated
body_model: am50
origin: |
  biofid calibrate calibration/problems/am50_default.yaml (problem 'am50-calibrated', file hash 4ded44f3716d8d8f) at commit 3ba7499069d6f43ecf5b43ddcfcf760f8416ef32; ceres levenberg_marquardt (autodiff), cost 1.8673 -> 0.53142, Function tolerance reached. |cost_change|/cost: 2.715912e-15 <= 1.000000e-14 (18 residual and 12 Jacobian evaluations, 12 successful and 6 unsuccessful steps); start values: am50 defaults; fitted (score before -> after): lebarbe2012_hub_4.3ms 0.998 -> 0.997, lebarbe2012_hub_6.7ms 0.726 -> 0.983, ivarsson2009_femur_bending 1.000 -> 1.000; held out: ewing1972_nbdl_15g_head_acceleration 0.565 -> 0.565, ewing1972_nbdl_15g_head_kinematics 0.543 -> 0.543, harden2021_tibia_lateral_bending 0.296 -> 0.277, iwamoto2009_biceps_indentation_0.16pct - -> -, iwamoto2009_biceps_indentation_5pct - -> -, kajzer1997_knee_bending_40kmh - -> -, kajzer1997_knee_shear_40kmh - -> -, kajzer1999_knee_bending_20kmh - -> -, kajzer1999_knee_shear_20kmh - -> -, kent2004_tabletop_belt 0.883 -> 0.266, kent2004_tabletop_double_belt 0.911 -> 0.277, kent2004_tabletop_hub 0.515 -> 0.232, kroell1971_hub_16mph 0.502 -> 0.711, lit002_volunteer_car_braking_1g - -> -, lit002_volunteer_sled_3.8g - -> -, miller2013_nearside_lateral_sled_3ms 0.403 -> 0.403, miller2013_nearside_lateral_sled_8ms 0.268 -> 0.268, shaw2009_pmhs_frontal_sled_40kmh 0.383 -> 0.376, vezin2001_pmhs_frontal_sled_50kmh_load_limiter - -> -, viano1989_lateral_abdomen_4.8ms 0.440 -> 0.440, viano1989_lateral_abdomen_6.8ms 0.838 -> 0.838, viano1989_lateral_abdomen_9.4ms 0.799 -> 0.799, viano1989_lateral_pelvis_5.2ms 0.387 -> 0.387, viano1989_lateral_pelvis_9.8ms 0.286 -> 0.286, viano1989_lateral_thorax_4.4ms 0.586 -> 0.586, viano1989_lateral_thorax_6.5ms 0.813 -> 0.813, viano1989_lateral_thorax_9.5ms 0.828 -> 0.828, yamada1970_femur_bending - -> -, yamada1970_fibula_bending - -> -, yamada1970_tibia_bending - -> -
values:
  thorax/skin_stiffness: 1523.18351337 lb/in  # sd 840 lb/in (55 %)
  thorax/stiffness: 142.58545492 lb/in  # sd 123 lb/in (86 %)
  thorax/damping: 2.54500447762 lb*s/in  # sd 1.22 lb*s/in (48 %)
  thorax/spine_mass: 23.0224924354 kg  # sd 15.8 kg (69 %)
  bone/yield_stress: 114.175689276 MPa  # sd 35.2 MPa (31 %)
uncertainty:
  thorax/skin_stiffness: 839.735649193 lb/in
  thorax/stiffness: 122.957415908 lb/in
  thorax/damping: 1.21657470825 lb*s/in
  thorax/spine_mass: 15.8315243873 kg
  bone/yield_stress: 35.2430617841 MPa
