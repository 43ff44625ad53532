"""The diagnosis benchmark's bookkeeping: records made by other code are never scored together (a
folder reused across versions once mixed old records into a new score); case names never collide
with a subject's; a subset's cases are the full suite's own (same names, same seeds), so its
records are reused; seed ranges never overlap; the progress line's time left."""
import json

import pytest

from benchmarks.diagnosis.__main__ import progress_line
from benchmarks.diagnosis.run import code_fingerprint
from benchmarks.diagnosis.score import load_records
from benchmarks.diagnosis.suite import all_cases, cases, every_case, jobs, load
from model.library import CANDIDATES


def _write(folder, case, arm, code):
    path = folder / "cases" / case / f"{arm}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"code": code}))


def test_records_from_two_versions_of_the_code_are_refused(tmp_path):
    now = code_fingerprint()
    assert now == code_fingerprint() and len(now) == 16
    _write(tmp_path, "dev-null-r01", "method", now)
    _write(tmp_path, "dev-null-r01", "base", now)
    assert set(load_records(tmp_path)["dev-null-r01"]) == {"method", "base"}
    _write(tmp_path, "dev-null-r02", "method", "0" * 16)
    with pytest.raises(SystemExit, match="2 versions of the code"):
        load_records(tmp_path)


def test_case_names_are_unique_and_never_a_subjects_name():
    cases = all_cases()
    assert not {"S01", "S02", "opencap-s5", "pain-challis-2006"} & set(cases)
    assert all(name.split("-")[0] in ("cal", "dev", "fin") for name in cases)
    seeds = [c["seed"] for c in cases.values()]
    assert len(seeds) == len(set(seeds))            # no seed used twice, across kinds and ranges


def test_seed_ranges_do_not_overlap():
    ranges = {}
    for case in all_cases().values():
        ranges.setdefault(case["range"], []).append(case["seed"])
    spans = sorted((min(s), max(s)) for s in ranges.values())
    assert all(a[1] < b[0] for a, b in zip(spans, spans[1:]))


def test_every_subset_is_made_of_the_full_suites_cases():
    """A heel-first subset's cases are the full suite's; a forefoot subset's are the same seeds and
    effects under names of their own, never a heel-first case's name (an entry swept on forefoot
    landings only has no heel-first twin: its seeds are its own)."""
    full = all_cases()
    seeds = {spec["seed"] for spec in full.values()}
    for name, subset in load()["subsets"].items():
        forefoot = subset.get("landing", "heel") == "forefoot"
        for case_name, spec in all_cases(subset=name).items():
            assert (case_name in full) != forefoot
            same = case_name.replace("-ff-", "-") if forefoot else case_name
            if forefoot and set(spec.get("extension") or {}) - set(CANDIDATES["heel"]):
                assert same not in full and spec["seed"] not in seeds
                continue
            assert full[same]["seed"] == spec["seed"]
            assert full[same].get("extension") == spec.get("extension")
            assert spec.get("landing", "heel") == ("forefoot" if forefoot else "heel")
    assert set(all_cases()) < set(every_case())


def test_every_case_with_an_effect_has_an_oracle_arm_and_the_nulls_do_not():
    arms = {}
    for case, arm in jobs(subset="quick", ranges=("development",)):
        arms.setdefault(case, set()).add(arm)
    assert all("method" in a and "oracle" in a for c, a in arms.items() if c.startswith("dev-sweep"))
    assert all(a == {"method"} for c, a in arms.items() if c.startswith("dev-null"))
    # the oracle's null distribution for each extension the scored cases carry (quick: bottoming only)
    assert all(a == {"oracle-heel_pad_bottoming"} for c, a in arms.items() if c.startswith("cal-null"))
    assert len([c for c in arms if c.startswith("cal-null")]) == load()["subsets"]["quick"]["oracle_nulls"]


def test_the_full_suite_has_the_oracle_null_distribution_of_every_library_extension():
    from model.library import EXTENSIONS

    arms = {}
    for case, arm in jobs(ranges=("development",)):
        arms.setdefault(case, set()).add(arm)
    nulls = [a for c, a in arms.items() if c.startswith("cal-null")]
    assert len(nulls) == load()["calibration"]["oracle_nulls"]
    assert all(a == {f"oracle-{e}" for e in EXTENSIONS} for a in nulls)


def test_progress_line_estimates_the_time_left_from_the_pace_so_far():
    assert progress_line(0, 10, 5.0) == "[0/10] jobs done, 0:00:05 elapsed, unknown left"
    assert progress_line(3, 12, 90.0) == "[3/12] jobs done, 0:01:30 elapsed, about 0:04:30 left"


