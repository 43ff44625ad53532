"""The OpenSim export checked by OpenSim 4.6 itself (the ``opensim`` package of the test
extra; a missing install fails here, it is not skipped): the model loads and builds
with the parameter file's masses and inertia, replaying the exported coordinates puts
the model's landmarks where forward kinematics of the pose put them, OpenSim's own
adapters read the .trc and .mot, the ExternalLoads names the foot and the .mot's
columns, and OpenSim's inverse kinematics tracks markers with the exported model."""
import numpy as np
import opensim as osim
import pytest

from model.files import read_parameter_file
from pipeline.export import opensim as export
from pipeline.writers import mot, opensim_xml, trc
from tests.support.opensim_checks import inverse_kinematics, replay_error_m
from tests.support.opensim_pose import SEED_PARAMS, pose_table

LATERAL_M = {"R_HEEL": 0.08, "R_TOE": 0.09, "R_ANK": 0.11, "R_KNEE": 0.10, "R_HIP": 0.12, "R_SHO": 0.18}
RECORDED = {"R_HEEL": "heel", "R_TOE": "toe", "R_ANK": "ankle", "R_KNEE": "knee", "R_HIP": "hip",
            "R_SHO": "shoulder"}


@pytest.fixture(scope="module")
def seed():
    return read_parameter_file(SEED_PARAMS)


@pytest.fixture(scope="module")
def model_file(seed, tmp_path_factory):
    description = export.planar_model(seed, recorded_markers={label: (landmark, LATERAL_M[label])
                                                                for label, landmark in RECORDED.items()})
    path = tmp_path_factory.mktemp("opensim") / "model.osim"
    path.write_text(opensim_xml.model_xml(name=seed.name, gravity_m_per_s2=seed.gravity_m_per_s2, **description))
    return path


@pytest.fixture(scope="module")
def model(model_file):
    model = osim.Model(str(model_file))
    state = model.initSystem()
    return model, state


def test_model_builds_with_the_subjects_bodies(seed, model):
    model, state = model
    plan = seed.plan
    assert model.getTotalMass(state) == pytest.approx(sum(b.mass_kg for b in plan.bodies.values()), rel=1e-12)
    bodies = model.getBodySet()
    assert sorted(bodies.get(i).getName() for i in range(bodies.getSize())) == sorted(plan.bodies)
    assert len(plan.riders) == 3 and len(plan.skeleton) == 4        # bones and wobbling masses, each its own body
    for name, body in plan.bodies.items():
        opensim_body = bodies.get(name)
        assert opensim_body.getMass() == pytest.approx(body.mass_kg, rel=1e-12)
        assert opensim_body.getInertia().getMoments().get(2) == pytest.approx(body.moment_of_inertia_kg_m2, rel=1e-12)
    # a planar root (3), a pin per joint (3), a planar joint per wobbling mass (3 x 3)
    assert model.getCoordinateSet().getSize() == 3 + len(plan.joints) + 3 * len(plan.riders)
    assert model.getGravity().get(1) == pytest.approx(-seed.gravity_m_per_s2)


