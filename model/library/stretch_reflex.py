"""stretch_reflex: the muscles crossing each joint answer their stretch after
touchdown with a torque against the joint's rotation, a short-latency reflex:
every torque generator gets -G z, z its joint's angular velocity delayed by D
(two first-order lags of D/2; the generators' ``reflex_gain_n_m_s_per_rad``
and ``reflex_delay_s``, model/components/torque_generator.py). A delayed
damping of the same gain at every joint: the simplest reflex the data of one
landing could identify, not a muscle model (no length dependence, no
direction: a flexing and an extending joint are both resisted).
"""
from __future__ import annotations

from model.library.extension import Extension, Parameter, Signature, components_of_type, require

NAME = "stretch_reflex"
PARAMETERS = (
    Parameter("gain_n_m_s_per_rad", "G: reflex torque per unit delayed joint angular velocity", 20.0, 0.0, 200.0,
              "ESTIMATE: the seed's joint damping is 29-57 N m s/rad (Table 3, 0.5-1 N m s/deg); a reflex of "
              "the same order, up to a few times it (bound: at 10 rad/s, a drop jump's knee flexion rate, "
              "2000 N m, about the largest lumped two-leg joint moment); default ESTIMATE"),
    Parameter("delay_s", "D: latency of the reflex torque after the stretch", 0.04, 0.01, 0.1,
              "short-latency stretch reflexes of the leg extensors in drop landings start 30-45 ms after "
              "touchdown (e.g. soleus M1 about 40 ms, Dietz, Noth & Schmidtbleicher 1981; Santello & "
              "McDonagh 1998 for landings); bounds 10-100 ms span the reported latencies plus the "
              "electromechanical delay (ESTIMATE); default ESTIMATE"),
)


def _build(mapping, values):
    generators = require(components_of_type(mapping, "torque_generator"), "components", "a torque generator", NAME)
    for generator in generators.values():
        generator["reflex_gain_n_m_s_per_rad"] = values["gain_n_m_s_per_rad"]
        generator["reflex_delay_s"] = values["delay_s"]
    return mapping


EXTENSION = Extension(
    name=NAME,
    description="The muscles answer the joints' rotation after touchdown with a reflex torque against it, "
                "a delay after the stretch.",
    parameters=PARAMETERS, size="gain_n_m_s_per_rad",
    signature=Signature("joint_angle_knee_rad", (23.1, 100.0), 89.1, -1, None,
                        "knee less flexed from about 23 ms (the reflex's delay after the stretch), the most near "
                        "90 ms, no oscillation; vertical GRF higher from about 10 ms, most near 55 ms"),
    build=_build,
    added=lambda mapping: [f"{label}.{key}" for label in components_of_type(mapping, "torque_generator")
                           for key in ("reflex_gain_n_m_s_per_rad", "reflex_delay_s")])