def test_the_calibration_subset_is_the_calibration_nulls_method_arm_alone():
    listed = jobs(subset="calibration", recalibrate=True)
    assert {arm for _, arm in listed} == {"method"}
    model = [case for case, _ in listed if case.startswith("cal-null-")]
    generated = [case for case, _ in listed if case.startswith("cal-gnull-")]
    assert len(model) == load()["calibration"]["nulls"] and len(generated) == load()["calibration"]["generator_nulls"]
    assert len(model) + len(generated) == len(listed)
    assert jobs(subset="calibration") == []         # without --recalibrate there is nothing to run


def test_the_workflow_plans_one_job_per_case_and_arm(tmp_path):
    # a dry run (nothing runs): the quick subset's bases and arms (a generator null among them), as
    # suite.jobs lists them
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    result = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(root / "benchmarks/diagnosis/Snakefile"),
                             "--cores", "1", "-n", "--quiet", "rules", "--config", f"out={tmp_path}", "subset=quick",
                             "ranges=development"], cwd=root, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
    counts = {line.split()[0]: int(line.split()[1]) for line in result.stdout.splitlines()
              if len(line.split()) == 2 and line.split()[1].isdigit()}
    listed = jobs(subset="quick", ranges=("development",))
    assert ("dev-gnull-r01", "method") in listed        # a generator null is planned like any case
    assert counts["arm"] == len(listed) and counts["base"] == len({case for case, _ in listed})


def test_a_range_added_to_a_scored_folder_plans_its_jobs(tmp_path):
    # a folder already scored (results.json present) and a range added: the benchmark's command plans
    # the new range's jobs instead of finding the score up to date (a dry run: nothing runs)
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    (tmp_path / "results.json").write_text("{}")
    result = subprocess.run([sys.executable, "-m", "benchmarks.diagnosis", "--subset", "quick", "--ranges",
                             "development,final", "--out", str(tmp_path), "--cores", "1", "--dry-run"],
                            cwd=root, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-2000:]
    counts = {line.split()[0]: int(line.split()[1]) for line in result.stdout.splitlines()
              if len(line.split()) == 2 and line.split()[1].isdigit()}
    listed = jobs(subset="quick", ranges=("development", "final"))
    assert any(case.startswith("fin-") for case, _ in listed)
    assert counts["arm"] == len(listed)


def test_every_case_landing_is_a_touchdown_its_a_priori_model_can_start_from():
    # fin-sweep-viscera-z1-r1 once drew a first landing whose recorded angles put the a-priori model's
    # metatarsal heads 2 mm under the ground when the heel touches, and its base fit stopped there
    from benchmarks.diagnosis.run import _spec, build
    from model.packed import pack

    case = build(_spec("fin-sweep-viscera-z1-r1"))
    for trial in case.trials:
        pack(case.model.with_initial(trial.initial))        # raises ParameterError if it cannot start


def test_a_forefoot_case_lands_on_the_forefoot_and_records_its_trajectories():
    from benchmarks.diagnosis.cases import MARKER_RATE_HZ, build_case
    from pipeline.fit.staged import StagedOptions, track_fields

    heel = build_case({"name": "h", "seed": 20001, "nuisance": True}, trials=1)
    fore = build_case({"name": "f", "seed": 20001, "nuisance": True, "landing": "forefoot"}, trials=1)
    assert fore.answer["landing"] == "forefoot" and heel.answer["landing"] == "heel"
    trial = fore.trials[0]
    assert trial.initial["first_contact"] == "metatarsal_heads"
    assert -75.0 < trial.initial["angles_deg"]["foot"] < -65.0
    # 240 Hz over the 0.2 s span, every segment; the fit takes them for this landing only
    assert trial.angle_track_time_s.size == int(0.2 * MARKER_RATE_HZ) + 1
    assert sorted(trial.angle_track_deg) == ["foot", "shank", "thigh", "trunk"]
    assert track_fields(fore.trials, StagedOptions(), end_s=0.1) and not track_fields(heel.trials, StagedOptions(),
                                                                                       end_s=0.1)
    # the foot turns onto the heel: flatter by the end of the span than at touchdown
    foot = trial.angle_track_deg["foot"]
    assert foot[-1] < foot[0] - 10.0


def test_a_heel_first_suite_never_sweeps_an_entry_it_does_not_try_and_a_subset_cannot_ask_for_one():
    suite = load()
    assert "stretch_reflex" not in {spec.get("sweep", {}).get("extension") for spec in all_cases().values()}
    assert any(spec.get("sweep", {}).get("extension") == "stretch_reflex"
               for spec in all_cases(subset="forefoot", ranges=("development",)).values())
    suite["subsets"]["quick"] = {**suite["subsets"]["quick"], "extensions": {"stretch_reflex": [10.0]}}
    with pytest.raises(SystemExit, match=r"subsets\.quick\.extensions\.stretch_reflex: expected an entry swept "
                                         r"on heel-first landings"):
        cases("development", subset="quick", suite=suite)
