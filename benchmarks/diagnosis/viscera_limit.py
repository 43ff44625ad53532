"""What a visceral mass of S01's kind leaves in the GRF and whether the fit
recovers it: the scored suite's E01 seed without nuisance and with 0.5 N
plate noise, fitted as a subject is, three ways. (It found the rider-angle
bug: docs/diagnosis.md, "Weak or missing".)

1. the base (no viscera): staged fit, then the diagnosis span's refit;
2. the base plus viscera at the truth's own values, fitted the same way from
   the a-priori model (the structure is then exactly the truth's);
3. the fitted base plus the truth's viscera, refitted as the diagnosis refits
   a candidate (pipeline.diagnosis.select.refit, from the fitted base).

For each: the training cost on the fit trial (its GRF and angle part and the
priors' part) and the held-out vertical-GRF RMS error over 0-200 ms [% of
peak]; and, for scale, the base with no viscera in the truth.

    python -m benchmarks.diagnosis.viscera_limit            # about 30 s

Its table, before and after the fix, is in docs/diagnosis.md ("Weak or missing").
"""
from __future__ import annotations

import numpy as np

from benchmarks.diagnosis.cases import build_case
from model import parse_parameters
from model.library import EXTENSIONS
from pipeline.diagnosis import stage
from pipeline.diagnosis.select import held_out_metrics, mean_rms, refit
from pipeline.fit.staged import staged_fit

SEED = 2001                     # the scored suite's E01 (benchmarks/diagnosis/suite.yaml)
VISCERA = {"mass_kg": 8.0, "frequency_hz": 6.0, "damping_ratio": 0.3}       # S01's concealed effect
NOISE_N = 0.5


def _cost_parts(result) -> dict:
    """0.5 |r|^2 of the fit's trials and of its priors."""
    priors = result.residuals["_priors"]
    trials = [a for key, channels in result.residuals.items() if key != "_priors" for a in channels.values()]
    return {"trials": 0.5 * float(sum(a @ a for a in trials)), "priors": 0.5 * float(priors @ priors)}


def _row(label, context, result=None) -> str:
    fit_result = result["fit"] if result else context.base_fit
    params = result["params"] if result else context.base
    held = held_out_metrics(params, context.held_out, objective=context.objective, rate_hz=context.rate_hz)
    parts = _cost_parts(fit_result)
    return (f"| {label} | {fit_result.cost:.3f} | {parts['trials']:.3f} | {parts['priors']:.3f} | "
            f"{mean_rms(held):.3f} |")


def _fitted_context(case, model):
    staged = staged_fit(model, fit_trial=case.trials[0])
    return stage.prepare(model, staged.params, case.trials, fit_trials=[case.trials[0].name],
                         quiet_n=case.flight_noise_n)


def main() -> int:
    lines = ["| fit | training cost | trials | priors | held-out GRF RMS [% peak] |", "|---|---|---|---|---|"]
    clean = build_case({"name": "no-viscera", "seed": SEED, "nuisance": False, "noise_n": NOISE_N})
    lines.append(_row("truth without viscera: base", _fitted_context(clean, clean.model)))
    case = build_case({"name": "viscera", "seed": SEED, "nuisance": False, "noise_n": NOISE_N,
                       "extension": {"viscera": VISCERA}})
    base = _fitted_context(case, case.model)
    lines.append(_row("truth with viscera: base", base))
    with_viscera = parse_parameters(EXTENSIONS["viscera"].apply(case.model.to_mapping(), **VISCERA))
    lines.append(_row("truth with viscera: base + true viscera, fitted from the a-priori model",
                      _fitted_context(case, with_viscera)))
    candidate = refit(base.base, ["viscera"], probes={"viscera": {"values": VISCERA, "size_factor": 1.0}},
                      base_free=base.free, priors=base.priors, fit_trials=base.fit_trials, held_out=base.held_out,
                      objective=base.objective, rate_hz=base.rate_hz, noise_n=NOISE_N)
    lines.append(_row("truth with viscera: fitted base + true viscera, refitted as a candidate", base, candidate))
    fitted = candidate["values"]["viscera"]
    print("\n".join(lines))
    print(f"\nthe candidate refit moves the viscera to {fitted['mass_kg']:.1f} kg, {fitted['frequency_hz']:.1f} Hz, "
          f"damping ratio {fitted['damping_ratio']:.2f} (truth {VISCERA['mass_kg']:.0f} kg, "
          f"{VISCERA['frequency_hz']:.0f} Hz, {VISCERA['damping_ratio']:.1f})")
    return 0


if __name__ == "__main__":
    np.seterr(all="ignore")
    raise SystemExit(main())
