"""S01 as the pipeline measures it, beside the seed's reported numbers.

    .venv/bin/python benchmarks/s01_against_seed.py [--processed processed/S01] [--figure PATH] [--write]

Reads what the workflow made of raw/S01 (``make demo`` first): the landing GRF
in body weights (landing_grf.csv), the Table-2 angles (landings.csv), the
Table-4 soft-tissue rows (softtissue/*.json) and the impact-test peaks
(trials/*/events.json); draws them against Pain & Challis (2006): Figure 2's
peaks (subject 16.4 BW, model 16.2 BW) and its descending shoulder near 80 ms,
Table 2, Table 4 and the Results' impact-test peaks. Prints a Markdown table
and one JSON line. The figure goes to benchmarks/out/s01-against-seed.png (ignored
by git), or with --write to the committed docs/s01-against-seed.png.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
SEED = {
    "peak_bw": {"subject": 16.4, "model": 16.2},
    "shoulder_ms": 80.0,
    "table2": {"touchdown": {"foot": -92, "shank": -175, "thigh": 165, "trunk": -165},
               "40ms": {"foot": -88, "shank": -172, "thigh": 147, "trunk": -149}},
    "table4": {"shank": (1.8, 0.2, [14, 28, 50]), "thigh": (3.2, 0.9, [14, 18])},
    "impact_peak_n": {"shank": (4615, 340), "thigh": (6113, 502)},
}


def measured(processed: Path) -> dict:
    grf = pd.read_csv(processed / "landing_grf.csv")
    landings = pd.read_csv(processed / "landings.csv")
    out = {"grf": grf, "landings": landings, "softtissue": {}, "impact_peak_n": {}}
    for segment in ("shank", "thigh"):
        out["softtissue"][segment] = json.loads((processed / "softtissue" / f"{segment}.json").read_text())
        peaks = [json.loads(p.read_text())["peak_vertical_n"]
                 for p in sorted((processed / "trials").glob(f"{segment}*/events.json"))]
        out["impact_peak_n"][segment] = (float(np.mean(peaks)), float(np.std(peaks, ddof=1)) if len(peaks) > 1 else 0.0)
    return out


def figure(data: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), gridspec_kw={"width_ratios": [1.6, 1, 1]})
    ax = axes[0]
    grf = data["grf"]
    for trial, rows in grf.groupby("trial"):
        ms = rows["time_from_touchdown_s"] * 1000
        keep = (ms >= -5) & (ms <= 150)
        ax.plot(ms[keep], rows["vertical_bw"][keep], lw=1.2, label=f"S01 {trial} (recorded)")
    for who, value, style in (("seed subject", SEED["peak_bw"]["subject"], "--"),
                              ("seed model", SEED["peak_bw"]["model"], ":")):
        ax.axhline(value, color="k", ls=style, lw=0.8, label=f"{who}: peak {value} BW")
    ax.axvspan(70, 90, color="0.85", label="seed: descending shoulder near 80 ms")
    ax.set(xlabel="time from touchdown [ms]", ylabel="vertical GRF [BW]", title="Landing GRF (cf. seed Figure 2)")
    ax.legend(fontsize=8)

    ax = axes[1]
    segments = ["foot", "shank", "thigh", "trunk"]
    landings = data["landings"]
    x = np.arange(len(segments))
    for k, (when, column) in enumerate((("touchdown", "touchdown"), ("40ms", "40ms"))):
        seed = [SEED["table2"][when][s] for s in segments]
        ours = [landings[f"angle_{s}_{column}_deg"].mean() for s in segments]
        # angles near +-180 deg: plot the difference from the seed, the readable quantity
        diff = [(o - s + 180) % 360 - 180 for o, s in zip(ours, seed)]
        ax.bar(x + (k - 0.5) * 0.38, diff, width=0.36, label=f"at {'impact' if k == 0 else '+40 ms'}")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(x, segments)
    ax.set(ylabel="S01 minus seed Table 2 [deg]", title="Segment angles vs seed Table 2")
    ax.legend(fontsize=8)

    ax = axes[2]
    for k, segment in enumerate(("shank", "thigh")):
        row = data["softtissue"][segment]
        mean, sd, freqs = SEED["table4"][segment]
        ax.errorbar([k - 0.1], [mean], yerr=[sd], fmt="ks", label="seed Table 4" if k == 0 else None)
        ax.errorbar([k + 0.1], [row["magnitude_mean_cm"]], yerr=[row["magnitude_sd_cm"] or 0.0], fmt="o",
                    color="C0", label="S01 (measured)" if k == 0 else None)
        ax.annotate(f"seed {', '.join(map(str, freqs))} Hz\nS01 {', '.join(f'{f:g}' for f in row['peak_frequencies_hz'])} Hz",
                    (k, max(mean + sd, row["magnitude_mean_cm"]) + 0.3), ha="center", fontsize=8)
    ax.set_xticks([0, 1], ["shank", "thigh"])
    ax.set(ylabel="soft-tissue magnitude [cm]", title="Impact tests vs seed Table 4", ylim=(0, 5.5), xlim=(-0.6, 1.6))
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--processed", default=str(REPO / "processed" / "S01"))
    parser.add_argument("--figure", default=str(REPO / "benchmarks" / "out" / "s01-against-seed.png"))
    parser.add_argument("--write", action="store_true", help="draw the committed docs/s01-against-seed.png")
    args = parser.parse_args()
    data = measured(Path(args.processed))
    figure(data, REPO / "docs" / "s01-against-seed.png" if args.write else Path(args.figure))
    landings, grf = data["landings"], data["grf"]
    shoulder = {}
    for trial, rows in grf.groupby("trial"):
        late = rows[(rows["time_from_touchdown_s"] > 0.05) & (rows["time_from_touchdown_s"] < 0.15)]
        i = late["vertical_bw"].idxmax()
        shoulder[trial] = (float(late.loc[i, "time_from_touchdown_s"] * 1000), float(late.loc[i, "vertical_bw"]))
    print("| quantity | S01 (measured by the pipeline) | seed |")
    print("|---|---|---|")
    print(f"| peak vertical GRF [BW] | {', '.join(f'{v:.1f}' for v in landings['peak_vertical_bw'])} | 16.4 subject, 16.2 model |")
    print(f"| later peak (50-150 ms) | {', '.join(f'{b:.1f} BW at {t:.0f} ms' for t, b in shoulder.values())} | shoulder near 80 ms |")
    for when, column in (("touchdown", "touchdown"), ("40ms", "40ms")):
        ours = ", ".join(f"{s} {landings[f'angle_{s}_{column}_deg'].mean():.0f}" for s in ("foot", "shank", "thigh", "trunk"))
        seed = ", ".join(f"{s} {v}" for s, v in SEED["table2"][when].items())
        print(f"| angles at {when} [deg] | {ours} | {seed} |")
    for segment in ("shank", "thigh"):
        row = data["softtissue"][segment]
        mean, sd, freqs = SEED["table4"][segment]
        print(f"| {segment} test: magnitude [cm]; peaks [Hz] | {row['magnitude_cm']}; "
              f"{', '.join(f'{f:g}' for f in row['peak_frequencies_hz'])} | {mean} +- {sd}; {', '.join(map(str, freqs))} |")
        m, s = data["impact_peak_n"][segment]
        seed_m, seed_s = SEED["impact_peak_n"][segment]
        print(f"| {segment} test: peak force [N] | {m:.0f} +- {s:.0f} | {seed_m} +- {seed_s} |")
    print(json.dumps({"peak_bw": list(landings["peak_vertical_bw"]), "later_peak": shoulder,
                      "softtissue": {k: {"magnitude_cm": v["magnitude_mean_cm"], "peaks_hz": v["peak_frequencies_hz"]}
                                     for k, v in data["softtissue"].items()},
                      "impact_peak_n": data["impact_peak_n"]}))


if __name__ == "__main__":
    main()