def test_replayed_coordinates_put_the_landmarks_where_the_simulation_had_them(seed, model):
    """The issue's 1 mm; forward kinematics of the same pose agrees to round-off."""
    model, state = model
    truth, table = pose_table(seed)
    columns = export.coordinates(seed, table)
    coordinates = model.getCoordinateSet()
    for row in (0, len(table) // 2, len(table) - 1):
        for name, values in columns.items():
            coordinates.get(name).setValue(state, float(values[row]), False)
        model.assemble(state)
        model.realizePosition(state)
        for landmark, xy in truth["landmarks"].items():
            where = model.getMarkerSet().get(landmark).getLocationInGround(state)
            assert (where.get(0), where.get(1), where.get(2)) == pytest.approx((*xy[row], 0.0), abs=1e-9), landmark
        for body in seed.plan.bodies:
            com = model.getBodySet().get(body).findStationLocationInGround(
                state, model.getBodySet().get(body).getMassCenter())
            assert (com.get(0), com.get(1)) == pytest.approx(
                (table[f"com_{body}_x_m"][row], table[f"com_{body}_y_m"][row]), abs=1e-9), body


def test_replaying_the_coordinates_file(seed, model_file, tmp_path):
    """The same through the file as OpenSim reads it: degrees, 8 decimals (a 1e-8 degree
    rounding moves a point 1 m away by 2e-10 m)."""
    truth, table = pose_table(seed)
    path = tmp_path / "land01_wobbling_coordinates.mot"
    path.write_text(mot.mot_text(1.0 + table["time_from_touchdown_s"].to_numpy(),
                                 export.in_file_units(export.coordinates(seed, table)), name=path.name,
                                 in_degrees=True))
    error = replay_error_m(model_file, path, table, landmarks=list(truth["landmarks"]), rows=range(0, 40, 13))
    assert error < 1e-7


def test_opensim_reads_the_grf_mot_and_its_external_loads(seed, model_file, tmp_path):
    t = np.arange(50) / 1000.0
    force = np.column_stack([np.full(50, 40.0), 700 + 10 * np.arange(50), np.full(50, -5.0)])
    point = np.column_stack([0.1 + 0.001 * np.arange(50), np.zeros(50), np.full(50, 0.09)])
    torque = np.column_stack([np.zeros(50), np.full(50, 1.5), np.zeros(50)])
    grf = tmp_path / "land01_grf.mot"
    grf.write_text(mot.mot_text(t, mot.grf_columns([("1_", force, point, torque)]), name=grf.name, in_degrees=False))
    table = osim.TimeSeriesTable(str(grf))
    labels = list(table.getColumnLabels())
    assert labels == [f"1_ground_{kind}{axis}" for kind in ("force_v", "force_p", "torque_") for axis in "xyz"]
    assert table.getNumRows() == 50
    assert table.getDependentColumn("1_ground_force_vy").to_numpy() == pytest.approx(force[:, 1], abs=5e-9)
    loads_file = tmp_path / "land01_external_loads.xml"
    loads_file.write_text(opensim_xml.external_loads_xml(
        name="land01_external_loads", data_file=grf.name,
        forces=export.external_forces(["1_"], body=export.loaded_body(seed))))
    loads = osim.ExternalLoads(str(loads_file), True)
    assert loads.getSize() == 1 and loads.getDataFileName() == grf.name
    force_element = loads.get(0)
    assert force_element.get_applied_to_body() == "foot"
    assert (force_element.getForceIdentifier(), force_element.getPointIdentifier(),
            force_element.getTorqueIdentifier()) == ("1_ground_force_v", "1_ground_force_p", "1_ground_torque_")
    # added to the exported model, the loads find their .mot beside the XML and apply the file's values
    model = osim.Model(str(model_file))
    model.addModelComponent(osim.ExternalLoads(str(loads_file), True))
    model.initSystem()
    applied = [osim.ExternalForce.safeDownCast(c) for c in model.getComponentsList()
               if c.getConcreteClassName() == "ExternalForce"]
    assert len(applied) == 1
    assert applied[0].getForceAtTime(0.02).get(1) == pytest.approx(force[20, 1], abs=1e-6)
    assert applied[0].getPointAtTime(0.02).get(0) == pytest.approx(point[20, 0], abs=1e-8)


def test_opensim_reads_the_trc(tmp_path):
    t = np.arange(30) / 100.0
    positions = np.stack([np.column_stack([t, 0.5 + 0 * t, 0.1 + 0 * t]), np.column_stack([-t, t, 0.2 + 0 * t])], axis=1)
    path = tmp_path / "land01_markers.trc"
    path.write_text(trc.trc_text(t, ["R_HEEL", "R_TOE"], positions, name=path.name))
    table = osim.TimeSeriesTableVec3(str(path))
    assert list(table.getColumnLabels()) == ["R_HEEL", "R_TOE"]
    assert table.getTableMetaDataAsString("Units") == "mm"
    assert table.getNumRows() == 30 and table.getIndependentColumn()[5] == pytest.approx(0.05)
    toe = table.getDependentColumn("R_TOE")[7]
    assert (toe.get(0), toe.get(1), toe.get(2)) == pytest.approx(tuple(positions[7, 1] * 1000.0), abs=5e-6)


def test_inverse_kinematics_tracks_markers_with_the_exported_model(seed, model_file, tmp_path):
    """OpenSim's InverseKinematicsTool, run on markers where the pose put the recorded
    landmarks (at their lateral offsets), recovers the pose: RMS marker error far
    under the issue's 1 cm."""
    truth, table = pose_table(seed)
    metatarsal = truth["landmarks"]["metatarsal_heads"]
    where = {label: (metatarsal if landmark == "toe" else truth["landmarks"][landmark]) for label, landmark in RECORDED.items()}
    positions = np.stack([np.column_stack([where[label], np.full(len(table), LATERAL_M[label])])
                          for label in RECORDED], axis=1)
    time_s = 1.0 + table["time_from_touchdown_s"].to_numpy()
    markers = tmp_path / "land01_markers.trc"
    markers.write_text(trc.trc_text(time_s, list(RECORDED), positions, name=markers.name))
    rms, ik = inverse_kinematics(model_file, markers, tmp_path, labels=list(RECORDED), riders=seed.plan.riders)
    assert np.max(rms) < 1e-4                           # 0.1 mm: the pose is exactly reachable
    knee = ik.getDependentColumn("knee_angle").to_numpy()
    expected = np.degrees(export.coordinates(seed, table)["knee_angle"])
    assert knee == pytest.approx(expected, abs=0.05)    # degrees
