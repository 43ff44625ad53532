"""The OpenSim writers and export, checked without OpenSim: each file read back by the
project's own readers (values equal within the precision the format prints), the
planar model's coordinates against forward kinematics of a known pose, and bad input
as one-line errors. OpenSim's own checks of the same files: tests/test_opensim.py."""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from model.files import read_parameter_file
from pipeline.errors import InputError
from pipeline.export import opensim as export
from pipeline.readers.mot import read_mot
from pipeline.readers.trc import read_trc
from pipeline.recording import ForcePlate, Markers
from pipeline.writers import mot, opensim_xml, trc
from tests.support.opensim_pose import SEED_PARAMS, pose_table

RNG = np.random.default_rng(7)
# the lab of a Qualisys or C3D file: Z up, the subject landing along -Y
SAGITTAL = {"forward_lab": [0.0, -1.0, 0.0], "up_lab": [0.0, 0.0, 1.0]}


def test_trc_round_trip_within_printed_precision(tmp_path):
    time_s = np.arange(120) / 240.0
    labels = ["R_HEEL", "R_TOE", "R_KNEE"]
    positions = RNG.normal(0.0, 0.5, (120, 3, 3))
    positions[10:14, 1] = np.nan                        # a gap in one marker
    path = tmp_path / "land_markers.trc"
    path.write_text(trc.trc_text(time_s, labels, positions, name=path.name))
    back = read_trc(path, vertical_axis=1).markers
    assert list(back.labels) == labels
    # 5 decimals in mm: half of 1e-5 mm is 5e-9 m, plus the float error of the mm scaling
    np.testing.assert_allclose(back.positions_m, positions, rtol=0, atol=5e-9 + 1e-15, equal_nan=True)
    np.testing.assert_allclose(back.time_s, time_s, rtol=0, atol=5e-7)   # 6 decimals printed
    assert np.isnan(back.positions_m[10:14, 1]).all() and np.isfinite(back.positions_m[14:, 1]).all()


def test_trc_in_metres(tmp_path):
    time_s = np.arange(5) / 100.0
    positions = RNG.normal(0.0, 1.0, (5, 1, 3))
    path = tmp_path / "m.trc"
    path.write_text(trc.trc_text(time_s, ["M"], positions, name=path.name, units="m", decimals=9))
    np.testing.assert_allclose(read_trc(path).markers.positions_m, positions, rtol=0, atol=5e-10 + 1e-15)


def plate_in_lab(n=400, *, rate_hz=1000.0):
    """A Z-up lab plate: a loaded stretch with a known force, COP and free moment, and
    an unloaded start and end (COP undefined, NaN, as gate_cop leaves it)."""
    t = np.arange(n) / rate_hz
    loaded = (t > 0.05) & (t < 0.3)
    force = np.column_stack([RNG.normal(0, 80, n), RNG.normal(0, 80, n), np.where(loaded, 900 + 600 * np.sin(t * 9), 2.0)])
    cop = np.column_stack([0.2 + 0.1 * t, -0.3 + 0.05 * np.cos(t * 7), np.zeros(n)])
    free = 3.0 * np.sin(t * 11)
    cop[~loaded], free[~loaded] = np.nan, np.nan
    moment = np.cross(np.nan_to_num(cop), force) + np.nan_to_num(free)[:, None] * np.array([0, 0, 1.0])
    return t, loaded, ForcePlate(name="1", force_n=force, moment_nm=moment, cop_m=cop, free_moment_nm=free)


