"""OpenSim ground-reaction files as users have them: every GRF column naming in
use, an ExternalLoads .xml as the plate declaration, a subject's plates: mapping,
and force-like columns that form no plate. The .mot and .xml fixtures are written
here as text, in the layouts of OpenSim's own examples."""
import numpy as np
import pytest
import yaml

from pipeline.adapters.ingest import ingest_forces
from pipeline.errors import InputError
from pipeline.readers import detect_format, read, read_forces
from pipeline.readers.external_loads import parse_external_loads

# One loaded instant: force on the subject [N], its point [m] and torque [N m].
F = np.array([12.0, 700.0, -25.0])
P = np.array([0.31, 0.0, 0.52])
T = np.array([0.0, 4.5, 0.0])
RATE_HZ = 100.0


def mot_text(columns, rows, *, name="grf.mot"):
    """An OpenSim 4 .mot: header, endheader, tab-separated columns and rows."""
    lines = [name, "version=1", f"nRows={len(rows)}", f"nColumns={len(columns) + 1}", "inDegrees=yes",
             "endheader", "\t".join(["time", *columns])]
    lines += ["\t".join(f"{v:.6f}" for v in (k / RATE_HZ, *row)) for k, row in enumerate(rows)]
    return "\n".join(lines) + "\n"


def plate_columns(force, point=None, torque=None):
    return [f"{stem}{axis}" for stem in (force, point, torque) if stem for axis in "xyz"]


def plate_values(loaded, *, point=True, torque=True):
    f = F if loaded else np.zeros(3)
    values = [*f]
    if point:
        values += [*P]
    if torque:
        values += [*(T if loaded else np.zeros(3))]
    return values


def rows_for(n_plates, *, point=True, torque=True, n=6):
    """Unloaded for the first two samples, then every plate loaded."""
    return [sum((plate_values(k >= 2, point=point, torque=torque) for _ in range(n_plates)), []) for k in range(n)]


# (force, point, torque stems, plate name): every naming the reader knows.
NAMINGS = [
    ("ground_force_v", "ground_force_p", "ground_torque_", "plate1"),       # OpenSim's examples, one plate
    ("1_ground_force_v", "1_ground_force_p", "1_ground_torque_", "1"),      # OpenSim's examples, second plate
    ("R_ground_force_v", "R_ground_force_p", "R_ground_torque_", "R"),      # OpenCap lab
    ("ground_force_1_v", "ground_force_1_p", "ground_force_1_m", "1"),      # numbered, torque as _m
    ("ground_force_1_v", "ground_force_1_p", "ground_torque_1_", "1"),      # numbered, torque as ground_torque
    ("ground_force_r_v", "ground_force_r_p", "ground_torque_r_", "r"),      # Moco
    ("ground_force1_v", "ground_force1_p", "ground_torque1_", "1"),         # no underscore
    ("force1_v", "force1_p", "torque1_", "1"),                              # GaitDynamics
    ("ground_force_v", "ground_force_p", "ground_force_m", "plate1"),
    ("ground_force_calcn_r_v", "ground_force_calcn_r_p", "ground_force_calcn_r_m", "calcn_r"),  # AddBiomechanics
    ("ground_force_calcn_r_v", "ground_force_calcn_r_p", "ground_torque_calcn_r_", "calcn_r"),
]


@pytest.mark.parametrize("force, point, torque, name", NAMINGS, ids=[n[0] + "|" + n[2] for n in NAMINGS])
def test_every_naming_is_one_plate_with_its_wrench(tmp_path, force, point, torque, name):
    path = tmp_path / "grf.mot"
    path.write_text(mot_text(plate_columns(force, point, torque), rows_for(1)))
    plates = read(path).forces
    assert [p.name for p in plates.plates] == [name]
    assert plates.vertical_axis == 1 and plates.rate_hz == pytest.approx(RATE_HZ)
    plate = plates.plates[0]
    assert np.allclose(plate.force_n[2:], F)                       # OpenSim loads are on the subject
    assert np.allclose(plate.cop_m[2:], P)
    assert np.isnan(plate.cop_m[:2]).all()                         # unloaded: COP undefined
    # the torque acts at the point: about the ground origin the moment is p x F + T,
    # and about the COP only the torque is left (its vertical part is the free moment)
    assert np.allclose(plate.moment_nm[2:], np.cross(P, F) + T)
    assert np.allclose(plate.free_moment_nm[2:], T[1])
    assert any(note.startswith(f"plate {name}: force {force}{{x,y,z}}") for note in read(path).provenance.notes)


