# Answer key of a synthetic subject: its truth. Only tests and benchmarks read it.
subject: S01
seed: 20060119
body_mass_kg: 85.0
extensions:
  viscera: {mass_kg: 8.0, frequency_hz: 6.0, damping_ratio: 0.3}
truth:
  name: pain-challis-2006
  gravity_m_per_s2: 9.81
  body_mass_kg: 85.0
  bodies:
    trunk:
      mass_kg: 6.005
      moment_of_inertia_kg_m2: 0.43294
      length_m: 0.863
      com_above_midpoint_m: 0.1
      segment: trunk
      points:
        vertex: [-0.3315, 0.0]
        shoulder: [0.002481, 0.0]
    thigh:
      mass_kg: 4.1648
      moment_of_inertia_kg_m2: 0.055207
      length_m: 0.425
      com_above_midpoint_m: 0.0285
      segment: thigh
      parent: trunk
      joint: hip
      joint_in_body_m: null
      points: {}
    shank:
      mass_kg: 2.5957
      moment_of_inertia_kg_m2: 0.036805
      length_m: 0.41
      com_above_midpoint_m: 0.0275
      segment: shank
      parent: thigh
      joint: knee
      joint_in_body_m: null
      points: {}
    foot:
      mass_kg: 2.1308
      moment_of_inertia_kg_m2: 0.0033124
      length_m: 0.265
      com_above_midpoint_m: 0.006
      segment: foot
      parent: shank
      joint: ankle
      joint_in_body_m: [0.0885, 0.068]
      points:
        heel: [0.1385, 0.0]
        metatarsal_heads: [-0.055, 0.0]
        toe: [-0.1265, 0.0]
    shank_soft:
      mass_kg: 5.3851
      moment_of_inertia_kg_m2: 0.012785
      length_m: 0.41
      rides_on: shank
      rest_in_bone_m: [0.0, 0.0]
      points: {}
    thigh_soft:
      mass_kg: 12.998
      moment_of_inertia_kg_m2: 0.23245
      length_m: 0.425
      rides_on: thigh
      rest_in_bone_m: [0.0, 0.0]
      points: {}
    trunk_soft:
      mass_kg: 43.7206
      moment_of_inertia_kg_m2: 1.178980097407996
      length_m: 0.863
      rides_on: trunk
      rest_in_bone_m: [-0.06567155985965427, 0.00789559155180853]
      points: {}
    viscera:
      mass_kg: 8.0
      moment_of_inertia_kg_m2: 0.10570754673333334
      length_m: 0.3452
      rides_on: trunk
      rest_in_bone_m: [0.3589, -0.04315]
      points: {}
  variants:
    wobbling: []
    rigid: [shank, thigh, trunk]
    rigid_legs: [shank, thigh]
  initial:
    angles_deg: {trunk: -165.0, thigh: 165.0, shank: -175.0, foot: -92.0}
    angular_velocities_deg_per_s: {trunk: 0.0, thigh: 0.0, shank: 0.0, foot: 0.0}
    first_contact: heel
    drop_height_m: 0.43
  components:
    ankle_torque: {type: torque_generator, joint: ankle, stiffness_n_m_per_deg: 70.0,
      damping_n_m_s_per_deg: 0.5, initial_torque_n_m: 260.3, reference_angle_deg: null,
      onset_s: 0.0, activation_ramp_s: 0.0, activation_at_touchdown: 1.0, reflex_gain_n_m_s_per_rad: 0.0,
      reflex_delay_s: 0.03}
    knee_torque: {type: torque_generator, joint: knee, stiffness_n_m_per_deg: 10.0,
      damping_n_m_s_per_deg: 0.35, initial_torque_n_m: 0.0, reference_angle_deg: null,
      onset_s: 0.0, activation_ramp_s: 0.0, activation_at_touchdown: 1.0, reflex_gain_n_m_s_per_rad: 0.0,
      reflex_delay_s: 0.03}
    hip_torque: {type: torque_generator, joint: hip, stiffness_n_m_per_deg: 15.0,
      damping_n_m_s_per_deg: 0.3, initial_torque_n_m: 0.0, reference_angle_deg: null,
      onset_s: 0.0, activation_ramp_s: 0.0, activation_at_touchdown: 1.0, reflex_gain_n_m_s_per_rad: 0.0,
      reflex_delay_s: 0.03}
    shank_coupling:
      type: soft_tissue_coupling
      body: shank_soft
      attachments_along_m: [-0.087, 0.087]
      axial: {k1_n_per_m: 20830.0, k3_n_per_m3: 0.0, c_n_s_per_m: 37.9}
      transverse: {k1_n_per_m: 83340.0, k3_n_per_m3: 0.0, c_n_s_per_m: 75.8}
    thigh_coupling:
      type: soft_tissue_coupling
      body: thigh_soft
      attachments_along_m: null
      axial: {k1_n_per_m: 31040.0, k3_n_per_m3: 0.0, c_n_s_per_m: 71.9}
      transverse: {k1_n_per_m: 83130.0, k3_n_per_m3: 0.0, c_n_s_per_m: 117.6}
    trunk_coupling:
      type: soft_tissue_coupling
      body: trunk_soft
      attachments_along_m: null
      axial: {k1_n_per_m: 26000.0, k3_n_per_m3: 0.0, c_n_s_per_m: 420.0}
      transverse: {k1_n_per_m: 26000.0, k3_n_per_m3: 0.0, c_n_s_per_m: 420.0}
    heel:
      type: contact
      body: foot
      point: heel
      normal: {a: 20000000000.0, b: 3.0, c: 200000.0, d: 1.0}
      friction: {mu: 0.8, stiffness_n_per_m: 200000.0, damping_n_s_per_m: 1000.0}
      pad_thickness_m: 0.018
      bottoming: {stiffness: 0.0, exponent: 2.0, onset_m: 0.0}
      hysteresis: {fraction: 0.0, rate_scale_m_per_s: 0.05}
      gap_m: 0.0
      force_share: 1.0
    metatarsal_heads:
      type: contact
      body: foot
      point: metatarsal_heads
      normal: {a: 9230000000.0, b: 3.0, c: 200000.0, d: 1.0}
      friction: {mu: 0.8, stiffness_n_per_m: 200000.0, damping_n_s_per_m: 1000.0}
      pad_thickness_m: 0.015
      bottoming: {stiffness: 0.0, exponent: 2.0, onset_m: 0.0}
      hysteresis: {fraction: 0.0, rate_scale_m_per_s: 0.05}
      gap_m: 0.0
      force_share: 1.0
    viscera_coupling:
      type: soft_tissue_coupling
      body: viscera
      attachments_along_m: [-0.0863, 0.0863]
      axial: {k1_n_per_m: 5684.89213502747, k3_n_per_m3: 0.0, c_n_s_per_m: 90.47786842338604}
      transverse: {k1_n_per_m: 5684.89213502747, k3_n_per_m3: 0.0, c_n_s_per_m: 90.47786842338604}
