"""The PDF validation report, read back as text with pypdf: sections in the
report's order, tables with their units and formatted numbers, plain "not available"
statements where a subject lacks something, every page with content, and
byte-identical reruns. Built from the workflow test's run (tests/conftest.py)
plus fit-stage outputs in the contract's layout (tests/support/fit_fixture.py)."""
import io
import re
import shutil

import pandas as pd
import pytest
from pypdf import PdfReader

from pipeline.report import TITLES
from tests.support.cli import run_pipeline
from tests.support.fit_fixture import FITTED, write_fit_outputs
from tests.support.workflow import snakemake

HEADINGS = [f"{number}. {title}" for number, title in enumerate(TITLES, start=1)]


def pdf_text(path) -> tuple[list[str], PdfReader]:
    reader = PdfReader(io.BytesIO(path.read_bytes()))
    return [page.extract_text() for page in reader.pages], reader


def joined(pages) -> str:
    return re.sub(r"\s+", " ", "\n".join(pages))


report_cli = run_pipeline          # in this process (tests/support/cli.py)


@pytest.fixture(scope="module")
def reports(workflow_run):
    work, _, _, first = workflow_run
    assert first.returncode == 0, first.stderr[-3000:]
    return work


def assert_sections_in_order(text):
    positions = [text.find(heading) for heading in HEADINGS]
    assert all(p >= 0 for p in positions), [h for h, p in zip(HEADINGS, positions) if p < 0]
    # each heading appears in the contents first, then as a section heading, in order
    later = [text.find(heading, text.find("1. Provenance", text.find("Contents") + 200)) for heading in HEADINGS]
    assert later == sorted(later) and all(p > 0 for p in later)


def assert_every_page_has_content(reader):
    for number, page in enumerate(reader.pages, start=1):
        assert page.mediabox.width == pytest.approx(595.4, abs=1) and page.mediabox.height == pytest.approx(841.7, abs=1)
        assert f"page {number} of {len(reader.pages)}" in page.extract_text()
        assert len(page.get_contents().get_data()) > 2000, number


def test_synthetic_subject_report(reports):
    pages, reader = pdf_text(reports / "reports" / "synthetic-01" / "validation.pdf")
    text = joined(pages)
    assert_sections_in_order(text)
    assert_every_page_has_content(reader)
    # Table 1 in the seed's units, with this subject's numbers formatted
    table1 = pd.read_csv(reports / "processed" / "synthetic-01" / "inertia" / "table1.csv")
    assert "mass (kg)" in text and "moment of inertia (kg m²)" in text and "length (cm)" in text
    shank_bone = table1[(table1.segment == "shank") & (table1.type == "bone")].iloc[0]
    assert f"shank bone {shank_bone.mass_kg:.2f}" in text
    # data quality: cutoffs, plate noise, body weight check with the disagreement printed
    assert "landmark cutoffs (Hz)" in text and "noise SD in window (N)" in text
    assert re.search(r"Force plate 70\.\d kg, subject\.yaml 70\.0 kg: the force plate differs by \+0\.\d %", text)
    # soft tissue: the measured peaks and the seed's Table 4 beside them
    assert "shank peak frequencies (Hz)" in text and "14, 28, 50" in text
    # the fit ran in the workflow: its curves and metrics beside the seed's, nothing "not available" there
    assert "Not available: the fit stage has not run for this subject" not in text
    assert "Fit metrics beside the seed's" in text and "seed (Pain & Challis 2006) fitted" in text
    assert re.search(r"land01 fitted -?\d+\.\d -?\d+\.\d", text)
    assert "measured peak (BW)" in text
    # the long list of every model value comes last, as an appendix
    assert text.index("10. What is missing") < text.index("A. Every model value with its provenance")


def test_opencap_report_says_there_are_no_impact_tests(reports):
    pages, reader = pdf_text(reports / "reports" / "opencap-s5" / "validation.pdf")
    text = joined(pages)
    assert_sections_in_order(text)
    assert_every_page_has_content(reader)
    assert "Not available: this subject has no shank or thigh impact tests" in text
    # the subject-model stage estimates what OpenCap lacks and says which values are estimates
    assert re.search(r"\d+ model values: \d+ measured, \d+ estimated, \d+ default", text)
    assert "DJ1.trc" in text and "DJ2_forces.mot" in text
    assert re.search(r"\b[0-9a-f]{64}\b", text)           # sha256 digests, whole
    assert "subject.yaml gives no body mass" in text


