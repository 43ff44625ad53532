"""The verdict from the candidates' out-of-sample scores, with thresholds
calibrated on null subjects (docs/diagnosis.md, "Thresholds").

Statistics (held-out trials, vertical GRF over the diagnosis span, % of each
trial's recorded peak, averaged over the held-out trials):
* reduction D = 1 - RMS_after / RMS_before of a candidate;
* structure S = the held-out RMS error itself (of the base, or after a
  candidate): how far the fit is from the recording, beyond its ordinary
  misfit when S exceeds the null subjects' level;
* the information criterion with the misfit's own variance and effective
  sample size, on the fit trials (training), reported beside each candidate:
      delta_IC = n_eff ln(RSS_candidate / RSS_base) + k ln(n_eff),
  n_eff = n / tau, tau the misfit's integrated autocorrelation time in
  samples (:func:`correlation_time`, from the base's held-out residuals: the
  base model's own error, on data it was not fitted to), k the parameters
  the candidate adds. The misfit, not the plate noise, is the error a model
  of this kind makes (a BIC with the noise, 25 times smaller, passed every
  candidate that lowered its training error at all); with n_eff a correlated
  residual of 241 samples counts as the dozen independent ones it is. It is
  not a gate: on the benchmark's development seeds, requiring delta_IC < 0
  named 16 in-library cases of 72 right instead of 21 and left the null
  false positives at 6 of 50 instead of 7 (docs/diagnosis.md).

Rule:
1. a candidate is *accepted* when D exceeds its reduction threshold (one per
   extension, calibrated on the nulls: extensions differ in how much of the
   base's ordinary misfit they can take up);
2. the best accepted single extension (largest D over its threshold) is the
   finding. When what it leaves, S_after, exceeds the structure threshold,
   the pair is tried: considered only when one of its two singles reduces the
   error by at least half its threshold (a pair of extensions that do nothing
   alone is flexibility, not evidence), it is the finding when it beats the
   best single's D by the pair threshold and it leaves S_after
   within the threshold; otherwise the single stays the finding, with the
   structure it leaves reported (``remaining_structure``): something else
   may be missing as well;
3. with no accepted single, the pair by the same test;
4. otherwise ``unexplained`` when the base residual's S exceeds the
   structure threshold and the residual is not white (Ljung-Box p < 0.01 on
   the noise-normalised residual): a structured residual beyond the ordinary
   misfit that no library entry reduces beyond its threshold. At 1200 Hz
   every residual of the benchmark's records is far from white (p < 1e-3);
   the test matters for a short, coarse record (100 Hz: a dozen samples over
   the impact), whose residual can be indistinguishable from noise;
5. otherwise ``nothing_missing``.
"""
from __future__ import annotations

import math

import numpy as np

WHITENESS_P = 0.01


def reduction_thresholds(thresholds: dict):
    """The per-extension thresholds when the calibration has them, else the pooled one."""
    return thresholds.get("reduction_thresholds") or thresholds["reduction_threshold"]


def correlation_time(residual) -> float:
    """The integrated autocorrelation time [samples] of one residual series: 1 + 2 sum of its
    autocorrelations up to the first that is not positive (1 for white noise; a smooth misfit
    sampled finely, tens)."""
    x = np.asarray(residual, float)
    x = x - x.mean()
    n = x.size
    if n < 3 or not np.any(x):
        return 1.0
    spectrum = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(spectrum * np.conj(spectrum))[:n]
    acf = acf / acf[0]
    stop = np.flatnonzero(acf[1:] <= 0)
    last = int(stop[0]) + 1 if stop.size else n
    return float(1.0 + 2.0 * acf[1:last].sum())


def effective_samples(base: dict) -> float:
    """n_eff of the base's training residual: its sample count over the mean correlation time of
    the base's held-out residual series (base["series"]); at least 1."""
    n = float(base["bic"]["n"])
    series = [s["residual_n"] for s in (base.get("series") or {}).values()]
    tau = float(np.mean([correlation_time(s) for s in series])) if series else 1.0
    return max(1.0, n / max(tau, 1.0))


