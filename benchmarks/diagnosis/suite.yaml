# The diagnosis benchmark's cases (benchmarks/diagnosis/suite.py expands them; docs/diagnosis.md,
# "Benchmark"). Every case: 3 landings (drop01 fitted, drop02-03 held out), plate noise noise_n [N]
# (default 2 N), the nuisance of benchmarks/diagnosis/cases.py on.
#
# Three seed ranges, never mixed:
# * calibration: null subjects only. They set the method's thresholds
#   (pipeline/diagnosis/calibration.yaml, python -m benchmarks.diagnosis.calibrate) and the oracle's
#   null distribution (the same oracle search on subjects with nothing missing).
# * development: the range a design is tried on, as often as wanted.
# * final: run once a design is frozen (the commit in design_commit); its numbers are reported beside the
#   development ones, never used to choose anything.
# The rule: every threshold (the method's reduction and structure thresholds, the oracle's detection
# threshold) is calibrated on the calibration seeds only; a design (a rule, a budget, which thresholds
# to have) may be chosen by looking at the development seeds, never at the final ones. score.py
# refuses thresholds whose provenance names seeds outside the calibration range
# (score.check_calibration_seeds), and takes the oracle's null distribution from cal- records only.
# Case names are <range>-<kind>-...: none collides with a subject name (S01, opencap-s5).
ranges:
  calibration: {seeds_from: 1000}
  development: {seeds_from: 20000}
  final: {seeds_from: 70000}
# The commit whose method the final range measures: the decision rebuilt on the instrument (accept on the
# held-out reduction beyond the extension's threshold, the finding named when it leaves structure with that
# said; thresholds from model-made and generator-made calibration nulls), frozen after the development
# seeds and scored once on the final records. Its search (rank, refits) is the earlier design commit
# 22d36a7's, unchanged, so the records of that search are scored by this decision.
design_commit: b0d20cd
calibration:
  nulls: 59                     # n + 1 = 60: the 95 % order statistic is the 57th value, exactly 5 %
  oracle_nulls: 30              # of these, the first n also run the oracle arm (its null distribution)
  # generator-made nulls (generated.py), their own seeds (9000 on): the thresholds are taken as the larger
  # of the two kinds' (calibrate.py), so that each kind's false-positive rate is bounded; 20: the 95 %
  # order statistic is then their largest value (a new one exceeds it with probability 1/21)
  generator_nulls: 20
sweep:                          # each library extension at log-spaced sizes, from invisible to obvious
  seeds_per_size: 2
  extensions:
    viscera:
      size: mass_kg
      unit: kg
      sizes: [1.0, 2.0, 4.0, 8.0, 14.0]               # bound 15 kg; S01 carries 8 kg
      fixed: {frequency_hz: 6.0, damping_ratio: 0.3}
    heel_pad_bottoming:
      size: stiffness_n_per_m2
      unit: N/m^2
      sizes: [1.0e+8, 3.0e+8, 1.0e+9, 3.0e+9, 1.0e+10]  # library default 1e9
      fixed: {}
    heel_pad_hysteresis:
      size: fraction
      unit: "1"
      sizes: [0.05, 0.1, 0.2, 0.4, 0.8]                 # bound 0.9; default 0.3
      fixed: {}
    torque_onset:
      size: delay_s
      unit: s
      sizes: [0.005, 0.01, 0.02, 0.04, 0.08]            # bound 0.1 s; default 0.04 s
      fixed: {}
    arm_mass:
      size: mass_kg
      unit: kg
      sizes: [0.5, 1.0, 2.0, 4.0, 8.4]                  # default 8.4 kg (9.88 % of 85 kg)
      fixed: {}
    cubic_coupling:
      size: stiffening
      unit: "1"
      sizes: [0.1, 0.3, 1.0, 3.0, 10.0]                 # bound 10; default 1
      fixed: {}
    plate_dynamics:
      size: response_time_s
      unit: s
      # natural frequency 1500, 900, 550, 330, 200 Hz (tau = 1 / (2 pi f); bound 1.06e-3 s = 150 Hz)
      sizes: [1.061e-4, 1.768e-4, 2.894e-4, 4.823e-4, 7.958e-4]
      fixed: {}
    stretch_reflex:             # a candidate for forefoot-first landings only (model.library.CANDIDATES)
      size: gain_n_m_s_per_rad
      unit: N m s/rad
      # bound 200; default 20 (the seed's joint damping is 29-57 N m s/rad); delay 40 ms, the default
      sizes: [5.0, 10.0, 20.0, 40.0, 80.0]
      fixed: {delay_s: 0.04}
      landings: [forefoot]
nulls:
  model: 30                     # model-level nulls per range (cases.py): the false-positive rate's n
  # generator-made nulls per range (generated.py: pipeline.synthetic's files through the workflow's
  # adapters). 20: with the 30 model ones, 50 scored nulls (one-sided 95 % bound 5.8 % at 0 false
  # positives); alone, 20 bound their own rate at 14 %, and a rate of 15 % on user-like data would show
  # at least one false positive in 96 % of runs (0.85^20 = 4 %). A base and a method job each.
  generator: 20
out_of_library:                 # cases.py RIDERS_OUT_OF_LIBRARY, one seed each per range
  kinds: [forefoot_fat_pad, hamstring_mass, forefoot_fat_pad_large, hamstring_mass_large]
