"""The real OpenCap drop jumps as an OpenSim pipeline exports them, through the real
Snakefile: forces resampled to 100 Hz in three numbered plates (``ground_force_1_vx
... ground_force_1_px ... ground_force_1_mx``, the layout of OpenSim's own
ExternalLoads examples and of AddBiomechanics' ``<trial>_grf_raw.mot``).

DJ1 is read by its column names, over the whole recording. DJ2 is read through an
ExternalLoads ``.xml`` whose datafile is the exporting machine's absolute path, and is
written as AddBiomechanics writes it: its OpenSim 4.1 header and trimmed to the
trial's time range (1.30-2.67 s), which starts inside the drop landing. Its landing
is then the one after the jump's flight, with 100 ms of record after touchdown, so
the diagnosis runs over 0-100 ms (``diagnosis.span_s``, as a user of such files sets it).

Truth: the same landings at the recorded 2000 Hz. What 100 Hz supports (touchdown
to within a sample, body weight) must agree with it; what it does not (the impact
peak) must be warned about, once per trial, and marked in landings.csv and the
report, while the run completes.
"""
import json
import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from pipeline.readers import read
from tests.support.workflow import REDUCED_FIT, REPO, snakemake

SUBJECT = "opencap-grf100"
SOURCE = REPO / "raw" / "opencap-s5"
PLATES = {"R": "1", "L": "2", "3": "3"}
STEP = 20                                        # 2000 Hz -> 100 Hz
TRIMMED = {"DJ2": (1.30, 2.67)}                  # AddBiomechanics' time range of the trial [s]


def opensim_grf_mot(source, target, *, time_range=None):
    """``source`` (OpenCap's R_/L_/3_ naming at 2000 Hz) as OpenSim's numbered-plate
    layout at 100 Hz: every 20th sample, columns renamed, values unchanged. With
    ``time_range`` (t0, t1) [s], only those rows, under AddBiomechanics' header
    (no name line, nColumns first, OpenSimVersion=4.1); else OpenSim 4's usual header."""
    lines = source.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip().lower() == "endheader")
    columns = lines[end + 1].split()
    rows = np.array([[float(v) for v in line.split()] for line in lines[end + 2:] if line.strip()])[::STEP]
    renamed = ["time"]
    for name in columns[1:]:
        key, rest = name.split("_", 1)
        quantity = rest.replace("ground_force_", "").replace("ground_torque_", "m")
        renamed.append(f"ground_force_{PLATES[key]}_{quantity}")
    if time_range is None:
        header = [target.name, "version=1", f"nRows={len(rows)}", f"nColumns={len(renamed)}", "inDegrees=no"]
    else:
        rows = rows[(rows[:, 0] >= time_range[0] - 1e-9) & (rows[:, 0] <= time_range[1] + 1e-9)]
        header = [f"nColumns={len(renamed)}", f"nRows={len(rows)}", "DataType=double", "version=3",
                  "OpenSimVersion=4.1"]
    body = ["\t".join(f"{v:.8f}" for v in row) for row in rows]
    target.write_text("\n".join(header + ["endheader", "\t".join(renamed)] + body) + "\n")


def external_loads_xml(target, datafile):
    forces = "".join(
        f'<ExternalForce name="{side}"><applied_to_body>{body}</applied_to_body>'
        "<force_expressed_in_body>ground</force_expressed_in_body>"
        "<point_expressed_in_body>ground</point_expressed_in_body>"
        f"<force_identifier>ground_force_{n}_v</force_identifier>"
        f"<point_identifier>ground_force_{n}_p</point_identifier>"
        f"<torque_identifier>ground_force_{n}_m</torque_identifier></ExternalForce>"
        for side, body, n in (("right", "calcn_r", 1), ("left", "calcn_l", 2), ("third", "calcn_r", 3)))
    target.write_text('<?xml version="1.0" encoding="UTF-8" ?>\n<OpenSimDocument Version="40000">'
                      f'<ExternalLoads name="externalloads"><objects>{forces}</objects><groups />'
                      f"<datafile>{datafile}</datafile></ExternalLoads></OpenSimDocument>\n")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    work = tmp_path_factory.mktemp("opensim_grf")
    folder = work / "raw" / SUBJECT
    folder.mkdir(parents=True)
    for name in ("DJ1.trc", "DJ2.trc", "LICENSE"):
        shutil.copy(SOURCE / name, folder / name)
    opensim_grf_mot(SOURCE / "DJ1_forces.mot", folder / "DJ1_grf.mot")
    opensim_grf_mot(SOURCE / "DJ2_forces.mot", folder / "DJ2_grf_raw.mot", time_range=TRIMMED["DJ2"])
    external_loads_xml(folder / "DJ2_grf.xml", r"C:\Users\lab\AddBiomechanics\ID\DJ2_grf_raw.mot")
    document = yaml.safe_load((SOURCE / "subject.yaml").read_text())
    document["subject"] = SUBJECT
    document["trials"] = {"DJ1": {"role": "landing", "markers": "DJ1.trc", "forces": "DJ1_grf.mot"},
                          "DJ2": {"role": "landing", "markers": "DJ2.trc", "forces": "DJ2_grf.xml"}}
    (folder / "subject.yaml").write_text(yaml.safe_dump(document, sort_keys=False))
    (work / "config").mkdir()
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config["subjects"] = [SUBJECT]
    config["diagnosis"] = {**config.get("diagnosis", {}), "span_s": 0.1}
    config["fit"] = dict(REDUCED_FIT)
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    return work, snakemake(work)