def test_grf_round_trip_in_opensim_frame(tmp_path):
    t, loaded, plate = plate_in_lab()
    rotation = export.opensim_rotation(SAGITTAL)
    loads = export.plate_loads([plate], vertical_axis=2, rotation=rotation)
    assert [prefix for prefix, *_ in loads] == ["1_"]
    path = tmp_path / "land_grf.mot"
    path.write_text(mot.mot_text(t, mot.grf_columns(loads), name=path.name, in_degrees=False))
    back = read_mot(path, cop_min_force_n=10.0).forces
    assert back.vertical_axis == 1 and [p.name for p in back.plates] == ["1"]
    read = back.plates[0]
    # OpenSim's frame: X forward (lab -Y), Y up (lab Z), Z = X x Y (lab -X, the subject's right)
    expected_force = np.column_stack([-plate.force_n[:, 1], plate.force_n[:, 2], -plate.force_n[:, 0]])
    expected_cop = np.column_stack([-plate.cop_m[:, 1], plate.cop_m[:, 2], -plate.cop_m[:, 0]])
    half = 0.5e-8                                       # 8 decimals printed
    np.testing.assert_allclose(read.force_n[loaded], expected_force[loaded], rtol=0, atol=half * 1.01)
    np.testing.assert_allclose(read.cop_m[loaded], expected_cop[loaded], rtol=0, atol=half * 1.01)
    # the reader rebuilds the free moment from p x F + T: the rounding of p and F enters times |F| and |p|
    tolerance = half * (np.abs(expected_force[loaded]).sum(axis=1) + np.abs(expected_cop[loaded]).sum(axis=1) + 1)
    assert np.all(np.abs(read.free_moment_nm[loaded] - plate.free_moment_nm[loaded]) <= tolerance)
    # where the COP is undefined the whole load is written as zero (OpenSim reads no gaps)
    assert np.all(read.force_n[~loaded] == 0.0) and np.isnan(read.cop_m[~loaded]).all()


def test_external_loads_name_the_mot_columns(tmp_path):
    _, _, plate = plate_in_lab(20)
    loads = export.plate_loads([plate, ForcePlate(name="R plate", force_n=plate.force_n, moment_nm=plate.moment_nm,
                                                  cop_m=plate.cop_m, free_moment_nm=plate.free_moment_nm)],
                               vertical_axis=2, rotation=export.opensim_rotation(SAGITTAL))
    prefixes = [prefix for prefix, *_ in loads]
    assert prefixes == ["1_", "2_"]                     # a name with a space is numbered instead
    columns = mot.grf_columns(loads)
    text = opensim_xml.external_loads_xml(name="land_external_loads", data_file="land_grf.mot",
                                          forces=export.external_forces(prefixes, body="foot"))
    root = ET.fromstring(text.split("\n", 1)[1])
    forces = root.findall("./ExternalLoads/objects/ExternalForce")
    assert root.find("./ExternalLoads/datafile").text == "land_grf.mot"
    assert [f.find("applied_to_body").text for f in forces] == ["foot", "foot"]
    for force in forces:
        for tag in ("force_identifier", "point_identifier", "torque_identifier"):
            stem = force.find(tag).text
            assert {f"{stem}{axis}" for axis in "xyz"} <= set(columns), stem


def assert_same_angle(actual, expected):
    """Equal up to whole turns (a joint angle is defined modulo 360 degrees)."""
    difference = np.asarray(actual) - np.asarray(expected)
    np.testing.assert_allclose((difference + math.pi) % (2 * math.pi) - math.pi, 0.0, atol=1e-12)