pairs:                          # two effects at once (truth: both names)
  - {heel_pad_bottoming: {stiffness_n_per_m2: 3.0e+9}, viscera: {mass_kg: 8.0, frequency_hz: 6.0, damping_ratio: 0.3}}
  - {heel_pad_hysteresis: {fraction: 0.4}, torque_onset: {delay_s: 0.04}}
# Subsets (python -m benchmarks.diagnosis --subset NAME; --quick is --subset quick): each key
# overrides the full suite's; a subset's cases are the full suite's cases of the same names and seeds,
# so a subset's records are reused when more is run into the same folder.
subsets:
  quick:                        # checks the instrument end to end in 10 minutes on 2 idle cores
    # (25 jobs; the oracle nulls only for the one extension swept; its figures are too few to judge the
    # method by: 4 scored nulls, 3 model-level and 1 generator-made, bound a false-positive rate only
    # below 53 %)
    extensions: {heel_pad_bottoming: [1.0e+8, 1.0e+9, 1.0e+10]}
    seeds_per_size: 1
    model_nulls: 3
    generator_nulls: 1
    calibration_nulls: 0
    calibration_generator_nulls: 0
    oracle_nulls: 4
    out_of_library: []
    pairs: 0
  session:                      # what fitted in one working session on a shared machine (results.md)
    extensions:
      viscera: [1.0, 4.0, 14.0]
      heel_pad_bottoming: [1.0e+8, 1.0e+9, 1.0e+10]
      heel_pad_hysteresis: [0.05, 0.2, 0.8]
      torque_onset: [0.005, 0.02, 0.08]
      arm_mass: [0.5, 2.0, 8.4]
      cubic_coupling: [0.1, 1.0, 10.0]
      plate_dynamics: [1.061e-4, 2.894e-4, 7.958e-4]
    seeds_per_size: 1
    model_nulls: 8
    generator_nulls: 4
    calibration_nulls: 0
    calibration_generator_nulls: 0
    oracle_nulls: 4
    out_of_library: [forefoot_fat_pad_large, hamstring_mass_large]
    pairs: 0
  nulls:                        # the session subset's sweep with the full suite's nulls, out-of-library
    # cases and pairs (30 model-made + 20 generator-made nulls a range: the false-positive rate on 50
    # scored nulls, one-sided 95 % bound 5.8 % at none): what fits in about 1.5 h on 2 idle cores
    extensions:
      viscera: [1.0, 4.0, 14.0]
      heel_pad_bottoming: [1.0e+8, 1.0e+9, 1.0e+10]
      heel_pad_hysteresis: [0.05, 0.2, 0.8]
      torque_onset: [0.005, 0.02, 0.08]
      arm_mass: [0.5, 2.0, 8.4]
      cubic_coupling: [0.1, 1.0, 10.0]
      plate_dynamics: [1.061e-4, 2.894e-4, 7.958e-4]
    seeds_per_size: 1
    calibration_nulls: 0
    calibration_generator_nulls: 0
    oracle_nulls: 4
  sweep:                        # the full suite but for the oracle's null distribution: 19 calibration
    # nulls per extension instead of 30, the fewest for which their largest gain is the exact 95 %
    # order statistic (a new null exceeds it with probability 1/20); what fits in about 2 h on 2 idle
    # cores beside the nulls subset
    oracle_nulls: 19
  forefoot:                     # forefoot-first landings (cases.py and generated.py landing: forefoot):
    # the false-positive rate against the forefoot thresholds on 20 model-made and 10 generator-made
    # nulls a range (30 nulls: one-sided 95 % bound 9.5 % at none) and what the method sees of four
    # effects at two sizes, the stretch reflex among them (a candidate on these landings only); the oracle's null distribution from 4 forefoot calibration nulls (its
    # largest gain: a coarse 80 % order statistic)
    landing: forefoot
    extensions:
      viscera: [4.0, 14.0]
      heel_pad_bottoming: [1.0e+9, 1.0e+10]
      torque_onset: [0.02, 0.08]
      stretch_reflex: [10.0, 40.0]
    seeds_per_size: 1
    model_nulls: 20
    generator_nulls: 10
    calibration_nulls: 0
    calibration_generator_nulls: 0
    oracle_nulls: 4
    out_of_library: []
    pairs: 0
  forefoot_calibration:         # the forefoot calibration nulls alone (calibrate.py --landing forefoot): 59
    # model-made and 20 generator-made, as for the heel-first ones
    landing: forefoot
    extensions: {}
    seeds_per_size: 1
    model_nulls: 0
    generator_nulls: 0
    calibration_nulls: 59
    calibration_generator_nulls: 20
    oracle_nulls: 4
    out_of_library: []
    pairs: 0
  calibration:                  # the calibration nulls alone, for python -m benchmarks.diagnosis --subset calibration
    extensions: {}              # --recalibrate (then python -m benchmarks.diagnosis.calibrate DIR --write)
    seeds_per_size: 1
    model_nulls: 0
    generator_nulls: 0
    calibration_nulls: 59
    calibration_generator_nulls: 20
    oracle_nulls: 0
    out_of_library: []
    pairs: 0