def delta_ic(candidate: dict, base: dict) -> float:
    """The change of the misfit information criterion (module docstring); negative: better. The
    RSS ratio is read from the records' chi2 (both over the same samples and noise, which cancels)."""
    ratio = candidate["bic"]["chi2"] / base["bic"]["chi2"] if base["bic"]["chi2"] > 0 else 1.0
    n_eff = effective_samples(base)
    return float(n_eff * math.log(max(ratio, 1e-300)) + candidate["k_added"] * math.log(n_eff))


def threshold_of(candidate: dict, reduction_threshold) -> float:
    """The candidate's reduction threshold: one number for every candidate, or a mapping by
    extension name (a pair under "pair"), calibrated per extension (docs/diagnosis.md). An entry
    the mapping has no threshold for (a candidate of this landing only, judged by thresholds
    calibrated on another) cannot be accepted: infinity."""
    if isinstance(reduction_threshold, (int, float)):
        return float(reduction_threshold)
    key = candidate["names"][0] if len(candidate["names"]) == 1 else "pair"
    return float(reduction_threshold.get(key, math.inf))


def accepted(candidate: dict, *, reduction_threshold) -> bool:
    return candidate["reduction"] > threshold_of(candidate, reduction_threshold)


def _pair_explains(pair, best_single: float, best_margin: float, *, reduction_threshold,
                   structure_threshold: float) -> bool:
    return (pair is not None and best_margin > 0.5
            and pair["reduction"] - best_single > threshold_of(pair, reduction_threshold)
            and pair["structure_after"] <= structure_threshold)


def decide(base: dict, singles: list, pair: dict | None, /, *, reduction_threshold,
           structure_threshold: float, whiteness_p: float) -> dict:
    """{"verdict", "chosen" (candidate or None), "remaining_structure"
    (bool: the finding leaves more than the ordinary misfit), "reason"}.

    base: {"structure"}; singles, pair: {"names", "reduction", "structure_after"}; reduction_threshold: a number, or {extension name: threshold, "pair":
    threshold}. Candidates compete by their reduction over their own threshold."""
    margin = lambda c: c["reduction"] / threshold_of(c, reduction_threshold)      # noqa: E731
    ok = sorted([c for c in singles if accepted(c, reduction_threshold=reduction_threshold)],
                key=lambda c: -margin(c))
    best_single = max((c["reduction"] for c in singles), default=0.0)
    best_margin = max((margin(c) for c in singles), default=0.0)
    pair_explains = _pair_explains(pair, best_single, best_margin, reduction_threshold=reduction_threshold,
                                   structure_threshold=structure_threshold)
    if ok and ok[0]["structure_after"] <= structure_threshold:
        return {"verdict": "extension_found", "chosen": ok[0], "remaining_structure": False,
                "reason": "the best single extension reduces the held-out error beyond its threshold and leaves "
                          "no more than the ordinary misfit"}
    if pair_explains:
        return {"verdict": "extension_found", "chosen": pair, "remaining_structure": False,
                "reason": "no single extension explains the residual; the pair does"}
    if ok:
        return {"verdict": "extension_found", "chosen": ok[0], "remaining_structure": True,
                "reason": "the best single extension reduces the held-out error beyond its threshold, but leaves "
                          "more than the ordinary misfit: something else may be missing as well"}
    if base["structure"] > structure_threshold and whiteness_p < WHITENESS_P:
        return {"verdict": "unexplained", "chosen": None, "remaining_structure": True,
                "reason": "a residual beyond the ordinary misfit remains that no library extension (or pair) "
                          "reduces beyond its threshold"}
    return {"verdict": "nothing_missing", "chosen": None, "remaining_structure": False,
            "reason": "the residual is within the base model's ordinary misfit (or cannot be told from noise) and "
                      "no extension reduces the held-out error beyond its threshold"}
