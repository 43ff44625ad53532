"""The result table of a simulation and its summary. The column names are the
project's one vocabulary for recorded and simulated quantities (docs/glossary.md):
a recorded angles.csv and this table share the time, angle and landmark columns.

Columns (all SI), in order:
  time_from_touchdown_s; grf_x_n (+forward), grf_y_n, cop_x_m (NaN without
  vertical force): the GRF as recorded, i.e. the outputs of the component that
  declares ``measured_ground_force`` (a force plate observer), else the contact
  sum; grf_contact_x_n, grf_contact_y_n: the sums over every component that
  declares a ground force (the true force on the body), in every table;
  every component output (contact_<label>_fx_n / _fy_n / _x_m / _penetration_m,
  torque_<joint>_n_m), and torque_<joint>_n_m = 0 for a joint without a generator;
  angle_<body>_rad for every body (skeleton and riders);
  joint_angle_<joint>_rad (distal - proximal body angle);
  jrf_<joint>_x_n / _y_n (force of the proximal body on the distal one, lab frame);
  wobble_<rider>_axial_m / _transverse_m (rider COM minus its rest position, in
  the bone frame), wobble_<rider>_angle_rad (rider - bone angle);
  com_<body>_x_m / _y_m for every body;
  com_body_x_m / _y_m, com_body_vx_m_per_s / _vy_m_per_s (whole body);
  <name>_x_m / _y_m for every joint centre and every named body point;
  energy_kinetic_j, energy_potential_j, energy_elastic_j, energy_dissipated_j.

Every variant has the same columns: a welded body reports its own pose on the
composite (composite pose plus its offset from the composite COM), so a welded
rider sits at its rest position and its wobble columns are zero.

Angle columns (angle_*) are continuous in time (not wrapped; they start at the
touchdown values); joint and wobble angles are wrapped to (-pi, pi]. Positions
are in the model frame: x forward, y up, origin at the first-contact point at
touchdown.

Energies: kinetic; potential (gravity); elastic (coupling springs
1/2 k1 d^2 + 1/4 k3 d^4, pad a x^(b+1)/(b+1) plus its bottoming term, joint
springs 1/2 k (theta - theta_ref)^2); dissipated = minus the cumulative work
of everything else (dampers, the pad clamp and hysteresis, friction, the
torque generators' tau0 and the torque missing before onset or while it
ramps up). A force-plate observer stores and dissipates nothing. The four sum to a constant; "dissipated" can decrease
while an active torque tau0 does positive work.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd


def _wrap(angle: np.ndarray) -> np.ndarray:
    return np.angle(np.exp(1j * angle))


def frame_point(com, angle, along, transverse) -> np.ndarray:
    """Lab position of a body-frame point given COM (n, 2) and angle (n,) [m] (n, 2)."""
    s, c = np.sin(angle), np.cos(angle)
    return np.column_stack([com[:, 0] + along * s + transverse * c,
                            com[:, 1] + along * c - transverse * s])


def ground_force_sums(result) -> tuple:
    """GRF x, y [N] as recorded (a force-plate observer's, else the contact sum), its moment
    about the origin (sum of fy * x) [N m], and the contact sum x, y [N], at every output
    sample. The fit stage reads these without building the whole table."""
    names = result.packed.output_names
    outputs = result.component_outputs
    components = result.packed.components
    shares = [c.ground_force for c in components if c.ground_force is not None]
    zero = np.zeros(len(result.time_from_touchdown_s))

    def output(name):
        return outputs[:, names.index(name)]

    grf_x = sum((output(fx) for fx, _, _ in shares), zero)
    grf_y = sum((output(fy) for _, fy, _ in shares), zero)
    moment = sum((output(fy) * output(x) for _, fy, x in shares), zero)
    contact_x, contact_y = grf_x, grf_y
    plate = next((c.measured_ground_force for c in components if c.measured_ground_force), None)
    if plate is not None:
        grf_x, grf_y, moment = (output(name) for name in plate)
    return grf_x, grf_y, moment, contact_x, contact_y


def build_table(result) -> pd.DataFrame:
    packed = result.packed
    assembly = packed.assembly
    plan = result.params.plan
    positions, velocities, outputs, energies, kinetic, reactions, _ = result.observed
    time = result.time_from_touchdown_s
    names = packed.output_names
    columns: dict = {"time_from_touchdown_s": time}

    def output(name):
        return outputs[:, names.index(name)]

    zero = np.zeros(len(time))
    grf_x, grf_y, moment, contact_x, contact_y = ground_force_sums(result)
    columns["grf_x_n"] = grf_x
    columns["grf_y_n"] = grf_y
    with np.errstate(invalid="ignore", divide="ignore"):
        columns["cop_x_m"] = np.where(grf_y > 0.0, moment / np.where(grf_y > 0, grf_y, 1.0), np.nan)
    columns["grf_contact_x_n"] = contact_x
    columns["grf_contact_y_n"] = contact_y
    for name in names:
        columns[name] = output(name)
    for joint in plan.joints:
        columns.setdefault(f"torque_{joint}_n_m", zero)
    poses = {body: result.pose(body) for body in plan.bodies}
    for body, pose in poses.items():
        columns[f"angle_{body}_rad"] = pose[:, 2]
    for joint, (proximal, distal) in plan.joints.items():
        columns[f"joint_angle_{joint}_rad"] = _wrap(poses[distal][:, 2] - poses[proximal][:, 2])
    for k, joint in enumerate(assembly.joint_names):
        columns[f"jrf_{joint}_x_n"] = reactions[:, 2 * k]
        columns[f"jrf_{joint}_y_n"] = reactions[:, 2 * k + 1]
    for rider in plan.riders:
        bone, soft = poses[plan.bodies[rider].rides_on], poses[rider]
        rest_along, rest_transverse = plan.bodies[rider].rest_in_bone_m
        dx, dy = soft[:, 0] - bone[:, 0], soft[:, 1] - bone[:, 1]
        s, c = np.sin(bone[:, 2]), np.cos(bone[:, 2])
        columns[f"wobble_{rider}_axial_m"] = dx * s + dy * c - rest_along
        columns[f"wobble_{rider}_transverse_m"] = dx * c - dy * s - rest_transverse
        columns[f"wobble_{rider}_angle_rad"] = _wrap(soft[:, 2] - bone[:, 2])
    for body, pose in poses.items():
        columns[f"com_{body}_x_m"] = pose[:, 0]
        columns[f"com_{body}_y_m"] = pose[:, 1]
    masses = np.array([b.mass_kg for b in assembly.bodies])
    total_mass = masses.sum()
    for axis, label in ((0, "x"), (1, "y")):
        columns[f"com_body_{label}_m"] = positions[:, :, axis] @ masses / total_mass
    for axis, label in ((0, "x"), (1, "y")):
        columns[f"com_body_v{label}_m_per_s"] = velocities[:, :, axis] @ masses / total_mass
    landmarks = {joint: (distal, plan.bodies[distal].joint_point_m) for joint, (_, distal) in plan.joints.items()}
    for body in plan.bodies.values():
        landmarks.update({name: (body.name, point) for name, point in body.points.items()})
    for name, (body, point) in landmarks.items():
        xy = frame_point(poses[body][:, :2], poses[body][:, 2], *point)
        columns[f"{name}_x_m"] = xy[:, 0]
        columns[f"{name}_y_m"] = xy[:, 1]
    kinds = np.array([c.energy for c in packed.components])
    columns["energy_kinetic_j"] = kinetic
    columns["energy_potential_j"] = energies[:, kinds == "potential"].sum(axis=1)
    columns["energy_elastic_j"] = energies[:, kinds == "elastic"].sum(axis=1)
    columns["energy_dissipated_j"] = result.states[:, -1]
    table = pd.DataFrame(columns)
    invalid = ~np.all(np.isfinite(result.states), axis=1)
    if invalid.any():
        table.loc[invalid, table.columns[1:]] = np.nan
    return table


def summarize(table: pd.DataFrame, /, *, body_weight_n: float, joints) -> dict:
    """Peak vertical GRF [BW] and its time [s]; per joint the torque [N m] and
    vertical joint reaction force [N] of largest magnitude (signed)."""
    grf = table["grf_y_n"].to_numpy()
    if not np.any(np.isfinite(grf)):
        return {"peak_grf_bw": math.nan, "time_of_peak_s": math.nan, "peak_torque_n_m": {},
                "peak_vertical_jrf_n": {}}
    peak = int(np.nanargmax(grf))

    def signed_peak(values):
        values = np.asarray(values)
        return float(values[int(np.nanargmax(np.abs(values)))])

    return {
        "peak_grf_bw": float(grf[peak] / body_weight_n),
        "time_of_peak_s": float(table["time_from_touchdown_s"].iloc[peak]),
        "peak_torque_n_m": {j: signed_peak(table[f"torque_{j}_n_m"]) for j in joints},
        "peak_vertical_jrf_n": {j: signed_peak(table[f"jrf_{j}_y_n"]) for j in joints},
    }