def test_coordinates_of_a_known_pose():
    """Forward kinematics of a pose (segment angles, hip position, a displaced wobbling
    mass) made by the test, then the export's coordinates: OpenSim's angles are
    counter-clockwise, the model's clockwise from the vertical."""
    params = read_parameter_file(SEED_PARAMS)
    truth, table = pose_table(params)
    columns = export.coordinates(params, table)
    theta = truth["theta"]
    # all coordinates 0 is upright standing: bones hanging straight (180 deg), the foot flat (-90 deg)
    standing = {"trunk": math.pi, "thigh": math.pi, "shank": math.pi, "foot": -math.pi / 2}
    for coordinate, distal, proximal in (("hip_flexion", "thigh", "trunk"), ("knee_angle", "shank", "thigh"),
                                         ("ankle_angle", "foot", "shank")):
        assert_same_angle(columns[coordinate], -(theta[distal] - theta[proximal])
                          + (standing[distal] - standing[proximal]))
    # the seed's touchdown (Table 2): hip flexed 30 deg, knee flexed 20 deg, ankle dorsiflexed 7 deg
    first = {name: math.degrees(columns[name][0]) for name in ("hip_flexion", "knee_angle", "ankle_angle")}
    assert first == pytest.approx({"hip_flexion": 30.0, "knee_angle": -20.0, "ankle_angle": 7.0}, abs=1e-9)
    assert_same_angle(columns["trunk_tilt"], math.pi - theta["trunk"])
    # each angle continuous and starting within half a turn of zero, as OpenSim's coordinates do
    for name, values in columns.items():
        assert abs(values[0]) <= math.pi and np.all(np.abs(np.diff(values)) < 0.1), name
    assert 0 < columns["hip_flexion"][0] < columns["hip_flexion"][-1]          # the hip flexes
    assert columns["knee_angle"][-1] < columns["knee_angle"][0] < 0            # the knee flexes (negative)
    np.testing.assert_allclose(columns["trunk_tx"], truth["hip"][:, 0], atol=1e-12)
    np.testing.assert_allclose(columns["trunk_ty"], truth["hip"][:, 1], atol=1e-12)
    # the thigh's wobbling mass: its displacement from rest, in the thigh's OpenSim axes
    phi = math.pi - theta["thigh"]
    d = truth["thigh_soft_offset"]
    np.testing.assert_allclose(columns["thigh_soft_tx"], np.cos(phi) * d[:, 0] + np.sin(phi) * d[:, 1], atol=1e-12)
    np.testing.assert_allclose(columns["thigh_soft_ty"], -np.sin(phi) * d[:, 0] + np.cos(phi) * d[:, 1], atol=1e-12)
    assert_same_angle(columns["thigh_soft_rz"], -truth["thigh_soft_twist"])
    assert np.all(columns["shank_soft_tx"] == pytest.approx(0.0, abs=1e-12))


def test_coordinates_file_in_degrees(tmp_path):
    params = read_parameter_file(SEED_PARAMS)
    _, table = pose_table(params)
    columns = export.coordinates(params, table)
    path = tmp_path / "land_wobbling_coordinates.mot"
    time_s = 1.0 + table["time_from_touchdown_s"].to_numpy()
    path.write_text(mot.mot_text(time_s, export.in_file_units(columns), name=path.name, in_degrees=True))
    analog = read_mot(path).analog                      # the reader turns degrees back into radians
    for name, values in columns.items():
        # 8 decimals of a degree (rotations) or of a metre (translations)
        atol = 0.5e-8 * (1.0 if export.is_translation(name) else math.pi / 180) * 1.01
        np.testing.assert_allclose(analog[name][1], values, rtol=0, atol=atol, err_msg=name)


def test_model_description_of_the_seed():
    params = read_parameter_file(SEED_PARAMS)
    description = export.planar_model(params, recorded_markers={"R_TOE": ("toe", 0.08), "R_HEEL": ("heel", 0.07)})
    bodies = {b.name: b for b in description["bodies"]}
    assert set(bodies) == set(params.plan.bodies)       # bones and wobbling masses, each a body
    for name, body in params.plan.bodies.items():
        assert bodies[name].mass_kg == body.mass_kg
        assert bodies[name].inertia_kg_m2[2] == body.moment_of_inertia_kg_m2
    markers = {m.name: m for m in description["markers"]}
    assert markers["R_TOE"].body == "foot" and markers["R_TOE"].location_m[2] == 0.08
    # the recorded toe marker is the model's metatarsal heads: 5.5 cm ahead of the foot's COM, on the sole
    foot = params.plan.bodies["foot"]
    mass_center = np.array(bodies["foot"].mass_center_m[:2])
    np.testing.assert_allclose(np.array(markers["R_TOE"].location_m[:2]) - mass_center,
                               [-foot.points["metatarsal_heads"][0], 0.0], atol=1e-15)