def test_opensim_example_layout_two_plates_torques_last(tmp_path):
    """Gait2354's subject01_walk1_grf.mot: both plates' forces and points, then both torques."""
    columns = (plate_columns("ground_force_v", "ground_force_p") + plate_columns("1_ground_force_v", "1_ground_force_p")
               + plate_columns("ground_torque_") + plate_columns("1_ground_torque_"))
    second = F * np.array([1.0, 0.5, 1.0])
    rows = [[*F, *P, *second, *(P + 0.4), *T, *(2 * T)] for _ in range(4)]
    path = tmp_path / "subject01_walk1_grf.mot"
    path.write_text(mot_text(columns, rows))
    first, other = read(path).forces.plates
    assert (first.name, other.name) == ("plate1", "1")
    assert np.allclose(other.force_n, second) and np.allclose(other.cop_m, P + 0.4)
    assert np.allclose(other.free_moment_nm, 2 * T[1]) and np.allclose(first.free_moment_nm, T[1])


def test_three_numbered_plates_at_100_hz(tmp_path):
    """The layout of the OpenCap drop jumps exported by an OpenSim pipeline."""
    columns = sum((plate_columns(f"ground_force_{k}_v", f"ground_force_{k}_p", f"ground_force_{k}_m")
                   for k in (1, 2, 3)), [])
    path = tmp_path / "DJ1_grf.mot"
    path.write_text(mot_text(columns, rows_for(3, n=12)))
    rec = read(path)
    assert [p.name for p in rec.forces.plates] == ["1", "2", "3"]
    assert rec.forces.rate_hz == pytest.approx(100.0)
    assert rec.analog is None                                      # every column belongs to a plate


def addbiomechanics_text(columns, rows):
    """AddBiomechanics' OpenSim 4.1 header: no name line, nColumns before nRows."""
    lines = [f"nColumns={len(columns) + 1}", f"nRows={len(rows)}", "DataType=double", "version=3",
             "OpenSimVersion=4.1", "endheader", "\t".join(["time", *columns])]
    lines += ["\t".join(f"{v:g}" for v in (1.5 + k / RATE_HZ, *row)) for k, row in enumerate(rows)]
    return "\n".join(lines) + "\n"


def test_addbiomechanics_exports_per_foot_and_per_plate(tmp_path):
    """AddBiomechanics writes, per trial, <trial>_grf.mot with one load per foot named by its
    body (ground_force_calcn_r_vx ...) and <trial>_grf_raw.mot with the lab's plates numbered
    (ground_force_1_vx ..., only the vertical torque nonzero), both at the marker rate and
    trimmed to the trial's time range."""
    feet = [f"ground_force_calcn_{side}_{q}{a}" for side in "rl" for q in "vpm" for a in "xyz"]
    left = F * np.array([0.5, 0.8, -1.0])
    path = tmp_path / "DJ1_grf.mot"
    path.write_text(addbiomechanics_text(feet, [[*F, *P, *T, *left, *(P - 0.3), *(-T)] for _ in range(5)]))
    right, other = read(path).forces.plates
    assert (right.name, other.name) == ("calcn_r", "calcn_l")
    assert np.allclose(other.force_n, left) and np.allclose(other.cop_m, P - 0.3)
    assert np.allclose(right.moment_nm, np.cross(P, F) + T) and np.allclose(other.free_moment_nm, -T[1])
    plates = sum((plate_columns(f"ground_force_{k}_v", f"ground_force_{k}_p", f"ground_force_{k}_m")
                  for k in (1, 2, 3)), [])
    raw = tmp_path / "DJ1_grf_raw.mot"
    unloaded = [0.0] * 9
    raw.write_text(addbiomechanics_text(plates, [[*F, *P, *T, *left, *P, *T, *unloaded] for _ in range(5)]))
    recording = read(raw)
    assert [p.name for p in recording.forces.plates] == ["1", "2", "3"] and recording.analog is None
    assert recording.forces.time_s[0] == pytest.approx(1.5) and recording.forces.rate_hz == pytest.approx(100.0)
    assert np.allclose(recording.forces.plates[1].force_n, left) and np.allclose(recording.forces.plates[2].force_n, 0)


