# S01: the embedded demo subject, modelled on the seed's subject (Pain & Challis
# 2006, Methods; text in shared/seed/). Generate with
#     python -m pipeline.synthetic make pipeline/synthetic/specs/S01.yaml --out raw/S01
# The answer key goes beside this file (S01.answer.yaml); nothing under raw/S01
# says what the truth holds beyond what a lab would write.
subject: S01
seed: 20060119
time_stamp: "2026-03-02, 09:30:00"     # printed in the QTM exports (a fixed date, never the clock)
description: Heel-first two-footed drop landings from 0.43 m, barefoot, arms squeezed across the chest; shank and thigh stamping impact tests with a 28-marker array; quiet standing.
source: Synthetic lab recordings (pipeline/synthetic), modelled on the subject of Pain & Challis (2006)
anthropometry:                          # seed, Methods; lengths from Table 1
  body_mass_kg: 85.0
  height_m: 1.75
  sex: male
  age_years: 27
  body_fat_fraction: 0.10
  segment_lengths_m: {foot: 0.265, shank: 0.410, thigh: 0.425, trunk: 0.863}
drop_height_m: 0.43
truth:
  base: model/params/pain_challis_2006.yaml
  values:
    # Table 1 masses sum to 87.76 kg for an 85 kg subject (+3.2 %, flagged in
    # docs/inertia-seed-comparison.md): every mass and moment of inertia is
    # scaled by 85 / 87.76 = 0.96855, so the plate weighs the subject the lab
    # weighed. Shank bone: the seed's 3.80e-3 kg m^2 is a tenth of a uniform
    # rod of 2.68 kg over 0.41 m (3.75e-2, flagged): read as a misprinted
    # exponent, 3.80e-2 (x 0.96855).
    foot.mass_kg: 2.1308
    foot.moment_of_inertia_kg_m2: 3.3124e-3
    shank.mass_kg: 2.5957
    shank.moment_of_inertia_kg_m2: 3.6805e-2
    shank_soft.mass_kg: 5.3851
    shank_soft.moment_of_inertia_kg_m2: 1.2785e-2
    thigh.mass_kg: 4.1648
    thigh.moment_of_inertia_kg_m2: 5.5207e-2
    thigh_soft.mass_kg: 12.9980
    thigh_soft.moment_of_inertia_kg_m2: 0.23245
    trunk.mass_kg: 6.0050
    trunk.moment_of_inertia_kg_m2: 0.43294
    trunk_soft.mass_kg: 51.7206
    trunk_soft.moment_of_inertia_kg_m2: 1.39471
    body_mass_kg: 85.0
    # Soft-tissue couplings (not in the seed, which tuned its own to its Table
    # 4): chosen so that the impact tests, as the soft-tissue stage measures
    # them, land near Table 4 (docs/synthetic.md, "S01 against the seed").
    # Per spring k1 = m (2 pi f)^2 / 2 and c = zeta sqrt(2 k1 m), zeta 0.08 (a
    # lightly damped tissue rings long enough for the seed's distinct
    # spectral peaks): shank axial 14 Hz, transverse 28 Hz (Table 4
    # experimental), attachments +-0.087 m (rotation near 50 Hz); thigh axial
    # 11 Hz (measured near 14 Hz: the limb rebounds and the bone side is then
    # light), transverse 18 Hz. Estimates.
    # Heel pad a FITTED: S01's mean peak near the subject's 16.4 BW (seed Results) with these
    # couplings (the seed file's 9.23e9 gives 14.5 BW here).
    heel.normal.a: 2.0e+10
    shank_coupling.axial.k1_n_per_m: 2.083e+4
    shank_coupling.axial.c_n_s_per_m: 37.9
    shank_coupling.transverse.k1_n_per_m: 8.334e+4
    shank_coupling.transverse.c_n_s_per_m: 75.8
    shank_coupling.attachments_along_m: [-0.087, 0.087]
    thigh_coupling.axial.k1_n_per_m: 3.104e+4
    thigh_coupling.axial.c_n_s_per_m: 71.9
    thigh_coupling.transverse.k1_n_per_m: 8.313e+4
    thigh_coupling.transverse.c_n_s_per_m: 117.6
  extensions:                           # the concealed effect: the seed suspects the trunk needs a second
                                        # soft-tissue body (Discussion); size chosen as an example (estimate)
    viscera: {mass_kg: 8.0, frequency_hz: 6.0, damping_ratio: 0.3}
lab:
  yaw_deg: 97.0                         # the subject faces lab +Y, 7 deg off (estimate; any is as real)
  origin_m: [1.2, 0.6, 0.0]
  plate: {kind: bertec, centre_ahead_m: 0.1}    # the seed's Bertec 4080 (Methods), C3D TYPE 2