def fine_forces(trial):
    """The 2000 Hz record, trimmed as the exported file is."""
    fine = read(SOURCE / f"{trial}_forces.mot").forces
    t0, t1 = TRIMMED.get(trial, (-np.inf, np.inf))
    keep = (fine.time_s >= t0 - 1e-9) & (fine.time_s <= t1 + 1e-9)
    return fine.time_s[keep], [p.force_n[keep] for p in fine.plates], [p.moment_nm[keep] for p in fine.plates]


def test_the_exported_layouts_are_read_as_their_three_plates(run):
    work, _ = run
    folder = work / "raw" / SUBJECT
    by_names, declared = read(folder / "DJ1_grf.mot"), read(folder / "DJ2_grf.xml")
    assert [p.name for p in by_names.forces.plates] == ["1", "2", "3"]
    assert [p.name for p in declared.forces.plates] == ["right", "left", "third"]
    for recording, trial in ((by_names, "DJ1"), (declared, "DJ2")):
        assert recording.forces.rate_hz == pytest.approx(100.0) and recording.analog is None
        # the same forces as the 2000 Hz original at every 20th sample (a round trip of the renaming)
        time, forces, moments = fine_forces(trial)
        offset = int(round((recording.forces.time_s[0] - time[0]) * 2000))
        assert np.allclose(recording.forces.time_s, time[offset::STEP], atol=1e-9)
        for plate, force, moment in zip(recording.forces.plates, forces, moments):
            assert np.allclose(plate.force_n, force[offset::STEP], atol=1e-6)
            assert np.allclose(plate.moment_nm, moment[offset::STEP], atol=1e-5, equal_nan=True)


def forces_log(work, trial):
    # each trial's forces log holds what its job printed (the rule tees it there)
    return (work / "processed" / SUBJECT / "logs" / "forces" / f"{trial}.log").read_text()


def test_the_subject_runs_through_the_workflow_with_one_rate_warning_per_trial(run):
    work, result = run
    assert result.returncode == 0, result.stderr[-4000:]
    for trial, source in (("DJ1", "DJ1_grf.mot"), ("DJ2", "DJ2_grf_raw.mot")):
        log = forces_log(work, trial)
        rate = [line for line in log.splitlines() if line.startswith("warning:") and ": force rate:" in line]
        assert len(rate) == 1 and source in rate[0], log
        assert "10 ms" in rate[0] and "rising to its peak in 5 ms" in rate[0]
        assert "impact peak, time to peak, loading rate" in rate[0]
    # the trimmed export starts inside the drop landing: said once, naming the landing analysed
    assert "force start: the record starts loaded" not in forces_log(work, "DJ1")
    start = [line for line in forces_log(work, "DJ2").splitlines() if ": force start:" in line]
    assert len(start) == 1 and "at 1.3 s" in start[0], start
    assert (work / "reports" / SUBJECT / "validation.pdf").is_file()
    diagnosis = work / "processed" / SUBJECT / "diagnosis.json"
    assert diagnosis.is_file()
    # the diagnosis says once what the coarse rate does to it
    rank_log = (work / "processed" / SUBJECT / "logs" / "diagnosis_rank.log").read_text()
    assert len([line for line in rank_log.splitlines() if ": force rate: trials DJ1, DJ2" in line]) == 1, rank_log


def test_rate_limited_results_are_marked_and_what_the_rate_supports_agrees(run):
    work, result = run
    assert result.returncode == 0, result.stderr[-4000:]
    out = work / "processed" / SUBJECT
    landings = pd.read_csv(out / "landings.csv")
    assert list(landings["trial"]) == ["DJ1", "DJ2"] and not landings["impact_resolved"].any()
    from pipeline.forces import detect_contact

    for trial in ("DJ1", "DJ2"):
        events = json.loads((out / "trials" / trial / "events.json").read_text())
        assert events["rate_check"]["resolves_impact"] is False
        assert "peak_vertical_bw" in events["rate_check"]["unreliable"]
        # touchdown: within one 100 Hz sample of the 2000 Hz record's (trimmed as the file is)
        time, forces, _ = fine_forces(trial)
        truth = detect_contact(sum(f[:, 1] for f in forces), time_s=time, threshold_n=events["contact_threshold_n"])
        assert events["touchdown_s"] == pytest.approx(truth.touchdown_s, abs=0.01 + 1e-9)
    # the trimmed DJ2: the landing after the jump's flight (the drop landing began before 1.3 s)
    assert landings.set_index("trial").loc["DJ2", "touchdown_s"] > 2.0


def test_the_report_marks_the_rate_limited_results(run):
    work, result = run
    assert result.returncode == 0, result.stderr[-4000:]
    from tests.test_report import joined, pdf_text

    text = joined(pdf_text(work / "reports" / SUBJECT / "validation.pdf")[0])
    assert "100 (coarse)" in text                                    # the force table's rate column
    for trial in ("DJ1", "DJ2"):
        assert f"{trial}: 100 Hz samples every 10 ms" in text         # one rate-limited notice per landing
    assert "impact_resolved = False" in text