def test_inspect_warns_when_an_export_trimmed_inside_a_landing_starts_loaded(tmp_path, capsys):
    """AddBiomechanics trims its GRF files to the trial's time range, which starts inside
    the drop landing: inspect says the record starts loaded and which landing is found."""
    from pipeline.cli import main

    columns = plate_columns("ground_force_1_v", "ground_force_1_p", "ground_force_1_m")
    loaded, flight = plate_values(True), plate_values(False)
    path = tmp_path / "DJ1_grf_raw.mot"
    path.write_text(addbiomechanics_text(columns, [loaded] * 5 + [flight] * 30 + [loaded] * 5))
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "touchdown (first rise above 20 N after flight): 1.8500 s" in out      # 1.5 s + 35 samples
    assert "warning: the record starts loaded (700 N at 1.5 s" in out and "first after a flight, at 1.85 s" in out


def test_a_trimmed_landing_shorter_than_the_diagnosis_span_names_the_file_and_the_setting():
    """A trimmed export leaves 100 ms after the landing it finds: the diagnosis (0-200 ms by
    default) stops with one line naming landing_grf.csv, the trial and diagnosis.span_s."""
    from types import SimpleNamespace

    from pipeline.adapters.diagnosis import _check_span

    trimmed = SimpleNamespace(name="DJ2", time_s=np.arange(-0.05, 0.1 + 1e-9, 0.01))
    _check_span([trimmed], span_s=0.1, grf="landing_grf.csv")                   # covered: nothing said
    with pytest.raises(InputError) as error:
        _check_span([trimmed], span_s=0.2, grf="processed/s/landing_grf.csv")
    message = str(error.value)
    assert message.startswith("processed/s/landing_grf.csv: trial DJ2: expected a recorded GRF covering")
    assert "diagnosis.span_s in config.yaml" in message and message.endswith("got 0-0.100 s")


def test_a_plate_without_torque_has_zero_torque_and_without_point_no_cop(tmp_path):
    path = tmp_path / "forces.mot"
    path.write_text(mot_text(plate_columns("force1_v", "force1_p") + plate_columns("force2_v"),
                             [[*F, *P, *F] for _ in range(3)]))
    with_point, without = read(path).forces.plates
    assert np.allclose(with_point.moment_nm, np.cross(P, F))     # OpenSim applies no torque
    assert np.allclose(with_point.free_moment_nm, 0.0)
    assert np.allclose(without.force_n, F)
    assert np.isnan(without.cop_m).all() and np.isnan(without.free_moment_nm).all()
    notes = read(path).provenance.notes
    assert any("plate 2:" in n and "point none (COP unknown)" in n for n in notes)


def test_a_point_missing_one_axis_names_the_column(tmp_path):
    columns = plate_columns("ground_force_1_v") + ["ground_force_1_px", "ground_force_1_py"]
    path = tmp_path / "cut.mot"
    path.write_text(mot_text(columns, [[*F, 0.1, 0.0] for _ in range(3)]))
    with pytest.raises(InputError) as error:
        read(path)
    message = str(error.value)
    assert "cut.mot" in message and "plate 1" in message and "without its z column" in message


def test_two_namings_of_one_column_are_refused(tmp_path):
    columns = plate_columns("1_ground_force_v", "1_ground_force_p") + ["ground_force_1_vx"]
    path = tmp_path / "twice.mot"
    path.write_text(mot_text(columns, [[*F, *P, 1.0] for _ in range(3)]))
    with pytest.raises(InputError, match="ground_force_1_vx.*also 1_ground_force_vx"):
        read(path)


