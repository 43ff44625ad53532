# Literature defaults of a subject's model: what the subject-model stage
# (pipeline/subject_model, docs/model-parameters.md "Where a subject's parameters
# come from") uses where a subject has no measurement of its own.
#
# One copy of each number. The seed file (pain_challis_2006.yaml) already holds,
# with their citations, the constants that do not depend on the subject: Table 3
# torque generators, the heel-pad and forefoot contact laws, friction, pad
# thicknesses, the touchdown state of Table 2. This file does not repeat them:
# `from_seed` names them by address (model.parameter_value on the seed file), so a
# subject's model takes them from there, with the kind and source written here.
# What the seed file does not hold is given here as a value with its source: the
# coupling frequencies and damping ratios, foot and trunk point fractions. The
# seed file's couplings are in turn derived from the frequencies below with the
# seed's masses (k1 = m (2 pi f)^2 / 2, c = zeta sqrt(2 k1 m), rounded to three
# figures; tests/test_subject_model.py checks the derivation).
seed_file: pain_challis_2006.yaml

from_seed:
  # kind: how a subject's provenance records these (default = taken as they are)
  - kind: default
    source: Pain & Challis 2006, Table 3 (N m/deg and N m s/deg, our reading of the printed units)
    addresses: [ankle_torque.stiffness_n_m_per_deg, ankle_torque.damping_n_m_s_per_deg,
                knee_torque.stiffness_n_m_per_deg, knee_torque.damping_n_m_s_per_deg,
                hip_torque.stiffness_n_m_per_deg, hip_torque.damping_n_m_s_per_deg]
  - kind: default
    source: >-
      FITTED to the seed subject's landing (benchmarks/paper_reproduction.py --fit), not to
      this subject: a starting value for the fit stage (docs/fit.md)
    addresses: [ankle_torque.initial_torque_n_m, knee_torque.initial_torque_n_m,
                hip_torque.initial_torque_n_m, heel.normal.a, metatarsal_heads.normal.a]
  - kind: default
    source: Pain & Challis 2006, Methods (torques present at impact, from touchdown; reference = the touchdown angle)
    addresses: [ankle_torque.onset_s, knee_torque.onset_s, hip_torque.onset_s]
  - kind: default
    source: >-
      ESTIMATE in the seed file: heel-pad law F = a x^b + c x^d x' with b = 3, d = 1 and c
      chosen there (the Pain & Challis 2001 constants were not obtained); the forefoot
      takes the same law
    addresses: [heel.normal.b, heel.normal.c, heel.normal.d,
                metatarsal_heads.normal.b, metatarsal_heads.normal.c, metatarsal_heads.normal.d]
  - kind: default
    source: ESTIMATE in the seed file (barefoot on a force plate)
    addresses: [heel.friction.mu, heel.friction.stiffness_n_per_m, heel.friction.damping_n_s_per_m,
                metatarsal_heads.friction.mu, metatarsal_heads.friction.stiffness_n_per_m,
                metatarsal_heads.friction.damping_n_s_per_m]
  - kind: default
    source: >-
      ESTIMATE in the seed file: unloaded heel pad 15-20 mm (De Clercq et al. 1994; Aerts et
      al. 1995), forefoot 15 mm; compression beyond it flags a simulation
    addresses: [heel.pad_thickness_m, metatarsal_heads.pad_thickness_m]

# A subject without a landing trial (the seed's own subject) starts from the seed's
# touchdown state: Table 2 angles at impact, no rotation, straight down from its
# drop height, heel first.
initial:
  seed: initial
  source: Pain & Challis 2006, Table 2 (angles at impact) and Methods (heel first, 0.43 m drop)

couplings:
  # Starting values of the soft-tissue couplings where the subject has no impact test
  # of that segment. Natural frequency of the rider on its (held) bone in both
  # directions; two springs of k1 per direction: k1 = m (2 pi f_n)^2 / 2, and
  # c = zeta sqrt(2 k1 m) (pipeline/subject_model/coupling.py). The seed varied its
  # coupling constants by up to one order of magnitude (Methods, citing Pain & Challis
  # 2004), so these are a start for the fit stage, not a result.
  shank_coupling:
    test: shank                      # the soft-tissue test that measures this rider (role shank_test)
    natural_frequency_hz: 14.0
    frequency_source: >-
      Pain & Challis 2006, Table 4: the shank test's lowest peak (14, 28, 50 Hz; the paper's
      model 12 Hz), taken as the natural frequency (as the seed file does)
    range_hz: [12.0, 14.0]
  thigh_coupling:
    test: thigh
    natural_frequency_hz: 15.0
    frequency_source: Pain & Challis 2006, Table 4 (the paper's model 15 Hz; the thigh test 14 and 18 Hz)
    range_hz: [14.0, 18.0]
  trunk_coupling:
    test: null                       # no impact test exists for the trunk
    natural_frequency_hz: 5.0
    frequency_source: >-
      visceral oscillation of about 5 Hz (Minetti & Belli 1994, cited in the seed's
      Discussion); no trunk impact data exist
    range_hz: [4.0, 6.0]
  damping_ratio: 0.25
  damping_source: ESTIMATE (the seed file's choice; soft tissue rings for a few cycles after an impact)
  transverse_source: ESTIMATE (transverse = axial, as in the seed file)

foot:
  # Without landmarks at touchdown: the metatarsal heads on the sole at this fraction of the
  # heel-to-toe-tip length from the heel (the seed file's estimate). The ankle comes from
  # the inertia stage's fragment (docs/inertia.md, foot geometry).
  metatarsal_heads_from_heel_per_length: 0.73
  metatarsal_heads_source: >-
    ESTIMATE: ball-of-foot length / foot length about 0.73 in adult anthropometric surveys
    (as in the seed file)
trunk:
  # Without landmarks: the shoulder (drawing only) at this fraction of hip -> vertex.
  shoulder_from_hip_per_length: 0.613
  shoulder_source: >-
    ESTIMATE: acromion 0.818 H, greater trochanter 0.530 H, vertex 1.0 H (Winter 2009,
    Fig. 4.1): (0.818 - 0.530) / (1 - 0.530)
