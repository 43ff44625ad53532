"""The benchmark's resume rule: a stored case is kept only when the code that wrote it is the
code running now (a folder reused across versions once mixed old records into a new score)."""
import json

from benchmarks.diagnosis.run import _resumable, code_fingerprint


def test_a_record_from_other_code_is_run_again(tmp_path):
    now = code_fingerprint()
    assert now == code_fingerprint() and len(now) == 16
    same, other, old, broken = (tmp_path / f"{n}.json" for n in ("same", "other", "old", "broken"))
    same.write_text(json.dumps({"code": now}))
    other.write_text(json.dumps({"code": "0" * 16}))
    old.write_text(json.dumps({"spec": {}}))            # written before records carried the code
    broken.write_text("{")
    assert _resumable(same, now)
    assert not any(_resumable(p, now) for p in (other, old, broken, tmp_path / "missing.json"))