# --- columns that look like forces but form no plate ------------------------------

def _subject(folder, trial_entry):
    folder.mkdir(exist_ok=True)
    document = {"subject": folder.name, "trials": {"drop": {"role": "landing", **trial_entry}}}
    (folder / "subject.yaml").write_text(yaml.safe_dump(document))
    return folder / "subject.yaml"


LOOSE = ["Fx1", "Fy1", "Fz1", "COPx1", "COPy1", "COPz1", "Tz1"]


def test_force_columns_in_no_naming_are_listed_with_the_way_to_declare_them(tmp_path):
    folder = tmp_path / "s1"
    folder.mkdir()
    (folder / "drop.mot").write_text(mot_text(LOOSE, [[*F, *P, 1.0] for _ in range(4)]))
    rec = read(folder / "drop.mot")
    assert rec.forces is None and set(LOOSE) <= set(rec.analog)
    subject = _subject(folder, {"forces": "drop.mot"})
    with pytest.raises(InputError) as error:
        ingest_forces(subject=subject, trial="drop", out=tmp_path / "f.csv", meta=tmp_path / "f.json")
    message = str(error.value)
    assert "drop.mot" in message and "Fx1, Fy1, Fz1, COPx1, COPy1, COPz1, Tz1" in message
    assert "ExternalLoads" in message and "plates: mapping" in message
    assert len(message.splitlines()) == 1
    assert not (tmp_path / "f.csv").exists() and not (tmp_path / "f.json").exists()


def test_a_plates_mapping_in_subject_yaml_declares_the_columns(tmp_path):
    folder = tmp_path / "s2"
    folder.mkdir()
    (folder / "drop.mot").write_text(mot_text(LOOSE, [[*(F if k > 1 else 0 * F), *P, 1.0] for k in range(40)]))
    subject = _subject(folder, {"forces": "drop.mot", "plates": {"both_feet": {"force": "F", "point": "COP"}}})
    with pytest.raises(InputError, match=r"plate both_feet: expected a column Fx in the file"):
        ingest_forces(subject=subject, trial="drop", out=tmp_path / "f.csv", meta=tmp_path / "f.json")
    # identifiers are a column name without its last letter: "F" names Fx, Fy, Fz
    (folder / "drop.mot").write_text(mot_text(["Fx", "Fy", "Fz", "COPx", "COPy", "COPz"],
                                              [[*(F if k > 1 else 0 * F), *P] for k in range(40)]))
    ingest_forces(subject=subject, trial="drop", out=tmp_path / "f.csv", meta=tmp_path / "f.json")
    table = np.genfromtxt(tmp_path / "f.csv", delimiter=",", names=True)
    assert np.allclose(table["both_feet_fy_n"][2:], F[1]) and np.allclose(table["both_feet_copx_m"][2:], P[0])


def test_a_plates_mapping_for_a_c3d_is_refused(tmp_path):
    from tests.test_readers_text import DATA

    c3d = DATA / "btk" / "ADemo1_rewrite_c3d_pc_integer.c3d"
    with pytest.raises(InputError, match="a column mapping declares the plates of a .mot/.sto only"):
        from pipeline.readers.mot import PlateColumns
        read_forces(c3d, cop_min_force_n=20.0, plate_columns=[PlateColumns.from_identifiers("a", force="F")])


# --- ExternalLoads ------------------------------------------------------------------

def external_force(name, body, force, point=None, torque=None, extra=""):
    return (f'<ExternalForce name="{name}">{extra}<applied_to_body>{body}</applied_to_body>'
            "<force_expressed_in_body>ground</force_expressed_in_body>"
            "<point_expressed_in_body>ground</point_expressed_in_body>"
            f"<force_identifier>{force}</force_identifier>"
            f"<point_identifier>{point or ''}</point_identifier>"
            f"<torque_identifier>{torque or ''}</torque_identifier></ExternalForce>")