def test_a_landmark_lumped_from_left_and_right_is_their_mean():
    """The planar model has one leg: a landmark recorded as the mean of two markers is one
    marker <landmark>_mean at that mean; a landmark of one marker keeps its label."""
    spec = {"knee": ["r_knee", "L_knee"], "heel": "RHEE"}
    assert export.landmark_markers(spec) == {"knee_mean": ("knee", ["r_knee", "L_knee"]), "RHEE": ("heel", ["RHEE"])}
    positions = RNG.normal(0.0, 1.0, (6, 3, 3))
    positions[2, 1] = np.nan
    markers = Markers(time_s=np.arange(6) / 100.0, positions_m=positions, labels=("r_knee", "L_knee", "RHEE"))
    labels, out = export.with_landmark_markers(markers, spec)
    assert labels == ["r_knee", "L_knee", "RHEE", "knee_mean"]
    np.testing.assert_array_equal(out[:, :3], positions)
    np.testing.assert_allclose(out[:, 3], (positions[:, 0] + positions[:, 1]) / 2)
    assert np.isnan(out[2, 3]).all()                    # missing on one side: no mean


@pytest.mark.parametrize("make, field", [
    (lambda: mot.mot_text([0.0, 0.1], {"a": [1.0, np.nan]}, name="x.mot", in_degrees=False), "a"),
    (lambda: mot.mot_text([0.0, 0.0], {"a": [1.0, 2.0]}, name="x.mot", in_degrees=False), "time"),
    (lambda: mot.mot_text([0.0, 0.1], {"a b": [1.0, 2.0]}, name="x.mot", in_degrees=False), "columns"),
    (lambda: mot.grf_columns([("1_", np.zeros((2, 3)), np.zeros((2, 2)), np.zeros((2, 3)))]), "1_ground_force_p"),
    (lambda: trc.trc_text([0.0, 0.1], ["A", "A"], np.zeros((2, 2, 3)), name="x.trc"), "labels"),
    (lambda: trc.trc_text([0.0, 0.1], ["A"], np.zeros((2, 2, 3)), name="x.trc"), "positions_m"),
    (lambda: trc.trc_text([0.0], ["A"], np.zeros((1, 1, 3)), name="x.trc"), "time_s"),
    (lambda: trc.trc_text([0.0, 0.1], ["A"], np.zeros((2, 1, 3)), name="x.trc", units="cm"), "units"),
    (lambda: export.opensim_rotation({"forward_lab": [1, 0, 0], "up_lab": [1, 0, 0]}), "sagittal_frame"),
    (lambda: export.opensim_rotation({"up_lab": [0, 0, 1]}), "sagittal_frame"),
    (lambda: opensim_xml.model_xml(name="m", gravity_m_per_s2=9.81, bodies=[opensim_xml.Body("a", 1, (0, 0, 0), (1, 1, 1))],
                                   joints=[opensim_xml.Joint("j", "pin", "ground", "b", (0, 0, 0), (0, 0, 0), ("q",))],
                                   markers=[]), "joints.j"),
    (lambda: opensim_xml.model_xml(name="m", gravity_m_per_s2=9.81, bodies=[opensim_xml.Body("a", 1, (0, 0, 0), (1, 1, 1))],
                                   joints=[opensim_xml.Joint("j", "ball", "ground", "a", (0, 0, 0), (0, 0, 0), ("q",))],
                                   markers=[]), "joints.j.kind"),
])
def test_bad_input_is_one_line_naming_the_field(make, field):
    with pytest.raises(InputError) as caught:
        make()
    message = str(caught.value)
    assert "\n" not in message and field in message, message


def test_coordinates_need_the_simulation_columns():
    params = read_parameter_file(SEED_PARAMS)
    _, table = pose_table(params)
    with pytest.raises(InputError, match="angle_foot_rad"):
        export.coordinates(params, table.drop(columns=["angle_foot_rad"]))


def test_recorded_landmark_without_a_model_point():
    params = read_parameter_file(SEED_PARAMS)
    with pytest.raises(InputError, match="landmarks.elbow"):
        export.planar_model(params, recorded_markers={"R_ELB": ("elbow", 0.1)})


def test_simulation_table_has_what_pose_table_makes():
    """The test's table has the simulation table's column names (model/results_table.py)."""
    params = read_parameter_file(SEED_PARAMS)
    _, table = pose_table(params)
    assert isinstance(table, pd.DataFrame) and "time_from_touchdown_s" in table
