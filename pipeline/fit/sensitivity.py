"""Sensitivity of the peak vertical GRF and of the GRF near 80 ms (the seed's
late peak) to every fitted and a-priori parameter.

Outputs of one wobbling simulation (0-100 ms): ``peak`` = max vertical GRF;
``late`` = mean vertical GRF over 75-85 ms ("near 80 ms": one sample would
ride on whatever ripple is there). Changes in % of the unperturbed value.

* One at a time: each item x 0.8 and x 1.2 (its tied addresses with it).
* Morris elementary effects (SALib; Morris 1991, Campolongo et al. 2007
  mu*): every item within the same +-20 %, 4 levels, ``trajectories``
  trajectories, seeded; mu* and sigma (the spread of the elementary
  effects: interactions and nonlinearity) in % of the unperturbed output.
  It catches what one-at-a-time misses (interactions, non-monotone
  effects); where its ranking differs from the one-at-a-time ranking, both
  are reported.

Items whose value is 0 are left out (+-20 % of zero is no change), and so
are angles (a 20 % change of -175 deg is no perturbation anyone measures)
and the pad law's exponents b and d: with x in metres, x^(1.2 b) is x^b
times x^(0.2 b), a factor 0.06 at 1 cm for b = 3, which changes the units of
a rather than perturbing the pad (the law's form, not a tuned value).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from model import parameter_addresses, parameter_value, simulate_batch, updated
from model.errors import ParameterError
from model.results_table import ground_force_sums

LATE_WINDOW_S = (0.075, 0.085)
STEP_FRACTION = 0.2
MORRIS_LEVELS = 4
DEFAULT_TRAJECTORIES = 10
DEFAULT_SEED = 20060119
_A_PRIORI_FIELDS = ("mass_kg", "moment_of_inertia_kg_m2", "friction.mu", "drop_height_m",
                    "com_velocity_m_per_s[1]")
_NOT_PHYSICS = ("body_mass_kg",)      # body-weight normalisation only


def sensitivity_items(params, free, /) -> list[dict]:
    """[{"address", "tied", "kind"}]: every free parameter (fitted) and every
    a-priori inertia, pad-law and touchdown-velocity value that is not zero."""
    items, taken = [], set()
    for p in free:
        if p.is_time_shift:
            continue
        items.append({"address": p.address, "tied": tuple(p.tied), "kind": "fitted"})
        taken.update((p.address, *p.tied, *p.opposed))
    for address in parameter_addresses(params):
        if address in taken or address in _NOT_PHYSICS or not address.endswith(_A_PRIORI_FIELDS):
            continue
        if float(parameter_value(params, address)) != 0.0:
            items.append({"address": address, "tied": (), "kind": "a_priori"})
    return items


def _outputs(results) -> np.ndarray:
    out = []
    for result in results:
        t, f = result.time_from_touchdown_s, ground_force_sums(result)[1]
        late = (t >= LATE_WINDOW_S[0] - 1e-9) & (t <= LATE_WINDOW_S[1] + 1e-9)
        out.append([np.nanmax(f), np.nanmean(f[late])] if np.all(np.isfinite(result.states)) else [np.nan] * 2)
    return np.array(out)


def _scaled_sets(params, items, factors):
    """One parameter set per row of ``factors`` (n, len(items))."""
    start = {address: float(parameter_value(params, address))
             for item in items for address in (item["address"], *item["tied"])}
    sets = []
    for row in factors:
        values = {}
        for item, factor in zip(items, row):
            for address in (item["address"], *item["tied"]):
                values[address] = start[address] * float(factor)
        try:
            sets.append(updated(params, values=values))
        except ParameterError:
            sets.append(None)
    return sets


def _simulate(sets):
    """(peak, late) [N] per set; NaN for a set the model refused or that did not integrate."""
    good = [i for i, s in enumerate(sets) if s is not None]
    full = np.full((len(sets), 2), np.nan)
    if good:
        full[good] = _outputs(simulate_batch([sets[i] for i in good], duration_s=0.1, output_rate_hz=2400.0,
                                                   forces_only=True))
    return full


def one_at_a_time(params, items, /) -> tuple[np.ndarray, pd.DataFrame]:
    """Baseline (peak, late) [N] and a table of % changes at x0.8 and x1.2."""
    n = len(items)
    factors = np.ones((1 + 2 * n, n))
    for i in range(n):
        factors[1 + 2 * i, i] = 1.0 - STEP_FRACTION
        factors[2 + 2 * i, i] = 1.0 + STEP_FRACTION
    outputs = _simulate(_scaled_sets(params, items, factors))
    base = outputs[0]
    change = 100.0 * (outputs[1:] - base) / base
    table = pd.DataFrame({
        "address": [item["address"] for item in items], "kind": [item["kind"] for item in items],
        "peak_grf_change_percent_minus20": change[0::2, 0], "peak_grf_change_percent_plus20": change[1::2, 0],
        "grf_80ms_change_percent_minus20": change[0::2, 1], "grf_80ms_change_percent_plus20": change[1::2, 1]})
    return base, table


def morris(params, items, /, *, base, trajectories: int = DEFAULT_TRAJECTORIES,
           seed: int = DEFAULT_SEED) -> pd.DataFrame:
    """mu* and sigma [% of the baseline] of peak and late GRF per item (SALib Morris)."""
    from SALib.analyze import morris as analyze
    from SALib.sample import morris as sample

    problem = {"num_vars": len(items), "names": [item["address"] for item in items],
               "bounds": [[1.0 - STEP_FRACTION, 1.0 + STEP_FRACTION]] * len(items)}
    X = sample.sample(problem, trajectories, num_levels=MORRIS_LEVELS, seed=seed)
    Y = _simulate(_scaled_sets(params, items, X))
    Y = np.where(np.isfinite(Y), Y, base)            # a failed run counts as no effect (flagged by the caller)
    out = {"address": problem["names"]}
    for k, output in ((0, "peak"), (1, "80ms")):
        result = analyze.analyze(problem, X, 100.0 * (Y[:, k] - base[k]) / base[k], num_levels=MORRIS_LEVELS,
                                 seed=seed)
        out[f"morris_mu_star_{output}"] = np.asarray(result["mu_star"], dtype=float)
        # sigma, the spread of the elementary effects: large against mu* when an item acts
        # through interactions or nonlinearly (Campolongo, Cariboni & Saltelli 2007)
        out[f"morris_sigma_{output}"] = np.asarray(result["sigma"], dtype=float)
    return pd.DataFrame(out)


def ranked(oat: pd.DataFrame, global_: pd.DataFrame) -> pd.DataFrame:
    """Both tables joined, ranks by the largest effect on either output (1 = largest)."""
    table = oat.merge(global_, on="address")
    oat_effect = table[[c for c in table.columns if "change_percent" in c]].abs().max(axis=1)
    morris_effect = table[["morris_mu_star_peak", "morris_mu_star_80ms"]].max(axis=1)
    table["rank_oat"] = oat_effect.rank(ascending=False, method="min").astype(int)
    table["rank_morris"] = morris_effect.rank(ascending=False, method="min").astype(int)
    return table.sort_values("rank_oat", kind="stable").reset_index(drop=True)


def late_peak_finding(table: pd.DataFrame, /, *, trunk_markers=("trunk_soft", "trunk_coupling")) -> dict:
    """Does the trunk soft tissue alone drive the GRF near 80 ms (the seed's finding)?

    Share of the summed one-at-a-time effect on the late GRF (largest of the
    two steps per item) held by the trunk soft-tissue items; "alone" when that
    share is at least one half and a trunk item ranks first."""
    effect = table[["grf_80ms_change_percent_minus20", "grf_80ms_change_percent_plus20"]].abs().max(axis=1)
    trunk = table["address"].str.startswith(trunk_markers)
    total = float(effect.sum())
    share = float(effect[trunk].sum()) / total if total > 0 else 0.0
    order = effect.sort_values(ascending=False).index
    top = table.loc[order[0], "address"] if len(order) else ""
    top_other = next((table.loc[i, "address"] for i in order if not trunk[i]), "")
    other_effect = float(effect[order].loc[~trunk[order]].iloc[0]) if (~trunk).any() else 0.0
    agrees = share >= 0.5 and bool(trunk[order[0]]) if len(order) else False
    words = (f"The trunk soft tissue ({', '.join(table.loc[trunk, 'address'])}) holds {100 * share:.0f} % of the "
             f"summed one-at-a-time effect (+-20 %) on the GRF near 80 ms; the largest single effect is "
             f"{top} ({float(effect.max()):.1f} %), the largest outside the trunk soft tissue {top_other} "
             f"({other_effect:.1f} %). This model {'agrees' if agrees else 'does not agree'} with the seed that "
             f"the trunk soft tissue alone drives the late peak (criterion: share >= 50 % and a trunk item first).")
    return {"trunk_share_of_late_effect": share, "largest": top, "largest_outside_trunk": top_other,
            "agrees_with_seed": agrees, "finding": words}


def ranking_changes(table: pd.DataFrame, /, *, top: int = 10) -> list[dict]:
    """Items in either method's top ``top`` whose rank differs between the methods."""
    keep = table[(table["rank_oat"] <= top) | (table["rank_morris"] <= top)]
    return [{"address": row.address, "rank_oat": int(row.rank_oat), "rank_morris": int(row.rank_morris)}
            for row in keep.itertuples() if row.rank_oat != row.rank_morris]
