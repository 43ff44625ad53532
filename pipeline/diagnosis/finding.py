"""The finding in words, generated from the analysis (numbers with units):
where the mismatch lies, what it looks like, what explains it and by how
much the fit improves out of sample."""
from __future__ import annotations

FEATURE_WORDS = {
    "heel_compression_m": "heel-pad compression", "heel_compression_m2": "heel-pad compression squared",
    "heel_compression_m3": "heel-pad compression cubed", "heel_compression_rate_m_per_s": "heel-pad compression rate",
    "forefoot_height_m": "the forefoot's height above the ground", "time_since_touchdown_s": "time since touchdown",
}


def feature_words(name: str) -> str:
    if name in FEATURE_WORDS:
        return FEATURE_WORDS[name]
    if name.endswith("_displacement_m3"):
        return f"{name[:-len('_displacement_m3')].replace('_', ' ')} displacement cubed"
    if name.endswith("_displacement_m"):
        return f"{name[:-len('_displacement_m')].replace('_', ' ')} displacement"
    if name.endswith("_angular_velocity_rad_per_s"):
        return f"{name[:-len('_angular_velocity_rad_per_s')]} angular velocity"
    return name.replace("_", " ")


# values the refit does not fit (pipeline/diagnosis/candidates.py: a rider's mass is set at the score
# test's linearised estimate), said so beside the number
NOT_REFITTED = {"viscera": ("mass_kg",), "arm_mass": ("mass_kg",)}


def _values_text(name: str, values: dict) -> str:
    units = {"mass_kg": ("kg", 1, "{:.1f}"), "frequency_hz": ("Hz", 1, "{:.1f}"), "damping_ratio": ("damping ratio", 1, "{:.2f}"),
             "delay_s": ("ms delay", 1000, "{:.0f}"), "at_touchdown_fraction": ("at touchdown", 100, "{:.0f} %"),
             "stiffness_n_per_m2": ("N/m^2", 1, "{:.3g}"), "onset_fraction": ("of the pad thickness", 100, "{:.0f} %"),
             "fraction": ("softer unloading", 100, "{:.0f} %"), "rate_scale_m_per_s": ("m/s rate scale", 1, "{:.3g}"),
             "stiffening": ("x the linear force at 2 cm", 1, "{:.2f}"),
             "response_time_s": ("Hz plate resonance", None, None), "amplifier_cutoff_ratio": ("x resonance amplifier cutoff", 1, "{:.2f}")}
    parts = []
    for key, value in values.items():
        unit, factor, fmt = units.get(key, (key, 1, "{:.3g}"))
        if key == "response_time_s":
            parts.append(f"{1.0 / (2 * 3.141592653589793 * value):.0f} Hz plate resonance")
        elif unit == "damping ratio":
            parts.append(f"damping ratio {value:.2f}")
        elif fmt.endswith("%"):
            parts.append(f"{fmt.format(value * factor)} {unit}")
        else:
            parts.append(f"{fmt.format(value * factor)} {unit}")
        if key in NOT_REFITTED.get(name, ()):
            parts[-1] += " (the score test's estimate, not refitted)"
    return f"{name} ({', '.join(parts)})"


def mismatch_sentence(mismatch: dict) -> str:
    sign = mismatch["sign"]
    word = "exceeds" if sign > 0 else "falls below"
    # the location is the fitted landing's residual, the RMS quoted beside it the held-out landings':
    # name the landing, so the two are not read as one
    where = f"On {mismatch['trial']}, the fitted landing, the" if mismatch.get("trial") else "The"
    text = (f"{where} recorded vertical GRF {word} the model by up to {abs(mismatch['peak_bw']):.2f} BW between "
            f"{1000 * mismatch['start_s']:.0f} and {1000 * mismatch['end_s']:.0f} ms")
    if mismatch.get("held_out_rms_percent") is not None:
        text += (f" (held-out RMS error {mismatch['held_out_rms_percent']:.1f} % of the peak over "
                 f"0-{1000 * mismatch['span_s']:.0f} ms).")
    else:   # one landing: only the fitted landing's own error exists, and it is said to be in sample
        text += (f" (in-sample RMS error {mismatch['in_sample_rms_percent']:.1f} % of the peak over "
                 f"0-{1000 * mismatch['span_s']:.0f} ms on the fitted landing; no landing was held out).")
    if mismatch.get("frequency_hz"):
        text += f" The residual oscillates at about {mismatch['frequency_hz']:.0f} Hz"
    else:
        text += " The residual does not oscillate within the window (a shift or a single bump)"
    feature = mismatch.get("feature")
    if feature and abs(feature["r"]) >= 0.5:
        text += f" and correlates with {feature_words(feature['feature'])} (r = {feature['r']:.2f})."
    else:
        text += "."
    return text


