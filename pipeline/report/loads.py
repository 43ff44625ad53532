"""Section 7, loads: the seed's Table 5 (peak joint torques and vertical joint
reaction forces), wobbling against rigid and rigid-legs, with the % reduction,
and the torques and vertical joint reaction forces over the landing, the three
variants on one axis per joint."""
from __future__ import annotations

import numpy as np

from pipeline.report import fmt
from pipeline.report.data import JOINTS, SEED, VARIANTS, SubjectData
from pipeline.report.grf import LABEL, VARIANT_STYLE

TITLE = "Joint loads (Table 5)"


def table5_rows(table5) -> list:
    rows = []
    by = table5.set_index(["variant", "joint"])
    for joint in JOINTS:
        row = [joint]
        for variant in VARIANTS:
            if (variant, joint) in by.index:
                entry = by.loc[(variant, joint)]
                row += [fmt.num(entry["peak_torque_n_m"], 0), fmt.num(entry["peak_vertical_jrf_n"], 0)]
            else:
                row += [fmt.MISSING, fmt.MISSING]
        row += [fmt.num(reduction(by, joint, "torque_reduction_percent"), 1),
                fmt.num(reduction(by, joint, "jrf_reduction_percent"), 1)]
        rows.append(row)
    return rows


def reduction(by, joint, column):
    """The % reduction of one joint: on whichever of its wobbling or rigid rows carries it."""
    for variant in ("wobbling", "rigid"):
        if (variant, joint) in by.index and fmt.ok(by.loc[(variant, joint), column]):
            return float(by.loc[(variant, joint), column])
    return None


def seed_rows() -> list:
    rows = []
    for joint in JOINTS:
        wt, wf, rt, rf = SEED["table5"][joint]
        rows.append((joint, fmt.num(wt, 0), fmt.num(wf, 0), fmt.num(rt, 0), fmt.num(rf, 0),
                     fmt.num(100 * (abs(rt) - abs(wt)) / abs(rt), 1), fmt.num(100 * (rf - wf) / rf, 1)))
    return rows


LOAD_COLUMNS = (("torque_{joint}_n_m", "torque (N m)"), ("jrf_{joint}_y_n", "vertical JRF (N)"))


def time_series_axes(axes, simulations: dict, /) -> int:
    """Joint torque (left column) and vertical joint reaction force (right) of each joint (rows:
    ankle, knee, hip) against time from the model's contact [ms], one line per variant;
    ``simulations``: variant -> simulation table (docs/glossary.md columns). Returns the lines drawn."""
    drawn = 0
    for row, joint in enumerate(JOINTS):
        for col, (template, unit) in enumerate(LOAD_COLUMNS):
            panel, column = axes[len(LOAD_COLUMNS) * row + col], template.format(joint=joint)
            for k, variant in enumerate(VARIANTS):
                table = simulations.get(variant)
                if table is None or column not in table:
                    continue
                panel.plot(1e3 * table["time_from_touchdown_s"].to_numpy(), table[column].to_numpy(),
                           color=f"C{k}", label=LABEL[variant], **VARIANT_STYLE[variant])
                drawn += 1
            panel.axhline(0.0, color="0.5", lw=0.5)
            panel.set_ylabel(f"{joint} {unit}")
            if row == len(JOINTS) - 1:
                panel.set_xlabel("Time from model contact (ms)")
            else:
                panel.tick_params(labelbottom=False)    # one time axis per column, labelled below
    axes[0].legend()
    return drawn


def add(doc, subject: SubjectData, run) -> list:
    doc.section(7, TITLE)
    fit = subject.fit
    if fit is None or fit.table5 is None:
        doc.notice("the fit stage has not run for this subject (fit/table5.csv absent): no joint torques or joint "
                   "reaction forces from the wobbling, rigid and rigid-legs models. The seed's Table 5 follows for "
                   "reference.")
        doc.table(["joint", "wobbling torque (N m)", "wobbling vertical force (N)", "rigid torque (N m)",
                   "rigid vertical force (N)", "torque reduction (%)", "force reduction (%)"], seed_rows(),
                  title="Seed (Pain & Challis 2006) Table 5")
        return ["joint loads (fit/table5.csv): the fit stage has not run"]
    table5 = fit.table5
    doc.table(["joint", "wobbling torque (N m)", "wobbling vertical JRF (N)", "rigid torque (N m)",
               "rigid vertical JRF (N)", "rigid legs torque (N m)", "rigid legs vertical JRF (N)",
               "torque reduction (%)", "JRF reduction (%)"], table5_rows(table5),
              title=f"This subject ({(fit.summary or {}).get('fit_trial', 'fitted trial')}, fitted parameters)",
              note="Peak joint torque (signed, clockwise positive on the distal segment) and peak vertical joint "
                   "reaction force (proximal on distal segment) over the simulated landing; the three variants use "
                   "the same parameters. Reduction: (rigid - wobbling) / rigid, by the wobbling masses.")
    doc.table(["joint", "wobbling torque (N m)", "wobbling vertical force (N)", "rigid torque (N m)",
               "rigid vertical force (N)", "torque reduction (%)", "force reduction (%)"], seed_rows(),
              title="Seed (Pain & Challis 2006) Table 5, reductions computed from it")
    fit_trial = (fit.summary or {}).get("fit_trial")
    simulations = {variant: table for (trial, variant), table in fit.simulations.items() if trial == fit_trial}
    if not simulations:
        doc.notice(f"the fit stage wrote no simulation of the fitted trial ({fit_trial or 'not named in fit.json'}) "
                   "under fit/simulation/: no joint loads over time.")
        return ["joint loads over time (fit/simulation/): no simulation of the fitted trial"]
    axes = doc.figure(6.6, nrows=len(JOINTS), ncols=len(LOAD_COLUMNS), hspace_in=0.45, sharex=True, caption=(
        f"Joint torques (left; clockwise positive on the distal segment) and vertical joint reaction forces (right; "
        f"proximal on distal segment) over {fit_trial}'s simulated landing, wobbling against rigid and rigid legs "
        "with the same fitted parameters. Look for the rigid curves' higher, earlier and narrower peaks in the first "
        "tens of ms (the seed: up to nearly 50 % lower with wobbling masses), for where rigid legs alone already "
        "recover most of the difference, and for what follows the peak: the wobbling masses' later load."))
    time_series_axes(axes, simulations)
    return []
