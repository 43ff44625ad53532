"""Per-subject landing summary: one row per landing trial, and the landing figure."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline import forces as plate_forces
from pipeline import plausibility
from pipeline.errors import InputError, warn
from pipeline.adapters import files
from pipeline.adapters import forces as forces_adapter
from pipeline.landing_plot import landing_figure


ANGLE_ORDER = ("foot", "shank", "thigh", "trunk", "ankle", "knee", "hip")


def _contact(event):
    return plate_forces.ContactEvents(event["touchdown_index"], event["touchdown_s"], event["liftoff_index"],
                                      event["liftoff_s"] if event["liftoff_s"] is not None else float("nan"),
                                      event["contact_threshold_n"])


def _grf_in_body_weights(frame, event, *, mass_kg, gravity, forward_lab):
    """The trial's summed-plate force in N and BW, time from touchdown (pipeline.forces.force_table)."""
    plate = plate_forces.ForcePlate(
        name="sum", force_n=frame[["fx_n", "fy_n", "fz_n"]].to_numpy(), moment_nm=np.zeros((len(frame), 3)),
        cop_m=frame[["cop_x_m", "cop_y_m", "cop_z_m"]].to_numpy(), free_moment_nm=frame["free_moment_nm"].to_numpy())
    grf = plate_forces.force_table(plate, time_s=frame["time_s"].to_numpy(), vertical_axis=event["vertical_axis"],
                                   touchdown_s=event["touchdown_s"], body_mass_kg=mass_kg, forward=forward_lab,
                                   gravity_m_per_s2=gravity)
    plates = {f"{forces_adapter.PLATE_COLUMN_PREFIX}{name}{forces_adapter.PLATE_COLUMN_SUFFIX}": values
              for name, values in forces_adapter.plate_series(frame).items()}
    return grf.rename(columns={"time_s": "time_from_touchdown_s"}).assign(**plates)


def landing_summary(*, trials, body_mass, forces, events, landing, table, grf, figure):
    mass = files.read_json(body_mass)
    mass_kg, gravity = mass["body_mass_kg"], mass["gravity_m_per_s2"]
    kinematics = {Path(p).parent.name: p for p in landing}
    rows, grf_by_trial, angles_by_trial = [], {}, {}
    for trial, force_path, event_path in zip(trials, forces, events):
        frame, event = files.read_csv(force_path), files.read_json(event_path)
        summary = plate_forces.landing_summary(frame["vertical_n"].to_numpy(), time_s=frame["time_s"].to_numpy(),
                                               contact=_contact(event), body_mass_kg=mass_kg,
                                               gravity_m_per_s2=gravity)
        field = f"peak vertical force of {trial} with the {mass_kg:.1f} kg body mass ({mass['source']})"
        try:
            unusual = plausibility.check_landing_peak(summary["peak_vertical_bw"], field=field)
        except InputError as error:
            raise error.with_file(event["source"]) from None
        if unusual:
            warn(event["source"], field, unusual)
        row = {"trial": trial, "touchdown_s": summary["touchdown_s"], "liftoff_s": summary["liftoff_s"],
               "peak_vertical_n": summary["peak_vertical_n"], "peak_vertical_bw": summary["peak_vertical_bw"],
               "time_to_peak_ms": 1e3 * summary["time_to_peak_s"],
               "loading_rate_bw_per_s": summary["loading_rate_bw_per_s"], "body_mass_kg": mass_kg,
               "body_mass_source": mass["source"],
               # False: the force rate cannot resolve the impact, so its peak, timing and loading rate
               # above are unreliable (events.json rate_check says by how much)
               "impact_resolved": bool(event.get("rate_check", {}).get("resolves_impact", True)),
               "warnings": unusual or "",
               # the feet on plates of their own (events.json plate_landings; absent before it existed)
               **plate_forces.plate_asymmetry(event.get("plate_landings", []))}
        result = files.read_json(kinematics[trial]) if trial in kinematics else None
        # horizontal force signed along the subject's forward direction when the kinematics found it
        forward = result["sagittal_frame"]["forward_lab"] if result else None
        grf_by_trial[trial] = _grf_in_body_weights(frame, event, mass_kg=mass_kg, gravity=gravity,
                                                   forward_lab=forward)
        if result:
            for when, key in (("touchdown", "angles_touchdown_deg"), ("40ms", "angles_after_deg")):
                for name in ANGLE_ORDER:
                    row[f"angle_{name}_{when}_deg"] = result[key][name]
            for name in ANGLE_ORDER:
                row[f"angular_velocity_{name}_touchdown_deg_per_s"] = result["angular_velocity_touchdown_deg_per_s"][name]
            row["com_velocity_x_touchdown_m_per_s"], row["com_velocity_y_touchdown_m_per_s"] = \
                result["com_velocity_touchdown_m_per_s"]
            angles_by_trial[trial] = files.read_csv(Path(kinematics[trial]).with_name("angles.csv"))
        rows.append(row)
    files.write_csv(table, pd.DataFrame(rows))
    columns = list(dict.fromkeys(c for g in grf_by_trial.values() for c in g.columns))   # plates may differ by trial
    files.write_csv(grf, pd.concat([g.assign(trial=t) for t, g in grf_by_trial.items()], ignore_index=True)
                    [["trial", *columns]])
    subject = Path(table).parent.name
    files.write_figure(figure, landing_figure(grf_by_trial, angles_by_trial,
                                              title=f"{subject}: landings (body mass {mass_kg:.1f} kg, {mass['source']})"))
