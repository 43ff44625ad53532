# Marker processing per trial (gap filling, residual-analysis low-pass) and landing kinematics
# (angles, touchdown velocities from the flight, first contact).


rule markers:
    input:
        table=OUT / "{subject}/trials/{trial}/markers_raw.csv",
        meta=OUT / "{subject}/trials/{trial}/markers_raw.json",
    output:
        table=OUT / "{subject}/trials/{trial}/markers.csv",
        # gap-filled, not low-passed: the touchdown velocities are fitted to the flight in it
        filled=OUT / "{subject}/trials/{trial}/markers_filled.csv",
        quality=OUT / "{subject}/trials/{trial}/markers_quality.json",
        residuals=OUT / "{subject}/trials/{trial}/markers_residuals.csv",   # the report plots them
    params:
        options=lambda w: options(w.subject)["markers"],
    log:
        OUT / "{subject}/logs/markers/{trial}.log",
    shell:
        "{PY} markers --table {input.table} --meta {input.meta}"
        " --max-gap-s {params.options[max_gap_s]}"
        " --cutoff-search-hz {params.options[cutoff_search_hz][0]} {params.options[cutoff_search_hz][1]}"
        " --out {output.table} --filled-out {output.filled} --quality {output.quality}"
        " --residuals {output.residuals}"
        " 2>&1 | tee {log}"


rule kinematics:
    input:
        subject=subject_yaml,
        markers=OUT / "{subject}/trials/{trial}/markers.csv",
        # Touchdown velocities come from the flight in the gap-filled but unfiltered markers:
        # a low-pass across the impact would smear its deceleration into them. The markers rule
        # writes this table beside markers.csv, so the gaps are filled once, as
        # markers_quality.json reports them, rather than again here from markers_raw.csv.
        filled=OUT / "{subject}/trials/{trial}/markers_filled.csv",
        meta=OUT / "{subject}/trials/{trial}/markers_raw.json",
        events=OUT / "{subject}/trials/{trial}/events.json",
        forces=OUT / "{subject}/trials/{trial}/forces.csv",   # the centre of pressure: first contact
    output:
        angles=OUT / "{subject}/trials/{trial}/angles.csv",
        landing=OUT / "{subject}/trials/{trial}/landing_kinematics.json",
    params:
        options=lambda w: options(w.subject)["kinematics"],
        gravity=lambda w: options(w.subject)["forces"]["gravity_m_per_s2"],
    log:
        OUT / "{subject}/logs/kinematics/{trial}.log",
    shell:
        "{PY} kinematics --subject {input.subject} --markers {input.markers}"
        " --filled-markers {input.filled} --meta {input.meta}"
        " --events {input.events} --forces {input.forces}"
        " --after-touchdown-s {params.options[after_touchdown_s]}"
        " --flight-window-s {params.options[flight_window_s]}"
        " --flight-angle-window-s {params.options[flight_angle_window_s]}"
        " --first-contact-window-s {params.options[first_contact_window_s]}"
        " --gravity-m-per-s2 {params.gravity}"
        " --angles {output.angles} --landing {output.landing}"
        " 2>&1 | tee {log}"