def loads_xml(forces, datafile):
    return ('<?xml version="1.0" encoding="UTF-8" ?>\n<OpenSimDocument Version="40000">\n'
            f'<ExternalLoads name="grf"><objects>{"".join(forces)}</objects><groups />'
            f"<datafile>{datafile}</datafile></ExternalLoads></OpenSimDocument>\n")


def _two_plates(folder, datafile="walk_grf.mot", *, forces=None):
    """A .mot whose columns follow no naming, and the ExternalLoads file that declares them."""
    columns = plate_columns("R_F", "R_P", "R_T") + plate_columns("L_F", "L_P", "L_T")
    (folder / "walk_grf.mot").write_text(mot_text(columns, [[*F, *P, *T, *(F / 2), *(P + 0.3), *T] for _ in range(5)]))
    forces = forces or [external_force("right", "calcn_r", "R_F", "R_P", "R_T"),
                        external_force("left", "calcn_l", "L_F", "L_P", "L_T")]
    (folder / "walk_loads.xml").write_text(loads_xml(forces, datafile))
    return folder / "walk_loads.xml"


def test_external_loads_declare_the_plates_no_naming_guessed(tmp_path):
    xml = _two_plates(tmp_path)
    assert read(tmp_path / "walk_grf.mot").forces is None          # alone, the columns follow no naming
    assert detect_format(xml) == "external-loads"
    rec = read(xml)
    right, left = rec.forces.plates
    assert (right.name, left.name) == ("right", "left")
    assert np.allclose(left.force_n, F / 2) and np.allclose(left.cop_m, P + 0.3)
    assert np.allclose(right.moment_nm, np.cross(P, F) + T)
    notes = rec.provenance.notes
    assert rec.provenance.path == str(tmp_path / "walk_grf.mot")
    assert any("walk_loads.xml" in n and "sha256" in n for n in notes)
    assert any(n.startswith("plate left on calcn_l: force L_F{x,y,z}") for n in notes)


def test_external_loads_absolute_datafile_is_read_beside_the_xml(tmp_path):
    xml = _two_plates(tmp_path, datafile=r"C:\Users\lab\OpenSim\walk_grf.mot")
    rec = read(xml)
    assert len(rec.forces.plates) == 2
    assert any("read as walk_grf.mot beside the ExternalLoads file" in n for n in rec.provenance.notes)


def test_external_loads_disabled_force_is_skipped(tmp_path):
    forces = [external_force("right", "calcn_r", "R_F", "R_P", "R_T"),
              external_force("left", "calcn_l", "L_F", "L_P", "L_T", extra="<appliesForce>false</appliesForce>")]
    rec = read(_two_plates(tmp_path, forces=forces))
    assert [p.name for p in rec.forces.plates] == ["right"]
    assert any("left: disabled" in n for n in rec.provenance.notes)


@pytest.mark.parametrize("text, field", [
    ("<OpenSimDocument><ExternalLoads><objects>", "xml"),
    ("<OpenSimDocument><ExternalLoads><objects/><datafile>a.mot</datafile></ExternalLoads></OpenSimDocument>",
     "ExternalLoads/objects"),
    (loads_xml([external_force("r", "calcn_r", "")], "a.mot"), "ExternalForce r: force_identifier"),
    (loads_xml([external_force("r", "calcn_r", "F")], ""), "datafile"),
    (loads_xml([external_force("r", "calcn_r", "F").replace(
        "<force_expressed_in_body>ground", "<force_expressed_in_body>calcn_r")], "a.mot"),
     "ExternalForce r: force_expressed_in_body"),
    (loads_xml([external_force("r", "calcn_r", "F"), external_force("r", "calcn_l", "G")], "a.mot"),
     "ExternalForce r"),
])
def test_external_loads_errors_name_the_element(text, field):
    with pytest.raises(InputError) as error:
        parse_external_loads(text)
    assert error.value.field == field