def _threshold_text(thresholds: dict) -> str:
    per = thresholds.get("reduction_thresholds")
    if per:
        # a threshold of 100 % or more cannot be passed (no refit removes more than the whole error):
        # said in words, never printed as a reachable range
        reachable = [v for k, v in per.items() if k != "pair" and v < 1.0]
        unreachable = sorted(k for k, v in per.items() if k != "pair" and v >= 1.0)
        text = "none below 100 %"
        if reachable:
            low, high = f"{100 * min(reachable):.0f}", f"{100 * max(reachable):.0f}"
            text = f"{low} %" if low == high else f"{low}-{high} %"
        if unreachable:
            text += (f"; {', '.join(unreachable)} cannot be told from the ordinary misfit, its calibrated "
                     f"threshold being 100 % or more")
        return text
    return f"{100 * thresholds['reduction_threshold']:.0f} %"


def finding(verdict: dict, mismatch: dict, base: dict, *, thresholds: dict) -> str:
    """The sentence(s) for diagnosis.json and the report."""
    where = mismatch_sentence(mismatch)
    kind = verdict["verdict"]
    if kind == "extension_found":
        c = verdict["chosen"]
        names = " plus ".join(_values_text(n, c["values"][n]) for n in c["names"])
        verb = "explain" if len(c["names"]) > 1 else "explains"
        if verdict.get("remaining_structure"):
            verb = "reduce" if len(c["names"]) > 1 else "reduces"
        text = (f"{where} {names} {verb} it: held-out RMS error over 0-{1000 * mismatch['span_s']:.0f} ms falls from "
                f"{base['rms_percent']:.1f} % to {c['rms_percent']:.1f} % of the peak (40-100 ms: "
                f"{base['rms_late_percent']:.1f} % to {c['rms_late_percent']:.1f} %), the peak GRF error from "
                f"{abs(base['peak_percent']):.1f} % to {abs(c['peak_percent']):.1f} %, and the information criterion "
                f"(misfit variance, effective sample size) changes by {c['delta_ic']:+.1f} (negative: better).")
        if verdict.get("remaining_structure"):
            text += (f" What it leaves ({c['rms_percent']:.1f} %) is still above the ordinary misfit "
                     f"({thresholds['structure_threshold_percent']:.1f} % RMS, calibrated on null subjects): something "
                     "else may be missing as well.")
        return text
    if kind == "unexplained":
        return (f"{where} No extension in the library explains it: the held-out error "
                f"({base['rms_percent']:.1f} % RMS of the peak) is above the ordinary misfit "
                f"({thresholds['structure_threshold_percent']:.1f} %, calibrated on null subjects) and no library "
                f"extension lowers it by more than its own calibrated threshold ({_threshold_text(thresholds)}). "
                "Physics outside the library is the likely cause.")
    structure = thresholds["structure_threshold_percent"]
    if base["rms_percent"] <= structure:
        misfit = f"is within the base model's ordinary misfit ({structure:.1f} %, calibrated on null subjects)"
    else:       # above the misfit, but the residual is indistinguishable from noise (decide.WHITENESS_P)
        misfit = (f"exceeds the base model's ordinary misfit ({structure:.1f} %, calibrated on null subjects) but its "
                  f"residual cannot be told from noise (whiteness p = {base.get('whiteness_p', float('nan')):.2g})")
    return (f"Nothing detectable is missing: the held-out RMS error ({base['rms_percent']:.1f} % of the peak over "
            f"0-{1000 * mismatch['span_s']:.0f} ms) {misfit}, and no library extension lowers it by more than its "
            f"own calibrated threshold ({_threshold_text(thresholds)}).")