trials:
  drop01:
    role: landing
    file: drop01.c3d
    touchdown_s: 0.25283333333333335
    touchdown:
      angles_deg: {foot: -92.04729229884808, shank: -175.3, thigh: 165.00428052442413,
        trunk: -164.8038390234629}
      angular_velocities_deg_per_s: {foot: 8.854044223099436, shank: -17.12284405801684,
        thigh: -19.948506093191163, trunk: 24.684064401321965}
      com_velocity_m_per_s: [0.09499215768098351, -2.9090524091296777]
      first_contact: heel
    peak_grf_n: 13809.733891727818
    peak_grf_bw: 16.561412594264937
    peak_grf_recorded_n: 13749.617650753296
    time_of_peak_s: 0.004333333333333333
    com_velocity_touchdown_m_per_s: [0.09499215768098349, -2.9090524091296768]
    landmark_velocity_touchdown_m_per_s:
      toe: [0.1676235378077484, -2.8689010807350646]
      heel: [0.16655511526490144, -2.8390181893333533]
      ankle: [0.17269966823882377, -2.8465300472841903]
      knee: [0.05058330671725564, -2.8364887239180625]
      hip: [-0.0923491418318989, -2.8747736909693344]
      shoulder: [0.12759381928217906, -2.934510806985813]
    bone_angles_deg:
      touchdown: {trunk: -164.8038390234629, thigh: 165.00428052442413, shank: -175.3,
        foot: -92.04729229884808}
      after: {trunk: -158.35590760744893, thigh: 154.50250791126388, shank: -172.82439127737393,
        foot: -89.29657388812223}
    marker_angles_deg:
      touchdown: {foot: -92.04729229884808, shank: -175.3, thigh: 165.00428052442413,
        trunk: -164.8038390234629}
      after: {foot: -89.29657388812223, shank: -172.4637325365132, thigh: 154.57873299739288,
        trunk: -158.95761940517488}
  drop02:
    role: landing
    file: drop02.c3d
    touchdown_s: 0.2504166666666667
    touchdown:
      angles_deg: {foot: -92.19864092158838, shank: -175.0172949397322, thigh: 165.3,
        trunk: -165.268634654609}
      angular_velocities_deg_per_s: {foot: 9.94013088350766, shank: -13.49110576641832,
        thigh: -22.03123215457325, trunk: 23.281778094968278}
      com_velocity_m_per_s: [0.11105532802967617, -2.9130438822351765]
      first_contact: heel
    peak_grf_n: 13759.390019866849
    peak_grf_bw: 16.501037380664208
    peak_grf_recorded_n: 13559.255459414511
    time_of_peak_s: 0.004416666666666667
    com_velocity_touchdown_m_per_s: [0.11105532802967616, -2.9130438822351765]
    landmark_velocity_touchdown_m_per_s:
      toe: [0.17915685005132076, -2.875001022171614]
      heel: [0.1778687271932547, -2.841455814446947]
      ankle: [0.18478926484880032, -2.849870862083659]
      knee: [0.08861384849101483, -2.8414849050295565]
      hip: [-0.06945766776933482, -2.8829514841692827]
      shoulder: [0.1384406547191852, -2.9376104847083084]
    bone_angles_deg:
      touchdown: {trunk: -165.268634654609, thigh: 165.3, shank: -175.0172949397322,
        foot: -92.19864092158838}
      after: {trunk: -159.0266079888772, thigh: 154.74751116418372, shank: -172.20814037063792,
        foot: -89.26844017678516}
    marker_angles_deg:
      touchdown: {foot: -92.19864092158838, shank: -175.0172949397322, thigh: 165.3,
        trunk: -165.268634654609}
      after: {foot: -89.26844017678516, shank: -171.84251593707592, thigh: 154.82778496331437,
        trunk: -159.62497939587897}
  static01: {role: static, body_weight_n: 833.85}
  shank01: {role: shank_test, touchdown_s: 0.15175, speed_m_per_s: 1.706046936851402,
    peak_grf_n: 4509.271952780744, peak_grf_recorded_n: 4507.79933890218}
  shank02: {role: shank_test, touchdown_s: 0.15083333333333335, speed_m_per_s: 1.7198400213484495,
    peak_grf_n: 4557.946168511819, peak_grf_recorded_n: 4549.052691058772}
  shank03: {role: shank_test, touchdown_s: 0.15025, speed_m_per_s: 1.9135, peak_grf_n: 5259.806013470465,
    peak_grf_recorded_n: 5232.660032672386}
  shank04: {role: shank_test, touchdown_s: 0.1535, speed_m_per_s: 1.780122365082303,
    peak_grf_n: 4773.094310066341, peak_grf_recorded_n: 4769.037280796529}
  shank05: {role: shank_test, touchdown_s: 0.1505, speed_m_per_s: 1.848532282701524,
    peak_grf_n: 5021.412057157819, peak_grf_recorded_n: 5013.270505708123}
  shank06: {role: shank_test, touchdown_s: 0.15258333333333332, speed_m_per_s: 1.7978664878158848,
    peak_grf_n: 4837.480964657499, peak_grf_recorded_n: 4818.765427113689}
  thigh01: {role: thigh_test, touchdown_s: 0.152, speed_m_per_s: 4.1925, peak_grf_n: 6784.575613086593,
    peak_grf_recorded_n: 6550.284612343046}
  thigh02: {role: thigh_test, touchdown_s: 0.15175, speed_m_per_s: 3.6761182026935852,
    peak_grf_n: 5714.676961751778, peak_grf_recorded_n: 5526.462971834067}
  thigh03: {role: thigh_test, touchdown_s: 0.15283333333333332, speed_m_per_s: 4.075810270166897,
    peak_grf_n: 6540.12684036328, peak_grf_recorded_n: 6365.2522754013535}
  thigh04: {role: thigh_test, touchdown_s: 0.15383333333333332, speed_m_per_s: 4.072666581613638,
    peak_grf_n: 6533.542577292866, peak_grf_recorded_n: 6477.656184871663}
  thigh05: {role: thigh_test, touchdown_s: 0.15041666666666667, speed_m_per_s: 3.989131888582044,
    peak_grf_n: 6357.290857342568, peak_grf_recorded_n: 6280.4187132010775}
  thigh06: {role: thigh_test, touchdown_s: 0.15066666666666667, speed_m_per_s: 4.115219066922118,
    peak_grf_n: 6622.358164254088, peak_grf_recorded_n: 6612.865475992552}
softtissue:
  shank:
    magnitude_m: 0.018526539138815846
    magnitude_sd_m: 0.0008089698635585458
    per_trial_m: [0.017499231551380546, 0.01784402220254952, 0.019717767087934237,
      0.018489737127474083, 0.01910118854864463, 0.018507288314912062]
    peak_frequencies_hz: [10.0, 14.5, 21.5]
    spectrum_window_s: [0.0, 0.5]
  thigh:
    magnitude_m: 0.03200437508127086
    magnitude_sd_m: 0.0014379256793792337
    per_trial_m: [0.033332017536747374, 0.029256672034189492, 0.03224585450844358,
      0.03245627680217634, 0.03186817211885189, 0.032867257487216486]
    peak_frequencies_hz: [12.5, 21.0]
    spectrum_window_s: [0.0, 0.5]
note: the truth of this synthetic subject; only tests and benchmarks read it
