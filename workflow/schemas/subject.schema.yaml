$schema: "https://json-schema.org/draft/2020-12/schema"
title: raw/<subject>/subject.yaml
description: >
  One subject's raw-data contract (docs/data.md). Units are in the key names.
  Unknown keys are errors so that a typo never passes silently.
type: object
additionalProperties: false
required: [subject, trials]
definitions:
  file_name:
    description: A file inside this subject's raw folder (no absolute paths, no "..").
    type: string
    pattern: "^(?!.*\\.\\.)[A-Za-z0-9_][A-Za-z0-9_./ -]*$"
  label_or_labels:
    description: One marker label, or several whose mean is the landmark.
    oneOf:
      - {type: string, minLength: 1}
      - {type: array, items: {type: string, minLength: 1}, minItems: 1}
  positive: {type: number, exclusiveMinimum: 0}
  inertia_row:
    description: One body of the seed's Table 1 layout (both legs lumped, as in the 2-D model).
    type: object
    additionalProperties: false
    required: [mass_kg, moment_of_inertia_kg_m2, length_cm, com_above_midpoint_cm]
    properties:
      mass_kg: {$ref: "#/definitions/positive"}
      moment_of_inertia_kg_m2:
        description: About the body's own COM, axis normal to the sagittal plane.
        $ref: "#/definitions/positive"
      length_cm: {$ref: "#/definitions/positive"}
      com_above_midpoint_cm:
        description: COM offset from the segment midpoint toward its upper end (docs/model-parameters.md).
        type: number
  bone_and_soft_tissue:
    type: object
    additionalProperties: false
    required: [bone, soft_tissue]
    properties:
      bone: {$ref: "#/definitions/inertia_row"}
      soft_tissue: {$ref: "#/definitions/inertia_row"}
properties:
  subject:
    description: Subject identifier; must equal the folder name under raw/.
    type: string
    pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"
  description: {type: string}
  source: {type: string, description: Where the data came from and its licence.}
  anthropometry:
    type: object
    additionalProperties: false
    properties:
      body_mass_kg:
        description: Measured body mass. If absent, the pipeline estimates it from the force plate.
        type: number
        exclusiveMinimum: 0
      height_m: {$ref: "#/definitions/positive"}
      sex: {enum: [male, female]}
      age_years: {$ref: "#/definitions/positive"}
      body_fat_fraction: {type: number, minimum: 0, maximum: 0.6}
      segment_lengths_m:
        description: Sagittal segment lengths between the landmarks of docs/model-parameters.md.
        type: object
        additionalProperties: false
        properties:
          foot: {$ref: "#/definitions/positive"}
          shank: {$ref: "#/definitions/positive"}
          thigh: {$ref: "#/definitions/positive"}
          trunk: {$ref: "#/definitions/positive"}
      circumferences_m:
        type: object
        additionalProperties: false
        properties:
          shank: {$ref: "#/definitions/positive"}
          thigh: {$ref: "#/definitions/positive"}
          trunk: {$ref: "#/definitions/positive"}
  segment_inertia:
    description: >
      Measured or published segment inertia (DXA, MRI, a paper) in the seed's Table 1
      layout; these rows replace the inertia stage's estimate (docs/inertia.md).
    type: object
    additionalProperties: false
    required: [source, segments]
    properties:
      source: {type: string, minLength: 1, description: Where the values come from.}
      segments:
        type: object
        additionalProperties: false
        minProperties: 1
        properties:
          foot:
            type: object
            additionalProperties: false
            required: [whole]
            properties:
              whole: {$ref: "#/definitions/inertia_row"}
          shank: {$ref: "#/definitions/bone_and_soft_tissue"}
          thigh: {$ref: "#/definitions/bone_and_soft_tissue"}
          trunk: {$ref: "#/definitions/bone_and_soft_tissue"}
  drop_height_m: {$ref: "#/definitions/positive"}
  lab:
    type: object
    additionalProperties: false
    properties:
      vertical_axis:
        description: Lab axis pointing up; default from the file format, else detected.
        enum: [x, y, z]
      forward_axis:
        description: Lab axis and sign the subject faces (e.g. "+x", "-y"); default detected from the foot.
        type: string
        pattern: "^[+-][xyz]$"
      point_units:
        description: Declared marker units; a file in other units is an error.
        enum: [mm, m]
  landmarks:
    description: Model landmarks from marker labels (a list means the mean, e.g. both legs lumped).
    type: object
    additionalProperties: false
    properties:
      toe: {$ref: "#/definitions/label_or_labels"}
      heel: {$ref: "#/definitions/label_or_labels"}
      ankle: {$ref: "#/definitions/label_or_labels"}
      knee: {$ref: "#/definitions/label_or_labels"}
      hip: {$ref: "#/definitions/label_or_labels"}
      shoulder: {$ref: "#/definitions/label_or_labels"}
  options:
    description: >
      Stage options for this subject only, overriding config/config.yaml: the same sections and keys
      (workflow/schemas/config.schema.yaml documents each, with its unit and default), checked
      against that schema when the workflow is parsed.
    type: object
  trials:
    type: object
    propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [role]
      properties:
        role: {enum: [landing, shank_test, thigh_test, static]}
        markers: {$ref: "#/definitions/file_name"}
        forces:
          oneOf:
            - {$ref: "#/definitions/file_name"}
            - {type: array, items: {$ref: "#/definitions/file_name"}, minItems: 1}
        video: {$ref: "#/definitions/file_name"}
        marker_rate_hz: {$ref: "#/definitions/positive"}
        force_rate_hz: {$ref: "#/definitions/positive"}
        plates:
          description: >-
            Names of the plates to use (default all); or, for a .mot/.sto, a mapping of plate name
            to its columns as OpenSim identifiers (a column name without its x/y/z): force
            (required), point and torque (optional), body (optional, the body the load acts on).
          oneOf:
            - {type: array, items: {type: string}}
            - type: object
              minProperties: 1
              propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
              additionalProperties:
                type: object
                additionalProperties: false
                required: [force]
                properties:
                  force: {type: string, minLength: 1}
                  point: {type: string, minLength: 1}
                  torque: {type: string, minLength: 1}
                  body: {type: string, minLength: 1}
        bone_markers:
          description: Anatomical markers defining the bone frame (soft-tissue tests).
          type: array
          items: {type: string}
        array_markers:
          description: The soft-tissue marker array (soft-tissue tests); default all other markers.
          type: array
          items: {type: string}
        marker_spacing_m:
          description: Known spacing of two array markers for video calibration.
          type: object
          additionalProperties: false
          required: [markers, distance_m]
          properties:
            markers: {type: array, items: {type: integer, minimum: 0}, minItems: 2, maxItems: 2}
            distance_m: {$ref: "#/definitions/positive"}
      anyOf:
        - required: [markers]
        - required: [forces]
        - required: [video]