def bounds_sentence(at_bounds: list) -> str:
    """' The base fit put ... at the upper bound of its a-priori range (...)': said after the finding
    (empty when no parameter sits at a bound)."""
    if not at_bounds:
        return ""
    items = "; ".join(f"{b['address']} at the {b['bound']} bound ({b['limit']:.3g})" for b in at_bounds)
    return (f" The base fit put {len(at_bounds)} parameter{'s' if len(at_bounds) > 1 else ''} at a bound of the "
            f"a-priori range: {items}. The subject may lie outside that range: a mismatch there can be a prior that "
            "does not fit this subject rather than missing physics.")


def options_sentence(changed: list) -> str:
    """' The fit options differ from ...': said last when the run's fit options (config keys) are not
    the ones the thresholds were calibrated with (empty when they are)."""
    if not changed:
        return ""
    return (f" This run's {', '.join(changed)} differ{'s' if len(changed) == 1 else ''} from the defaults the "
            "thresholds were calibrated with (benchmarks/diagnosis): the base and every refit search another "
            "space, so the calibrated false-positive rate may not hold.")


def widened_sentence(widened_base: dict | None, base: dict, /, *, structure_threshold: float) -> str:
    """' Refitted with those ranges widened (...), the held-out error goes from A to B %...': said after
    bounds_sentence (empty when no parameter was at a bound)."""
    if widened_base is None:
        return ""
    ranges = "; ".join(f"{p['address']} {p['lower']:.3g} to {p['upper']:.3g}, fitted {p['value']:.3g}"
                       + (f" (at the {p['at_bound']} bound again)" if p["at_bound"] else "")
                       for p in widened_base["parameters"])
    text = (f" Refitted with those ranges widened ({ranges}), the base's held-out RMS error goes from "
            f"{base['rms_percent']:.1f} % to {widened_base['rms_percent']:.1f} % of the peak")
    if widened_base["rms_percent"] <= structure_threshold:
        return text + (f", within the ordinary misfit ({structure_threshold:.1f} %): the a-priori range did not fit "
                       "this subject, and no physics needs to be missing.")
    return text + (f", above the ordinary misfit ({structure_threshold:.1f} %): a wider prior alone does not explain "
                   "the mismatch.")


REMEDY = "record at least two landings of the same task (one is fitted, the others test it out of sample)"


def insufficient_finding(mismatch: dict, ranked: list, /, *, top: int) -> str:
    """The sentence for ``insufficient_data`` (one landing): where the residual lies, the score
    test's highest-ranked extensions as a clue (not a finding: none was tested out of sample) and
    what to record."""
    # a score that rounds to 0.00 is no clue: left out rather than printed as "(0.00)"
    scored = [r for r in ranked if round(r["score"], 2) > 0][:top]
    if scored:
        names = [f"{r['name']} ({r['score']:.2f})" for r in scored]
        listed = names[0] if len(names) == 1 else f"{', '.join(names[:-1])} and {names[-1]}"
        clue = (f"The score test (the linearised share of the residual an extension could explain) ranks {listed} "
                "highest: a clue to what may be missing, not a finding, since with one landing no candidate can be "
                "tested out of sample.")
    else:
        clue = "The score test gives no library extension a positive score on the fitted landing."
    return (f"{mismatch_sentence(mismatch)} {clue} Insufficient data to decide: {REMEDY}.")


def with_caution(text: str, caution: str | None) -> str:
    """The finding, followed by what may explain the mismatch outside the model
    (a suspected force calibration error): said, never hidden in a log."""
    if not caution:
        return text
    return f"{text} Caution: {caution}; the mismatch may lie in the recording, not in the physics."
