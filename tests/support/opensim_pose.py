"""A known pose sequence of a parameter file's body plan, as a simulation table.

Forward kinematics straight from docs/model-parameters.md's contract (a body's axis
e(θ) = (sin θ, cos θ) clockwise from the vertical, n(θ) = (cos θ, −sin θ), a point
[along, transverse] at C + along·e + transverse·n, a joint at the parent's lower end),
written here so that the export's coordinates and OpenSim's replay are checked against
a truth the export did not make.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

SEED_PARAMS = Path(__file__).resolve().parents[2] / "model" / "params" / "pain_challis_2006.yaml"


def _e(theta):
    return np.column_stack([np.sin(theta), np.cos(theta)])


def _n(theta):
    return np.column_stack([np.cos(theta), -np.sin(theta)])


def _at(com, theta, point):
    return com + point[0] * _e(theta) + point[1] * _n(theta)


def pose_table(params, n: int = 40):
    """(truth, table): a landing-like motion of 40 samples over 0.1 s, every skeleton angle
    moving, the hip moving down and forward, the thigh's wobbling mass sliding and twisting
    on its bone, the other wobbling masses at rest. truth: theta {body: (n,)} [rad],
    hip (n, 2) [m], thigh_soft_offset (n, 2) world [m], thigh_soft_twist (n,) [rad],
    landmarks {name: (n, 2)} [m]."""
    plan = params.plan
    t = np.linspace(0.0, 0.1, n)
    theta = {"trunk": math.radians(-165) + 0.8 * t, "thigh": math.radians(165) - 1.5 * t,
             "shank": math.radians(-175) + 2.0 * t, "foot": math.radians(-92) + 0.5 * t}
    hip = np.column_stack([0.10 + 0.3 * t, 0.95 - 2.0 * t])
    com = {}
    root = plan.skeleton[0]
    com[root] = hip - plan.bodies[root].lower_end_along_m * _e(theta[root])
    joint_centre = {}
    for joint, (proximal, distal) in plan.joints.items():
        centre = _at(com[proximal], theta[proximal], (plan.bodies[proximal].lower_end_along_m, 0.0))
        along, transverse = plan.bodies[distal].joint_point_m
        com[distal] = centre - along * _e(theta[distal]) - transverse * _n(theta[distal])
        joint_centre[joint] = centre
    offset = np.column_stack([0.01 * np.sin(60 * t), -0.02 * t])    # the thigh's soft tissue, world frame
    twist = 0.05 * np.sin(40 * t)
    for rider in plan.riders:
        bone = plan.bodies[rider].rides_on
        rest = _at(com[bone], theta[bone], plan.bodies[rider].rest_in_bone_m)
        moving = rider == "thigh_soft"
        com[rider] = rest + (offset if moving else 0.0)
        theta[rider] = theta[bone] + (twist if moving else 0.0)
    landmarks = dict(joint_centre)
    for body in plan.bodies.values():
        for name, point in body.points.items():
            landmarks[name] = _at(com[body.name], theta[body.name], point)
    columns = {"time_from_touchdown_s": t}
    for body in plan.bodies:
        columns[f"angle_{body}_rad"] = theta[body]
        columns[f"com_{body}_x_m"], columns[f"com_{body}_y_m"] = com[body][:, 0], com[body][:, 1]
    for name, xy in landmarks.items():
        columns[f"{name}_x_m"], columns[f"{name}_y_m"] = xy[:, 0], xy[:, 1]
    truth = {"theta": theta, "hip": hip, "thigh_soft_offset": offset, "thigh_soft_twist": twist,
             "landmarks": landmarks}
    return truth, pd.DataFrame(columns)