def test_seed_subject_report_shows_inertia_and_what_is_absent(reports):
    pages, reader = pdf_text(reports / "reports" / "pain-challis-2006" / "validation.pdf")
    text = joined(pages)
    assert_sections_in_order(text)
    assert "subject.yaml lists no trials" in text
    assert "seed mass (kg)" in text and "plausibility checks" in text.lower()
    for absent in ("no landing trials, so there are no segment angles", "no shank or thigh impact tests",
                   "no landing trials with force-plate recordings"):
        assert absent in text


def test_summary_compares_subjects(reports):
    pages, reader = pdf_text(reports / "reports" / "summary.pdf")
    text = joined(pages)
    for name in ("synthetic-01", "opencap-s5", "pain-challis-2006", "seed (Pain & Challis 2006)"):
        assert name in text
    assert "measured peak GRF (BW, mean ± SD)" in text and "Vertical GRF (BW)" in text
    assert "diagnosis not run" in text


def test_a_second_report_run_gives_identical_bytes(reports):
    # the workflow's own report, then a forced rerun in the same session (the report prints the
    # code's commit and whether the checkout has uncommitted changes, so both see the same checkout)
    target = reports / "reports" / "synthetic-01" / "validation.pdf"
    runs = [target.read_bytes()]
    again = snakemake(reports, "--forcerun", "report", str(target.relative_to(reports)))
    assert again.returncode == 0, again.stderr[-2000:]
    runs.append(target.read_bytes())
    assert runs[0] == runs[1]
    assert PdfReader(io.BytesIO(runs[0])).metadata.get("/CreationDate") is None


@pytest.fixture(scope="module")
def with_fit(reports, tmp_path_factory):
    """The synthetic subject's processed files plus fit-stage outputs in the contract's layout."""
    work = tmp_path_factory.mktemp("fitted")
    shutil.copytree(reports / "processed" / "synthetic-01", work / "processed" / "synthetic-01")
    shutil.copytree(reports / "raw" / "synthetic-01", work / "raw" / "synthetic-01")
    expected = write_fit_outputs(work / "processed" / "synthetic-01", trials=["land01"], body_mass_kg=70.0)
    outputs = []
    for name in ("a.pdf", "b.pdf"):
        result = report_cli("report", "--subject", work / "raw" / "synthetic-01" / "subject.yaml",
                            "--processed-dir", work / "processed" / "synthetic-01", "--git-commit", "abc123",
                            "--config-json", '{"forces": {"body_mass_tolerance_fraction": 0.05}}',
                            "--out", work / name)
        assert result.returncode == 0, result.stderr
        outputs.append(work / name)
    return outputs, expected


def test_fit_sections_read_the_contract_files(with_fit):
    (path, _), expected = with_fit
    pages, reader = pdf_text(path)
    text = joined(pages)
    assert_sections_in_order(text)
    assert_every_page_has_content(reader)
    assert "fit stage has not run" not in text
    # GRF fit: metrics beside the seed's, normalisation and time shift stated
    assert "land01 fitted 1.1 4.5 9.5 14.2" in text or "land01 fitted 1.1 4.5 9.5 14.3" in text
    assert "seed (Pain & Challis 2006) fitted 1.2 5 12 not given" in text
    assert "Normalisation: % of the recorded peak vertical GRF" in text and "land01 0.40 ms" in text
    # Table 5 from the fixture's own simulations, wobbling against rigid with the reduction
    table5 = expected["table5"].set_index(["variant", "joint"])
    knee = [f"{table5.loc[(v, 'knee'), c]:.0f}" for v in ("wobbling", "rigid", "rigid_legs")
            for c in ("peak_torque_n_m", "peak_vertical_jrf_n")]
    assert "knee " + " ".join(knee) + f" {table5.loc[('wobbling', 'knee'), 'torque_reduction_percent']:.1f}" in text
    assert "torque reduction (%)" in text and "wobbling vertical JRF (N)" in text
    # Table 2: the thigh misses the 1 deg criterion by 2.5 deg, and the report says so
    assert "Criterion missed: land01: outside the seed's 1 deg criterion at 40 ms: thigh +2.5 deg" in text
    # Table 4: the model side
    assert "this subject, model 0.7 13, 27 1.4 15" in text or "this subject, model 0.6 13, 27 1.4 15" in text
    # sensitivity and uncertainty: tornado, parameters with SD, the trading pair, what cannot be pinned down
    assert "Change in peak GRF (%)" in text and "Fitted parameters with their uncertainty" in text
    assert f"{FITTED[2]} {FITTED[3]} -0.93" in text
    assert f"{FITTED[4]}: relative SD above 50 %" in text
    assert "Late peak (near 80 ms): The trunk soft tissue alone drives the GRF near 80 ms" in text
    assert "This agrees with the seed" in text and "Trunk share of the late effect: 80 %" in text
    assert f"{FITTED[1]} 5 -> 4" in text
    # motion: a filmstrip image is embedded on the motion page
    motion = next(p for p in reader.pages if "9. Motion" in p.extract_text() and "Stick figure" in p.extract_text())
    assert motion.images, "no filmstrip image on the motion page"


