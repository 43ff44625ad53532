$schema: "https://json-schema.org/draft/2020-12/schema"
title: config/config.yaml
description: Subjects to build and stage options. Units are in the key names; unknown keys are errors.
type: object
additionalProperties: false
required: [subjects]
properties:
  subjects:
    description: Folder names under raw_dir, each holding a subject.yaml.
    type: array
    items: {type: string, pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
    minItems: 1
  raw_dir: {type: string, default: raw}
  processed_dir: {type: string, default: processed}
  reports_dir: {type: string, default: reports}
  forces:
    type: object
    additionalProperties: false
    default: {}
    properties:
      contact_threshold_n: {type: number, exclusiveMinimum: 0, default: 20.0,
                            description: "touchdown = first sample above this vertical force after a flight phase (an estimate: plate noise plus margin)"}
      cop_threshold_n: {type: number, exclusiveMinimum: 0, default: 20.0,
                        description: "centre of pressure undefined below this vertical force; readers and the forces stage both use it (estimate, OpenSim forum topic 14766)"}
      min_flight_s: {type: number, minimum: 0, default: 0.05, description: shortest unloaded stretch counted as flight}
      body_mass_tolerance_fraction: {type: number, exclusiveMinimum: 0, default: 0.05,
                                     description: force-plate vs subject.yaml mass (and trial vs trial) disagreement warned and flagged above this}
      gravity_m_per_s2: {type: number, exclusiveMinimum: 0, default: 9.81, description: gravitational acceleration}
  markers:
    type: object
    additionalProperties: false
    default: {}
    properties:
      max_gap_s: {type: number, minimum: 0, default: 0.05, description: longer marker gaps are reported, never filled}
      cutoff_search_hz:
        description: Lowest and highest cutoff tried by the residual analysis.
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [2.0, 30.0]
  kinematics:
    type: object
    additionalProperties: false
    default: {}
    properties:
      after_touchdown_s: {type: number, exclusiveMinimum: 0, default: 0.040, description: "second instant reported (seed Table 2: +40 ms)"}
      flight_window_s:
        description: Flight before touchdown fitted for the touchdown velocities of positions (pipeline/touchdown.py).
        type: number
        exclusiveMinimum: 0
        default: 0.060
      flight_angle_window_s:
        description: Flight before touchdown fitted for the angular velocities at touchdown (quadratic).
        type: number
        exclusiveMinimum: 0
        default: 0.100
      first_contact_window_s:
        description: Contact after touchdown whose centre of pressure decides the first contact.
        type: number
        exclusiveMinimum: 0
        default: 0.010
  softtissue:
    type: object
    additionalProperties: false
    default: {}
    properties:
      window_s:
        description: Passive impact phase after impact used for the magnitude (seed, after Nigg 1986, first 50 ms).
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.0, 0.05]
      spectrum_window_s:
        description: "Spectrum window after impact: 0.5 s gives 2 Hz bins, enough to part the thigh's 14 and 18 Hz if the tissue rings this long (docs/softtissue.md)."
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.0, 0.5]
      peak_prominence_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.03,
                                 description: "spectral peaks less prominent than this fraction of the largest are
                                   ignored (3 %: Hann leakage, docs/softtissue.md); peaks must also stand above
                                   the noise floor"}
  simulate:
    type: object
    additionalProperties: false
    default: {}
    properties:
      variants:
        description: Variants of the subject's model to simulate for each landing.
        type: array
        items: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
        minItems: 1
        default: [wobbling, rigid, rigid_legs]
      duration_s: {type: number, exclusiveMinimum: 0, default: 0.100, description: "simulated time after touchdown (the seed simulated the first 100 ms)"}
      output_rate_hz: {type: number, exclusiveMinimum: 0, default: 1200.0, description: "simulation table rate (the seed's force-plate rate)"}
  fit:
    description: The fit stage (docs/fit.md); defaults argued there and in pipeline/fit/staged.py.
    type: object
    additionalProperties: false
    default: {}
    properties:
      fit_trial:
        description: "Per subject, the landing trial fitted (the others validate); a subject not listed fits its first landing trial."
        type: object
        additionalProperties: {type: string}
        default: {}
      grf_windows:
        description: "Vertical GRF targets after touchdown: [start_s, end_s, weight] each; the passive impact phase (0-50 ms, Nigg 1986) weighted twice."
        type: array
        items: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
        minItems: 1
        default: [[0.0, 0.05, 2.0], [0.05, 0.1, 1.0]]
      grf_unit_fraction:
        description: "GRF error (fraction of the recorded peak, as a window RMS) that costs as much as one angle tolerance or one prior sd."
        type: number
        exclusiveMinimum: 0
        default: 0.01
      angle_tolerance_deg: {type: number, exclusiveMinimum: 0, default: 1.0,
                            description: "bone and soft-tissue angles at 40 ms against the measured (seed Table 2 criterion)"}
      angle_track_landings: {type: string, enum: [forefoot, always, never], default: forefoot,
                             description: "which landings also fit the bone angles' trajectories over the GRF span: forefoot (those not heel-first: the GRF alone does not say when the heel comes down), always or never"}
      own_pad_landings: {type: string, enum: [forefoot, always, never], default: never,
                         description: "which landings fit the metatarsal pad's a and c on their own, not tied to the heel pad's: never (the seed's one law for both pads), forefoot (those not heel-first), always. The diagnosis thresholds are calibrated with the default (docs/fit.md)"}
      activation_landings: {type: string, enum: [forefoot, always, never], default: never,
                            description: "which landings fit the torque generators' activation (a pre-activated fraction at touchdown and the time to full strength, one pair for every joint): never (the seed's torques at full strength from touchdown), forefoot (those not heel-first: active landings), always. The diagnosis thresholds are calibrated with the default (docs/fit.md)"}
      angle_track_tolerance_deg: {type: number, exclusiveMinimum: 0, default: 1.0,
                                  description: "a bone segment's trajectory RMS error [deg] that costs as much as one angle missed by its tolerance at 40 ms (the seed's 1 deg criterion, held along the trajectory)"}
      torque_bound_factor: {type: number, exclusiveMinimum: 1, default: 10.0,
                            description: "joint stiffness and damping fitted within start / f .. start x f"}
      coupling_bound_factor: {type: number, exclusiveMinimum: 1, default: 10.0,
                              description: "coupling stiffness and damping within one order of magnitude of the start (seed)"}
      pad_bound_factor: {type: number, exclusiveMinimum: 1, default: 3.0,
                         description: "heel-pad a and c within start / f .. start x f (no published range for the seed's law)"}
      max_rounds: {type: integer, minimum: 1, default: 3, description: "torque and coupling stages alternated at most this often"}
      max_evaluations: {type: integer, minimum: 2, default: 40, description: "residual evaluations per stage (least_squares max_nfev)"}
      bootstrap_replicates: {type: integer, minimum: 10, default: 1000}
      random_seed: {type: integer, minimum: 0, default: 20060119, description: "bootstrap and Morris sampling"}
      morris_trajectories: {type: integer, minimum: 2, default: 10}
  diagnosis:
    description: "The diagnosis of missing physics (docs/diagnosis.md). Its thresholds are not settings: they are calibrated on null subjects and live, with their provenance, in pipeline/diagnosis/calibration.yaml (python -m benchmarks.diagnosis.calibrate regenerates them)."
    type: object
    additionalProperties: false
    default: {}
    properties:
      span_s: {type: number, exclusiveMinimum: 0, default: 0.200,
               description: "analysed span after touchdown [s]: the base is refitted over it and candidates are scored on it (0.2 s: a 5-6 Hz visceral mass shows mostly after 100 ms)"}