def test_external_loads_bad_file_is_one_line_naming_it(tmp_path):
    xml = _two_plates(tmp_path, datafile="missing.mot")
    with pytest.raises(InputError) as error:
        read(xml)
    assert "walk_loads.xml: datafile" in str(error.value) and "missing.mot" in str(error.value)
    forces = [external_force("right", "calcn_r", "R_F", "R_P", "R_Q")]
    xml = _two_plates(tmp_path, forces=forces)
    with pytest.raises(InputError, match=r"walk_grf.mot: plate right: expected a column R_Qx in the file"):
        read(xml)
    (tmp_path / "other.xml").write_text("<OpenSimDocument><Model/></OpenSimDocument>")
    with pytest.raises(InputError, match="other.xml: format: expected an OpenSim ExternalLoads"):
        read(tmp_path / "other.xml")


def test_external_loads_under_forces_in_a_subject(tmp_path):
    """The .xml named under forces:, its .mot a file of the subject too (checked when
    the subject is loaded, recorded with its sha256 in forces_raw.json)."""
    from pipeline.adapters.files import read_json
    from pipeline.adapters.subject import load_subject

    folder = tmp_path / "s3"
    folder.mkdir()
    _two_plates(folder)
    subject = _subject(folder, {"forces": "walk_loads.xml"})
    ingest_forces(subject=subject, trial="drop", out=tmp_path / "f.csv", meta=tmp_path / "f.json")
    meta = read_json(tmp_path / "f.json")
    assert {p["name"] for p in meta["plates"]} == {"right", "left"}
    assert {f["path"].rsplit("/", 1)[-1] for f in meta["files"]} == {"walk_grf.mot", "walk_loads.xml"}
    (folder / "walk_grf.mot").unlink()
    with pytest.raises(InputError, match=r"trials.drop.forces: .*'walk_grf.mot', which does not exist"):
        load_subject(subject)


# --- inspect: the plates, their columns and the rate warning -------------------------

def test_inspect_shows_the_three_plates_their_columns_and_the_rate_warning(tmp_path, capsys):
    from pipeline.cli import main

    columns = sum((plate_columns(f"ground_force_{k}_v", f"ground_force_{k}_p", f"ground_force_{k}_m")
                   for k in (1, 2, 3)), [])
    path = tmp_path / "DJ1_grf.mot"
    path.write_text(mot_text(columns, rows_for(3, n=40)))
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "force plates: 3 (1, 2, 3)" in out
    for k in (1, 2, 3):
        assert (f"plate {k}: force ground_force_{k}_v{{x,y,z}}, point ground_force_{k}_p{{x,y,z}}, "
                f"torque ground_force_{k}_m{{x,y,z}}") in out
    warning = [line.strip() for line in out.splitlines() if "warning: force rate" in line]
    # 100 Hz: a sample every 10 ms against a 5 ms rise, so the peak can fall between samples
    assert len(warning) == 1 and "every 10 ms" in warning[0] and "missed" in warning[0]
    assert "other channels" not in out


def test_inspect_lists_force_like_columns_that_form_no_plate(tmp_path, capsys):
    from pipeline.cli import main

    path = tmp_path / "drop.mot"
    path.write_text(mot_text(LOOSE, [[*F, *P, 1.0] for _ in range(4)]))
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "force plates: none; 7 columns look like forces but match no plate naming" in out
    assert "Fx1, Fy1, Fz1, COPx1, COPy1, COPz1, Tz1" in out and "ExternalLoads" in out


def test_real_opencap_file_plates_named_by_side_and_number_resolve_the_impact(capsys):
    """The realdata OpenCap file (R_, L_ and 3_ prefixes, 2000 Hz): its three plates with
    their columns, and no rate warning (0.5 ms samples against a 5 ms rise)."""
    from pipeline.cli import main
    from tests.test_readers_text import DATA

    path = DATA / "opencap-dropjump" / "DJ1_forces_1.45-1.55s.mot"
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "force plates: 3 (R, L, 3)" in out
    assert "plate 3: force 3_ground_force_v{x,y,z}, point 3_ground_force_p{x,y,z}, torque 3_ground_torque_{x,y,z}" in out
    assert "warning: force rate" not in out and "force rate: resolves an impact rising in 5 ms" in out
