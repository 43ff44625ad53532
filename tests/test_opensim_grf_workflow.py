"""The real OpenCap drop jumps as an OpenSim pipeline exports them, through the real
Snakefile: forces resampled to 100 Hz in three numbered plates (``ground_force_1_vx
... ground_force_1_px ... ground_force_1_mx``, the layout of OpenSim's own
ExternalLoads examples), one trial read by its column names and one through an
ExternalLoads ``.xml`` whose datafile is the exporting machine's absolute path.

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
from tests.support.workflow import REPO, snakemake

SUBJECT = "opencap-grf100"
SOURCE = REPO / "raw" / "opencap-s5"
PLATES = {"R": "1", "L": "2", "3": "3"}
STEP = 20                                        # 2000 Hz -> 100 Hz


def opensim_grf_mot(source, target):
    """``source`` (OpenCap's R_/L_/3_ naming at 2000 Hz) as OpenSim's numbered-plate
    layout at 100 Hz: every 20th sample, columns renamed, values unchanged."""
    lines = source.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip().lower() == "endheader")
    columns = lines[end + 1].split()
    rows = np.array([[float(v) for v in line.split()] for line in lines[end + 2:] if line.strip()])[::STEP]
    renamed = ["time"]
    for name in columns[1:]:
        key, rest = name.split("_", 1)
        quantity = rest.replace("ground_force_", "").replace("ground_torque_", "m")
        renamed.append(f"ground_force_{PLATES[key]}_{quantity}")
    header = [target.name, "version=1", f"nRows={len(rows)}", f"nColumns={len(renamed)}", "inDegrees=no",
              "endheader", "\t".join(renamed)]
    body = ["\t".join(f"{v:.8f}" for v in row) for row in rows]
    target.write_text("\n".join(header + body) + "\n")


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
    for trial in ("DJ1", "DJ2"):
        opensim_grf_mot(SOURCE / f"{trial}_forces.mot", folder / f"{trial}_grf.mot")
    external_loads_xml(folder / "DJ2_grf.xml", r"C:\Users\lab\OpenSim\DJ2\DJ2_grf.mot")
    document = yaml.safe_load((SOURCE / "subject.yaml").read_text())
    document["subject"] = SUBJECT
    document["trials"] = {"DJ1": {"role": "landing", "markers": "DJ1.trc", "forces": "DJ1_grf.mot"},
                          "DJ2": {"role": "landing", "markers": "DJ2.trc", "forces": "DJ2_grf.xml"}}
    (folder / "subject.yaml").write_text(yaml.safe_dump(document, sort_keys=False))
    (work / "config").mkdir()
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config["subjects"] = [SUBJECT]
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    return work, snakemake(work)


def test_the_exported_layout_is_read_as_its_three_plates(run):
    work, _ = run
    folder = work / "raw" / SUBJECT
    by_names, declared = read(folder / "DJ1_grf.mot"), read(folder / "DJ2_grf.xml")
    assert [p.name for p in by_names.forces.plates] == ["1", "2", "3"]
    assert [p.name for p in declared.forces.plates] == ["right", "left", "third"]
    assert by_names.forces.rate_hz == pytest.approx(100.0) and by_names.analog is None
    # the same forces as the 2000 Hz original at every 20th sample (a round trip of the renaming)
    original = read(SOURCE / "DJ1_forces.mot").forces
    for plate, source in zip(by_names.forces.plates, original.plates):
        assert np.allclose(plate.force_n, source.force_n[::STEP], atol=1e-6)
        assert np.allclose(plate.moment_nm, source.moment_nm[::STEP], atol=1e-5, equal_nan=True)


def test_the_subject_runs_through_the_workflow_with_one_rate_warning_per_trial(run):
    work, result = run
    assert result.returncode == 0, result.stderr[-4000:]
    # each trial's forces log holds what its job printed (the rule tees it there)
    logs = {trial: (work / "processed" / SUBJECT / "logs" / "forces" / f"{trial}.log").read_text()
            for trial in ("DJ1", "DJ2")}
    warnings = {trial: [line for line in text.splitlines() if line.startswith("warning:") and "force rate" in line]
                for trial, text in logs.items()}
    assert len(warnings["DJ1"]) == 1 and "DJ1_grf.mot" in warnings["DJ1"][0], logs["DJ1"]
    assert len(warnings["DJ2"]) == 1 and "DJ2_grf.mot" in warnings["DJ2"][0], logs["DJ2"]
    text = warnings["DJ1"][0]
    assert "10 ms" in text and "rising to its peak in 5 ms" in text
    assert "impact peak, time to peak, loading rate" in text
    assert (work / "reports" / SUBJECT / "validation.pdf").is_file()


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
        # touchdown: within one 100 Hz sample of the 2000 Hz record's
        fine = read(SOURCE / f"{trial}_forces.mot").forces
        vertical = sum(p.force_n[:, 1] for p in fine.plates)
        truth = detect_contact(vertical, time_s=fine.time_s, threshold_n=events["contact_threshold_n"])
        assert events["touchdown_s"] == pytest.approx(truth.touchdown_s, abs=0.01 + 1e-9)