markers:                                # the seed's six (Methods), right side; lateral offsets: estimates
  RMT2: {landmark: toe, body: foot, at: metatarsal_heads, offset_m: [0.0, 0.03], lateral_m: 0.06}
  RHEE: {landmark: heel, body: foot, at: heel, offset_m: [0.0, 0.03], lateral_m: 0.06}
  RLMAL: {landmark: ankle, body: shank, at: lower_end, lateral_m: 0.11, skin: {rider: shank_soft, fraction: 0.02}}
  RKNE: {landmark: knee, body: thigh, at: lower_end, lateral_m: 0.13, skin: {rider: thigh_soft, fraction: 0.2}}
  RGTR: {landmark: hip, body: thigh, at: upper_end, lateral_m: 0.17, skin: {rider: thigh_soft, fraction: 0.5}}
  RSHO: {landmark: shoulder, body: trunk, at: shoulder, lateral_m: 0.20, skin: {rider: trunk_soft, fraction: 0.3}}
landings:
  trials: 2
  name: drop
  format: c3d
  plate_type: 2
  flight_s: 0.25
  contact_s: 0.4
  standing_s: 1.5
  touchdown:
    angles_deg: {foot: -92.0, shank: -175.0, thigh: 165.0, trunk: -165.0}    # seed Table 2, impact
    angle_sd_deg: 0.2
    angular_velocities_deg_per_s: {foot: 10.0, shank: -15.0, thigh: -20.0, trunk: 25.0}
    angular_velocity_sd_deg_per_s: 2.0
    forward_m_per_s: 0.10
    forward_sd_m_per_s: 0.01
    speed_sd_fraction: 0.005
    first_contact: heel
static:
  trials: 1
  name: static
  duration_s: 2.0
  angles_deg: {foot: -90.0, shank: 180.0, thigh: 180.0, trunk: 180.0}
impact_tests:
  shank:
    trials: 6
    # stamping speed and tilt: estimates; the speed puts the mean peak near the seed's
    # 4615 +- 340 N (Results), the tilt (15 deg, knee ahead of the ankle) loads the tissue
    # across the bone as well as along it
    speed_m_per_s: 1.78
    speed_sd_fraction: 0.05
    tilt_deg: 15.0
    foot_angle_deg: -95.0
    before_s: 0.15
    duration_s: 0.7
    bone_marker_order: [LKNE, LMAL, MMAL]
    bone_markers:
      LKNE: {body: shank, at: upper_end, lateral_m: -0.05, skin: {rider: shank_soft, fraction: 0.02}}
      MKNE: {body: shank, at: upper_end, lateral_m: 0.05, skin: {rider: shank_soft, fraction: 0.02}}
      LMAL: {body: shank, at: lower_end, lateral_m: -0.035, skin: {rider: shank_soft, fraction: 0.02}}
      MMAL: {body: shank, at: lower_end, lateral_m: 0.035, skin: {rider: shank_soft, fraction: 0.02}}
    # array skin_fraction: the skin over a muscle belly follows the tissue's mass centre only in
    # part (estimate, set so the array magnitude is near Table 4's 1.8 cm; soft-tissue artefact
    # reviewed by Leardini et al. 2005, Gait Posture 21:212-225)
    array: {body: shank, rider: shank_soft, rows: 7, columns: 4, along_m: [-0.12, 0.06],
            lateral_m: [-0.03, 0.03], transverse_m: 0.05, skin_fraction: 0.77}
  thigh:
    trials: 6
    # the speed puts the mean peak near the seed's 6113 +- 502 N (Results)
    speed_m_per_s: 3.9
    speed_sd_fraction: 0.05
    tilt_deg: 15.0
    foot_angle_deg: -95.0
    before_s: 0.15
    duration_s: 0.7
    bone_marker_order: [GTR, LKNE, MKNE]
    bone_markers:
      GTR: {body: thigh, at: upper_end, lateral_m: -0.10, skin: {rider: thigh_soft, fraction: 0.02}}
      LKNE: {body: thigh, at: lower_end, lateral_m: -0.05, skin: {rider: thigh_soft, fraction: 0.02}}
      MKNE: {body: thigh, at: lower_end, lateral_m: 0.05, skin: {rider: thigh_soft, fraction: 0.02}}
    array: {body: thigh, rider: thigh_soft, rows: 7, columns: 4, along_m: [-0.12, 0.12],
            lateral_m: [-0.03, 0.03], transverse_m: -0.08, skin_fraction: 0.6}
