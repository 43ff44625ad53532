"""The comparisons that stand in for byte identity outside the reference environment can fail."""
from tests.support.reference_env import same_text_table, same_tree, version_mismatches


def test_trees_differ_beyond_the_tolerance_only():
    a = {"peak_grf_n": 13749.617650753375, "side": "left", "items": [1, 2.5]}
    assert same_tree(a, {**a, "peak_grf_n": 13749.617650753296}, rel=1e-9) == []
    assert same_tree(a, {**a, "peak_grf_n": 13749.62}, rel=1e-9) != []
    assert same_tree(a, {**a, "side": "right"}, rel=1e-9) != []
    assert same_tree(a, {**a, "items": [1]}, rel=1e-9) != []


def test_text_tables_allow_one_unit_of_the_last_decimal():
    a = "FREQUENCY\t240\nx\t1.234\t-0.500\n"
    assert same_text_table(a, "FREQUENCY\t240\nx\t1.235\t-0.500\n") == []
    assert same_text_table(a, "FREQUENCY\t240\nx\t1.237\t-0.500\n") != []
    assert same_text_table(a, "FREQUENCY\t120\nx\t1.234\t-0.500\n") != []


def test_a_version_other_than_the_pinned_one_is_reported(tmp_path, monkeypatch):
    import tests.support.reference_env as env
    pins = tmp_path / "constraints.txt"
    pins.write_text("# header\nnumpy==0.0.1\n")
    monkeypatch.setattr(env, "CONSTRAINTS", pins)
    (mismatch,) = version_mismatches()
    assert mismatch.startswith("numpy: pinned 0.0.1, installed ")
