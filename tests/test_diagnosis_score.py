"""The score test's algebra with truth known (plain vectors): a response the base can absorb is no
evidence; a residual made of an unabsorbable response is explained in full, with its size."""
from __future__ import annotations

import numpy as np
import pytest

from pipeline.diagnosis.probe import projector, score, signature_match


def _setup(seed=0, n=300, k=6):
    rng = np.random.default_rng(seed)
    jacobian = rng.normal(size=(n, k))
    return rng, jacobian, projector(jacobian)


def test_an_unabsorbable_response_explains_its_residual_with_its_size():
    rng, jacobian, project = _setup()
    response = rng.normal(size=300)
    d_perp = project(response)
    residual = -2.5 * d_perp + 1e-3 * project(rng.normal(size=300))   # engine residual: model - recorded
    out = score(residual, response, project)
    assert out["score"] == pytest.approx(1.0, abs=1e-4)
    assert out["size_factor"] == pytest.approx(2.5, rel=1e-3)


def test_a_response_the_base_can_absorb_is_no_evidence():
    rng, jacobian, project = _setup(1)
    response = jacobian @ rng.normal(size=6)          # inside the base fit's column space
    residual = project(rng.normal(size=300))
    out = score(residual, response, project)
    assert out["absorbed"] == pytest.approx(1.0, abs=1e-9)
    assert out["score"] == pytest.approx(0.0, abs=1e-6)


def test_the_wrong_sign_scores_zero():
    rng, _, project = _setup(2)
    response = rng.normal(size=300)
    out = score(+1.0 * project(response), response, project)   # the extension would need a negative size
    assert out["size_factor"] < 0 and out["score"] == 0.0


def test_score_is_the_explained_share_of_a_mixed_residual():
    rng, _, project = _setup(3)
    d = project(rng.normal(size=300))
    other = project(rng.normal(size=300))
    other -= d * (other @ d) / (d @ d)               # orthogonal to d
    residual = -d / np.linalg.norm(d) - other / np.linalg.norm(other)      # half of the sum of squares each
    assert score(residual, d, project)["score"] == pytest.approx(0.5, abs=1e-9)


def test_signature_match():
    a = {"sign": 1, "window_start_s": 0.00, "window_end_s": 0.02, "frequency_hz": None}
    assert signature_match(a, dict(a)) == 1.0
    assert signature_match(a, {**a, "sign": -1}) == 0.5
    assert signature_match(a, {**a, "window_start_s": 0.01, "window_end_s": 0.03}) == pytest.approx(1 / 3)
    assert signature_match(a, {**a, "frequency_hz": 20.0}) == 0.5
    assert signature_match(a, {"sign": 0}) == 0.0
