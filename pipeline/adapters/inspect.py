"""``python -m pipeline inspect FILE``: what a recording holds, for a person."""
from __future__ import annotations

import warnings

import numpy as np

from pipeline.errors import InputError
from pipeline.readers.mot import guess_plates
from pipeline.settings import CONTACT_THRESHOLD_N
from pipeline.signal import nonfinite_where


def _duration(time_s) -> float:
    return float(time_s[-1] - time_s[0]) if len(time_s) > 1 else 0.0


def _span(time_s, present) -> str:
    """First and last time [s] at which ``present`` (n,) is true."""
    rows = np.flatnonzero(present)
    return f"{time_s[rows[0]]:.3f}-{time_s[rows[-1]]:.3f} s" if len(rows) else "never"


def _marker_lines(markers, *, all_labels=False) -> list[str]:
    n_frames, n_labels = markers.positions_m.shape[:2]
    lines = [f"markers: {n_labels} labels, {n_frames} frames at {markers.rate_hz:.6g} Hz "
             f"({_duration(markers.time_s):.3f} s)"]
    if n_labels:
        present = np.all(np.isfinite(markers.positions_m), axis=2)          # (n, m)
        with_gaps = [label for label, column in zip(markers.labels, present.T) if not column.all()]
        lines.append(f"  markers present: {_span(markers.time_s, present.any(axis=1))} "
                     f"(all of them: {_span(markers.time_s, present.all(axis=1))})")
        if all_labels:
            lines.append("  labels (first-last sample present, share of frames present):")
            lines += [f"    {label}: {_span(markers.time_s, column)}, {100 * column.mean():.0f} %"
                      for label, column in zip(markers.labels, present.T)]
        else:
            shown = ", ".join(markers.labels[:12]) + (f" ... ({n_labels - 12} more: --labels lists all)"
                                                       if n_labels > 12 else "")
            lines.append(f"  labels: {shown}")
        if with_gaps:
            lines.append(f"  gaps: {len(with_gaps)} of {n_labels} markers have missing samples "
                         f"({100 * (~present).mean():.1f} % of all samples missing)")
        else:
            lines.append("  gaps: none")
    return lines


def _plate_lines(forces, threshold_n, notes=()) -> list[str]:
    from pipeline.forces import detect_contact, loaded_start, rate_resolution

    up = forces.vertical_axis
    lines = [f"force plates: {len(forces.plates)} ({', '.join(p.name for p in forces.plates)}) at "
             f"{forces.rate_hz:.6g} Hz ({_duration(forces.time_s):.3f} s), vertical = lab {'xyz'[up]}"]
    signs = [note for note in notes if note.startswith("force sign")]
    if signs:
        lines.append(f"  {signs[0]}")
    lines += [f"  {note}" for note in notes if note.startswith("plate ")]       # each plate's columns
    rate = rate_resolution(forces.rate_hz)
    lines.append(f"  warning: force rate: {rate['message']}" if not rate["resolves_impact"] else
                 f"  force rate: resolves an impact rising in {1e3 * rate['impact_rise_time_s']:g} ms "
                 f"(peak at most {100 * rate['peak_shortfall_max']:.1f} % low)")
    bad = [f"{plate.name} f{axis}: {where}" for plate in forces.plates for i, axis in enumerate("xyz")
           if (where := nonfinite_where(plate.force_n[:, i], forces.time_s))]
    vertical = sum(plate.force_n[:, up] for plate in forces.plates)
    finite = np.isfinite(vertical)
    if not finite.any():
        return lines + ["  vertical force: no valid samples"]
    peak = int(np.nanargmax(vertical))
    lines.append(f"  peak vertical force (plates summed): {vertical[peak]:.1f} N at {forces.time_s[peak]:.4f} s")
    if bad:
        # a touchdown found around NaN samples would be wrong: say where they are instead
        return lines + [f"  bad samples: {item}" for item in bad] + [
            "  touchdown: not sought (the pipeline refuses non-finite force samples)"]
    try:
        contact = detect_contact(vertical, time_s=forces.time_s, threshold_n=threshold_n)
        lines.append(f"  touchdown (first rise above {threshold_n:g} N after flight): {contact.touchdown_s:.4f} s")
        start = loaded_start(vertical, time_s=forces.time_s, contact=contact)
        if start:
            lines.append(f"  warning: {start}")
    except InputError:
        lines.append(f"  touchdown: none found (no rise above {threshold_n:g} N after a flight phase)")
    return lines


def inspect_text(recording, /, *, threshold_n=CONTACT_THRESHOLD_N, all_labels=False) -> str:
    """A readable summary of a :class:`~pipeline.recording.Recording`;
    ``all_labels`` lists every marker label with the span it is present."""
    p = recording.provenance
    lines = [f"file: {p.path}", f"format: {p.format}", f"sha256: {p.sha256}"]
    if p.original_units:
        lines.append("original units: " + ", ".join(f"{k} {v}" for k, v in sorted(p.original_units.items())))
    if recording.markers is not None:
        lines += _marker_lines(recording.markers, all_labels=all_labels)
    if recording.forces is not None and recording.forces.plates:
        lines += _plate_lines(recording.forces, threshold_n, p.notes)
    if recording.analog:
        names = sorted(recording.analog)
        loose = guess_plates(list(recording.analog))[1] if p.format == "mot" and not recording.forces else ()
        if loose:
            lines.append(f"force plates: none; {len(loose)} columns look like forces but match no plate naming "
                         f"({', '.join(loose)}): an ExternalLoads .xml or a plates: mapping declares them")
        lines.append(f"other channels: {len(names)} ({', '.join(names[:10])}{' ...' if len(names) > 10 else ''})")
    shown = recording.forces is not None and recording.forces.plates     # plate columns shown above
    lines += [f"note: {note}" for note in p.notes if not (shown and note.startswith("plate "))]
    return "\n".join(lines)


def _read_for_a_person(file, **options):
    """The recording, and the error that kept its plates out (None if none): a file
    whose plates are unsupported still shows its markers, as ingest reads it."""
    from pipeline.readers import read, read_markers_only

    try:
        return read(file, **options), None
    except InputError as error:
        if not error.field.startswith("FORCE_PLATFORM"):
            raise
        return read_markers_only(file, **options), error


def inspect_command(*, file, threshold_n=CONTACT_THRESHOLD_N, labels=False) -> None:
    from pipeline.readers import detect_format

    # a person inspecting a file wants to see it even when its header overstates the
    # row count (pyomeca's test files); the pipeline itself reads strictly
    lenient = {"strict_length": False} if detect_format(file) in ("trc", "mot", "external-loads") else {}
    # numpy's RuntimeWarnings (all-NaN slices, 0/0 COP of an empty plate) say nothing
    # to a person reading a summary; what matters is printed as text above
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        recording, plate_error = _read_for_a_person(file, **lenient)
        text = inspect_text(recording, threshold_n=threshold_n, all_labels=labels)
    if plate_error is not None:
        text += (f"\nforce plates: not read ({plate_error.field}: expected {plate_error.expected}, "
                 f"got {plate_error.got}); the file can still be named under markers: in subject.yaml")
    print(text)