def test_fit_report_reruns_are_byte_identical(with_fit):
    (first, second), _ = with_fit
    assert first.read_bytes() == second.read_bytes()


def test_report_reads_only_declared_inputs(with_fit, tmp_path):
    (path, _), _ = with_fit
    folder = path.parent / "processed" / "synthetic-01"
    declared = [folder / "body_mass.json", folder / "landings.csv"]
    result = report_cli("report", "--subject", path.parent / "raw" / "synthetic-01" / "subject.yaml",
                        "--processed-dir", folder, "--inputs", *declared, "--out", tmp_path / "only.pdf")
    assert result.returncode == 0, result.stderr
    text = joined(pdf_text(tmp_path / "only.pdf")[0])
    # the fit files exist on disk but were not declared: the report must not use them
    assert "Not available: the fit stage has not run for this subject" in text
    assert "Not available: the inertia stage has not run" in text


def test_a_declared_folder_lists_its_files(tmp_path):
    """The fit stage's simulations are one directory() output: declaring the folder
    declares its files (the S01 report once said the fit had not run because of this)."""
    from pipeline.adapters.report import _Folder

    (tmp_path / "fit" / "simulation").mkdir(parents=True)
    for name in ("drop01_wobbling.csv", "drop01_rigid.csv", "notes.txt"):
        (tmp_path / "fit" / "simulation" / name).write_text("x\n")
    declared = _Folder(tmp_path, [tmp_path / "fit" / "simulation"])
    assert [p.name for p in declared.listed("fit/simulation", ".csv")] == ["drop01_rigid.csv", "drop01_wobbling.csv"]
    undeclared = _Folder(tmp_path, [tmp_path / "fit" / "fit.json"])
    assert undeclared.listed("fit/simulation", ".csv") == []


def test_the_two_feet_measurement_reads_as_what_it_is():
    """diagnosis/plates.json in the report: a row per trial and plate, the base's halved error beside the
    two feet's, the first foot's share with its interval, the summed change, and no verdict."""
    from pipeline.report.missing import plate_rows, plates_sentence

    record = {"rms_percent": 6.0, "reduction": 0.25,
              "extension_parameters": {"two_feet": {"first_foot_share": {"value": 0.3, "low": 0.2, "high": 0.4}}},
              "plates": {"DJ1": {"role": "fit", "refit": {"L": 2.0, "R": 2.5}, "base": {"L": 4.0, "R": 5.0}},
                         "DJ2": {"role": "held_out", "refit": {"L": 3.0, "R": 3.5}, "base": {"L": 6.0, "R": 7.0}}}}
    assert plate_rows(record) == [["DJ1", "fit", "L", "4.00", "2.00"], ["DJ1", "fit", "R", "5.00", "2.50"],
                                  ["DJ2", "held-out", "L", "6.00", "3.00"], ["DJ2", "held-out", "R", "7.00", "3.50"]]
    sentence = plates_sentence(record)
    assert "plate L" in sentence and "0.30 of the pads (95 % interval 0.20-0.40)" in sentence
    assert "from 8.00 % to 6.00 %" in sentence and "not a verdict" in sentence and "bound" not in sentence
    record["extension_parameters"]["two_feet"]["first_foot_share"]["value"] = 0.2
    assert "at a bound of its range 0.2-0.8" in plates_sentence(record)
