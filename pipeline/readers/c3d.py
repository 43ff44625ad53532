"""C3D reader (via ezc3d): markers, force plates TYPE 1-4, other analogs.

Checked behaviour of ezc3d 1.5+ that this relies on (tests/test_readers_c3d.py
patches the parameters of a real file to prove it): ``data['analogs']`` is
already (raw - ANALOG:OFFSET) * ANALOG:SCALE * ANALOG:GEN_SCALE, negative
SCALE included, so nothing is applied twice here; points whose residual word
is negative are already NaN. ezc3d silently shortens a truncated file, and
allocates whatever a corrupt header or parameter declares, so the sizes the
file declares are checked against its length *before* ezc3d sees it
(:func:`check_declared_sizes`).

Plate maths follow the C3D User Guide (c3d.org) and agree with ezc3d's own
``extract_forceplat_data`` (tests/test_c3d_ezc3d_crosscheck.py).
"""
from __future__ import annotations

import struct
from collections import Counter
from pathlib import Path

import numpy as np

from pipeline.errors import InputError
from pipeline.recording import ForcePlates, Markers, Provenance, Recording
from pipeline.readers._common import (file_bytes, force_scale, length_scale, moment_scale,
                                      reattribute, sha256_hex, unique_labels)
from pipeline.readers.plates import (COP_MIN_FORCE_N, lab_vertical_axis, plate_from_wrench,
                                     plate_rotation, subject_sign, transducer_wrench)

BLOCK = 512
# Channels per plate by FORCE_PLATFORM:TYPE (C3D User Guide, "Force platforms"):
# 1 Fx Fy Fz COPx COPy Tz; 2 Fx Fy Fz Mx My Mz; 3 (Kistler) fx12 fx34 fy14 fy23
# fz1 fz2 fz3 fz4; 4 as 2 through a 6 x 6 CAL_MATRIX.
CHANNELS_PER_TYPE = {1: 6, 2: 6, 3: 8, 4: 6}
# ANALOG:UNITS seen on plate channels whose SCALE (or CAL_MATRIX) already yields
# newtons: BTK's FunctionalWalk.c3d (V), ADemo1 (ADC), Vicon exports (mV). Taken
# as N, and N x POINT:UNITS for moments (what ezc3d assumes); the plausibility
# gates stop the run if that guess gives impossible forces.
VOLTAGE_LABELS = {"v", "mv", "adc", "volt", "volts"}


def _param(params, group, name, default=None):
    try:
        return params[group][name]["value"]
    except KeyError:
        return default


def _first_string(params, group, name) -> str:
    """First entry of a string parameter, '' when absent or an empty list."""
    values = _param(params, group, name, [])
    values = [str(v).strip() for v in np.atleast_1d(values)] if values is not None else []
    return values[0] if values else ""


def _all_labels(params, group):
    """LABELS, LABELS2, LABELS3 ... (C3D splits long label lists)."""
    labels = list(_param(params, group, "LABELS", []))
    i = 2
    while f"LABELS{i}" in params.get(group, {}):
        labels += list(params[group][f"LABELS{i}"]["value"])
        i += 1
    return [str(s).strip() for s in labels]


def _header(data: bytes) -> dict:
    """The header words this reader checks (C3D User Guide, "The header section")."""
    param_start = (data[0] - 1) * BLOCK
    processor = data[param_start + 3] if len(data) > param_start + 3 else 84
    endian = ">" if processor == 86 else "<"           # 86 = MIPS, big-endian
    points, analog_per_frame, first, last = struct.unpack(endian + "HHHH", data[2:10])
    raw_scale = data[12:16]
    if processor == 85:                                 # DEC F-float: words swapped, 4x
        scale = struct.unpack("<f", raw_scale[2:4] + raw_scale[0:2])[0] / 4.0
    else:
        scale = struct.unpack(endian + "f", raw_scale)[0]
    data_start = struct.unpack(endian + "H", data[16:18])[0]
    return {"param_start": param_start, "endian": endian, "points": points,
            "analog_per_frame": analog_per_frame, "first": first, "last": last,
            "float": scale < 0, "data_start": data_start}


def _parameter_counts(data: bytes, head: dict) -> dict:
    """Walk the parameter section without allocating: every record's declared
    size must lie inside the section (a corrupt dimension byte would otherwise
    make ezc3d read or allocate far past it). Returns POINT:USED and ANALOG:USED."""
    start, endian = head["param_start"], head["endian"]
    if start < BLOCK or len(data) < start + 4:
        raise InputError(None, "header", "a parameter section inside the file",
                         f"parameter block {data[0]} in a file of {len(data)} bytes")
    end = start + data[start + 2] * BLOCK
    if end > len(data):
        raise InputError(None, "parameters", f"the {data[start + 2]} parameter blocks the file declares",
                         f"a file that ends {end - len(data)} bytes short (truncated file)")
    groups, counts = {}, {}
    pos = start + 4
    while pos + 2 <= end:
        n_chars = abs(struct.unpack("b", data[pos:pos + 1])[0])
        group_id = struct.unpack("b", data[pos + 1:pos + 2])[0]
        if n_chars == 0:
            break
        name = data[pos + 2:pos + 2 + n_chars].decode("latin-1").strip().upper()
        offset_at = pos + 2 + n_chars
        if offset_at + 2 > end:
            raise InputError(None, "parameters", "records inside the parameter section",
                             f"record {name!r} runs past byte {end}")
        offset = struct.unpack(endian + "h", data[offset_at:offset_at + 2])[0]
        if group_id < 0:
            groups[-group_id] = name
        else:
            kind = struct.unpack("b", data[offset_at + 2:offset_at + 3])[0]
            n_dims = data[offset_at + 3]
            dims = list(data[offset_at + 4:offset_at + 4 + n_dims])
            size = abs(kind) * int(np.prod(dims, dtype=np.int64))
            value_at = offset_at + 4 + n_dims
            if kind not in (-1, 1, 2, 4) or value_at + size > end:
                raise InputError(None, f"parameter {name}", f"a value inside the parameter section "
                                 f"({end - start} bytes)", f"type {kind}, dimensions {dims} ({size} bytes)")
            if name == "USED" and kind == 2 and not dims:
                counts[group_id] = struct.unpack(endian + "h", data[value_at:value_at + 2])[0]
        if offset == 0:
            break
        if offset_at + offset <= pos:
            raise InputError(None, "parameters", "records that follow one another", f"a loop at byte {pos}")
        pos = offset_at + offset
    by_name = {groups.get(gid, ""): value for gid, value in counts.items()}
    return {"POINT": by_name.get("POINT", 0), "ANALOG": by_name.get("ANALOG", 0)}


def check_declared_sizes(data: bytes, /) -> dict:
    """Raise InputError when the header or parameters declare more data than the
    file holds; returns the header words. Cheap: nothing is allocated."""
    if len(data) < BLOCK or data[1] != 0x50:
        raise InputError(None, "header", "a C3D header (byte 2 = 0x50) in the first 512 bytes",
                         f"{len(data)} bytes" if len(data) < BLOCK else f"byte 2 = {data[1]:#04x}")
    head = _header(data)
    used = _parameter_counts(data, head)
    frames = head["last"] - head["first"] + 1 if head["last"] >= head["first"] else 0
    words_per_frame = 4 * max(head["points"], used["POINT"]) + head["analog_per_frame"]
    bytes_per_frame = words_per_frame * (4 if head["float"] else 2)
    available = len(data) - (head["data_start"] - 1) * BLOCK
    if head["data_start"] < 2 or available < 0:
        raise InputError(None, "header", "a data start block inside the file",
                         f"block {head['data_start']} in a file of {len(data)} bytes")
    if frames and bytes_per_frame * frames > available:
        whole = available // bytes_per_frame if bytes_per_frame else 0
        raise InputError(None, "frames", f"{frames} frames of {bytes_per_frame} bytes as the header "
                         f"declares", f"a file that holds {whole} (truncated or corrupt file)")
    return {**head, "frames": frames}


def read_c3d(path, /, *, force_convention="auto", cop_min_force_n=COP_MIN_FORCE_N,
             plates=True) -> Recording:
    """Read a C3D file into a :class:`Recording` (SI units, lab frame).

    force_convention: "auto" (default; one sign for the file from its loaded
    plates, see :func:`pipeline.readers.plates.subject_sign`), "on_plate" (C3D
    standard: channels are the load on the plate) or "on_subject".
    cop_min_force_n [N]: COP is NaN below this vertical force.
    plates: False skips FORCE_PLATFORM entirely (a file used for its markers
    only is then never refused because of its plates).
    """
    import ezc3d

    path = Path(path)
    data = file_bytes(path)
    try:
        header = check_declared_sizes(data)
    except InputError as err:
        raise reattribute(err, path) from None
    try:
        c3d = ezc3d.c3d(str(path))
    except Exception as exc:   # ezc3d raises OSError/RuntimeError with C++ text
        raise InputError(path, "c3d", "a readable C3D file",
                         f"{type(exc).__name__}: {str(exc).splitlines()[0][:120]}") from None
    try:
        return _build(path, data, header, c3d, force_convention, cop_min_force_n, plates)
    except InputError as err:
        raise reattribute(err, path) from None


def _point_unit(params, notes) -> tuple[str, float]:
    """POINT:UNITS and its factor to metres; an absent or empty entry is taken
    as mm (the unit C3D writers use by default) and said in the notes."""
    unit = _first_string(params, "POINT", "UNITS")
    if not unit:
        notes.append("POINT:UNITS empty: mm assumed (the C3D default); "
                     "subject.yaml lab.point_units and the segment-length check catch a wrong guess")
        unit = "mm"
    return unit, length_scale(unit, field="POINT:UNITS")


def _build(path, data, header, c3d, force_convention, cop_min_force_n, with_plates):
    params = c3d["parameters"]
    notes = []
    units = {}
    points = c3d["data"]["points"]                      # (4, m, n)
    n_frames = points.shape[2]
    promised = header["frames"]
    if promised and n_frames < promised:
        raise InputError(path, "frames", f"{promised} frames as the header promises",
                         f"{n_frames} readable (truncated file)")
    rate = float(c3d["header"]["points"]["frame_rate"])
    first = int(c3d["header"]["points"]["first_frame"])
    if not rate > 0:
        raise InputError(path, "POINT:RATE", "a positive frame rate", rate)
    time_s = (first + np.arange(n_frames)) / rate
    if first:
        notes.append(f"time starts at first frame {first} / {rate:g} Hz = {first / rate:g} s")

    markers = None
    labels = _all_labels(params, "POINT")[: points.shape[1]]
    length_unit, length = _point_unit(params, notes)
    if points.shape[1]:
        units["points"] = length_unit
        xyz = np.transpose(points[:3], (2, 1, 0)) * length       # (n, m, 3)
        residual = np.transpose(c3d["data"]["meta_points"]["residuals"][0])
        xyz[residual < 0] = np.nan
        labels += [f"unlabelled{i + 1}" for i in range(points.shape[1] - len(labels))]
        labels, n_dup = unique_labels(labels)
        if n_dup:
            notes.append(f"{n_dup} duplicate marker labels suffixed #2, #3, ...")
        gaps = int(np.isnan(xyz[..., 0]).sum())
        if gaps:
            notes.append(f"{gaps} marker samples invalid (residual < 0) set to NaN")
        y_screen = _first_string(params, "POINT", "Y_SCREEN").upper()
        vertical = {"+X": 0, "+Y": 1, "+Z": 2}.get(y_screen)
        markers = Markers(time_s=time_s, positions_m=xyz, labels=labels, vertical_axis=vertical)

    analogs = c3d["data"]["analogs"][0]                 # (channels, samples), scaled
    a_rate = float(c3d["header"]["analogs"]["frame_rate"] or 0.0)
    t0 = time_s[0] if n_frames else 0.0
    analog_time = t0 + np.arange(analogs.shape[1]) / a_rate if a_rate > 0 else None
    forces, used_channels = None, set()
    if with_plates:
        forces, used_channels = _plates(params, analogs, analog_time, length, force_convention,
                                        cop_min_force_n, notes, units)
    elif int(np.atleast_1d(_param(params, "FORCE_PLATFORM", "USED", [0]))[0] or 0):
        notes.append("force plates not read (plates=False: the file is used for its markers)")
    analog = _other_analogs(params, analogs, used_channels, analog_time, units)
    prov = Provenance(path=str(path), sha256=sha256_hex(data), format="c3d",
                      original_units=units, notes=tuple(notes))
    return Recording(provenance=prov, markers=markers, forces=forces, analog=analog or None)


def _plate_units(a_units, chans, kind, length, k, notes, units):
    """(force factor to N, moment factor to N m) from the plate channels' ANALOG:UNITS."""
    def unit_of(i):
        return a_units[i] if i < len(a_units) else ""
    force_unit = unit_of(chans[0])
    moment_unit = unit_of(chans[3]) if kind in (2, 4) else (unit_of(chans[5]) if kind == 1 else "")
    if force_unit.lower() in VOLTAGE_LABELS or not force_unit:
        notes.append(f"plate{k + 1}: analog UNITS say {force_unit or 'nothing'!r}; its SCALE"
                     f"{' and CAL_MATRIX' if kind == 4 else ''} taken to give N (and N per POINT:UNITS "
                     "length for moments), as ezc3d assumes")
        f_scale = 1.0
    else:
        f_scale = force_scale(force_unit, field=f"ANALOG:UNITS[{chans[0] + 1}]")
    if kind == 3:
        m_scale = 1.0                    # moments are computed here from forces and lengths in m
    elif moment_unit.lower() in VOLTAGE_LABELS or not moment_unit:
        m_scale = f_scale * length       # N x POINT:UNITS (ezc3d's moment unit)
    else:
        m_scale = moment_scale(moment_unit, field=f"ANALOG:UNITS[{chans[3 if kind != 1 else 5] + 1}]")
    units.setdefault("force", force_unit or "N")
    if kind != 3:
        units.setdefault("moment", moment_unit or "N.mm")
    return f_scale, m_scale


def _origin(origin_k, kind, k, notes):
    """ORIGIN in the plate frame, transducer -> surface centre (C3D guide). The
    surface is above the transducer and plate z points down, so z must be <= 0;
    a positive z means the file stores the opposite vector, which ezc3d and BTK
    negate too (PiG_Motion-FlatFoot-Hole.c3d has z = +16 mm)."""
    origin = np.asarray(origin_k, dtype=float)
    if kind == 3:
        # Kistler: ORIGIN holds the sensor offsets a, b and az0; only az0 moves the surface
        origin = np.array([0.0, 0.0, -abs(origin[2])])
    elif origin[2] > 0:
        notes.append(f"plate{k + 1}: ORIGIN z > 0; the vector negated (surface above the transducer)")
        origin = -origin
    return origin


def _kistler(signals, origin_k, length):
    """TYPE-3 (Kistler 8-channel) plate: force and moment in the plate frame about
    the sensor plane's centre (Kistler 'Multicomponent force plate' manual
    formulas, as in ezc3d): a, b are the sensor offsets from ORIGIN."""
    a, b = abs(origin_k[0]) * length, abs(origin_k[1]) * length
    fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4 = signals.T
    force = np.column_stack([fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4])
    moment = np.column_stack([b * (fz1 + fz2 - fz3 - fz4), a * (-fz1 + fz2 + fz3 - fz4),
                              b * (-fx12 + fx34) + a * (fy14 - fy23)])
    return force, moment


def _cop_polynomial(params, k):
    """Plate ``k``'s 12 FPCOPPOLY coefficients (Px1..Px6, Py1..Py6) in the file's order, or
    None when the file has none or all are zero (no correction)."""
    poly = np.asarray(_param(params, "FORCE_PLATFORM", "FPCOPPOLY", []), float)
    flat = np.ravel(poly, order="F")                 # ezc3d returns C3D arrays first index fastest
    if flat.size == 0 or not np.any(flat[12 * k:12 * (k + 1)] != 0):
        return None
    if flat.size < 12 * (k + 1) or not np.all(np.isfinite(flat[12 * k:12 * (k + 1)])):
        raise InputError(None, "FORCE_PLATFORM:FPCOPPOLY", f"12 finite coefficients for plate {k + 1}",
                         f"{flat.size} values")
    return flat[12 * k:12 * (k + 1)]


def kistler_cop_corrected(wrench, coefficients, /, *, length_m):
    """A TYPE-3 wrench (:func:`transducer_wrench`) with Kistler's COP correction applied.

    Kistler's polynomial (the correction BioWare applies and ezc3d ports; coefficients
    per plate model and serial number, C3D User Guide FORCE_PLATFORM:FPCOPPOLY), with
    x, y the COP in the plate frame from the surface centre, in POINT:UNITS::

        dx = (Px1 y^4 + Px2 y^2 + Px3) x^3 + (Px4 y^4 + Px5 y^2 + Px6) x,   x' = x - dx
        dy = (Py1 x^4 + Py2 x^2 + Py3) y^3 + (Py4 x^4 + Py5 x^2 + Py6) y,   y' = y - dy

    The free moment is taken about the corrected COP; force and moment stay as measured
    (ezc3d does the same). ``length_m``: metres per POINT:UNITS length."""
    rotation = plate_rotation(wrench["corners_m"])
    centre, up = wrench["centre_m"], wrench["vertical_axis"]
    local = (wrench["cop_m"] - centre) @ rotation / length_m
    x, y = local[:, 0], local[:, 1]
    px, py = coefficients[:6], coefficients[6:]
    dx = (px[0] * y ** 4 + px[1] * y ** 2 + px[2]) * x ** 3 + (px[3] * y ** 4 + px[4] * y ** 2 + px[5]) * x
    dy = (py[0] * x ** 4 + py[1] * x ** 2 + py[2]) * y ** 3 + (py[3] * x ** 4 + py[4] * x ** 2 + py[5]) * y
    corrected = np.column_stack([x - dx, y - dy, np.zeros_like(x)]) * length_m
    force, moment = wrench["force_n"] @ rotation, wrench["moment_nm"] @ rotation     # plate frame, about the centre
    free = moment[:, 2] - (corrected[:, 0] * force[:, 1] - corrected[:, 1] * force[:, 0])
    return {**wrench, "cop_m": centre + corrected @ rotation.T, "free_up_nm": free * rotation[up, 2]}


def _type1(signals, corners_m, f_scale, length, m_scale):
    """TYPE-1 plate: Fx Fy Fz, COP x y (plate frame, from the surface centre, in
    POINT:UNITS), Tz; returned in the form of :func:`transducer_wrench`."""
    R = plate_rotation(corners_m)
    up = lab_vertical_axis(R)
    centre = corners_m.mean(axis=0)
    f_lab = (signals[:, :3] * f_scale) @ R.T
    cop_plate = np.column_stack([signals[:, 3] * length, signals[:, 4] * length, np.zeros(len(signals))])
    cop = centre + cop_plate @ R.T
    free_up = signals[:, 5] * m_scale * R[up, 2]
    moment = np.cross(cop - centre, f_lab) + np.outer(free_up, np.eye(3)[up])
    return {"force_n": f_lab, "moment_nm": moment, "cop_m": cop, "free_up_nm": free_up,
            "vertical_axis": up, "centre_m": centre, "corners_m": corners_m}


def _plates(params, analogs, analog_time, length, force_convention, cop_min_force_n, notes, units):
    used = int(np.atleast_1d(_param(params, "FORCE_PLATFORM", "USED", [0]))[0] or 0)
    if used == 0 or analogs.shape[1] == 0:
        return None, set()
    types = np.atleast_1d(_param(params, "FORCE_PLATFORM", "TYPE", [])).astype(int)
    if types.size < used:
        raise InputError(None, "FORCE_PLATFORM:TYPE", f"a type for each of the {used} plates (USED)",
                         types.tolist())
    # CHANNEL is (channels per plate, USED); a single plate may come back 1-D.
    channel = np.asarray(_param(params, "FORCE_PLATFORM", "CHANNEL", []))
    channel = channel.reshape(-1, used) if channel.ndim == 1 else channel
    corners = np.asarray(_param(params, "FORCE_PLATFORM", "CORNERS", []), float)
    origin = np.asarray(_param(params, "FORCE_PLATFORM", "ORIGIN", []), float)
    if corners.size < 12 * used or origin.size < 3 * used:
        raise InputError(None, "FORCE_PLATFORM:CORNERS", f"4 corners and an ORIGIN for each of the {used} "
                         "plates", f"{corners.size} corner and {origin.size} origin values")
    corners, origin = corners.reshape(3, 4, -1), origin.reshape(3, -1)
    cal = _param(params, "FORCE_PLATFORM", "CAL_MATRIX")
    a_units = [str(u).strip() for u in _param(params, "ANALOG", "UNITS", [])]
    wrenches, used_channels = [], set()
    for k in range(used):
        kind = int(types[k])
        if kind not in CHANNELS_PER_TYPE:
            raise InputError(None, f"FORCE_PLATFORM:TYPE[{k + 1}]", "plate type 1, 2, 3 or 4 (types 5-7 "
                             "and treadmills are not supported; name the file under markers: only to use "
                             "its markers)", kind)
        n_chan = CHANNELS_PER_TYPE[kind]
        if channel.ndim != 2 or channel.shape[0] < n_chan or channel.shape[1] <= k:
            raise InputError(None, "FORCE_PLATFORM:CHANNEL", f"{n_chan} channels for plate {k + 1} (TYPE {kind})",
                             f"shape {channel.shape}")
        chans = channel[:n_chan, k].astype(int) - 1
        if chans.min() < 0 or chans.max() >= analogs.shape[0]:
            raise InputError(None, "FORCE_PLATFORM:CHANNEL", f"channels 1-{analogs.shape[0]} for plate {k + 1}",
                             (chans + 1).tolist())
        used_channels.update(chans.tolist())
        signals = analogs[chans].T                       # (n, channels)
        corners_m = corners[:, :, k].T * length
        f_scale, m_scale = _plate_units(a_units, chans, kind, length, k, notes, units)
        if kind == 1:
            wrenches.append(_type1(signals, corners_m, f_scale, length, m_scale))
            continue
        if kind == 4:
            matrix = np.asarray(cal, float) if cal is not None else np.zeros(0)
            if matrix.size < 36 * (k + 1):
                raise InputError(None, "FORCE_PLATFORM:CAL_MATRIX", "a 6 x 6 matrix per TYPE-4 plate",
                                 f"{matrix.size} values for {k + 1} plates")
            matrix = matrix[:, :, k] if matrix.ndim == 3 else matrix.reshape(6, 6)
            signals = signals @ matrix.T                 # C3D guide TYPE-4: out = CAL · in
        o = _origin(origin[:, k], kind, k, notes) * length
        poly = _cop_polynomial(params, k) if kind == 3 else None
        if kind == 3:
            force, moment = _kistler(signals * f_scale, origin[:, k], length)
            notes.append(f"plate{k + 1}: TYPE 3 (Kistler), sensor offsets a = {abs(origin[0, k]) * length:g} m, "
                         f"b = {abs(origin[1, k]) * length:g} m, surface {abs(o[2]):g} m above the sensors")
        else:
            force, moment = signals[:, :3] * f_scale, signals[:, 3:] * m_scale
        wrench = transducer_wrench(force, moment, corners_m=corners_m, origin_m=o)
        if poly is not None:
            wrench = kistler_cop_corrected(wrench, poly, length_m=length)
            notes.append(f"plate{k + 1}: Kistler COP correction FORCE_PLATFORM:FPCOPPOLY applied (COP in "
                         "POINT:UNITS, as ezc3d); free moment about the corrected COP, force and moment as measured")
        wrenches.append(wrench)
    sign, note = subject_sign([w["force_n"][:, w["vertical_axis"]] for w in wrenches],
                              convention=force_convention)
    notes.append(note)
    plates = tuple(plate_from_wrench(f"plate{k + 1}", w, sign=sign, cop_min_force_n=cop_min_force_n)
                   for k, w in enumerate(wrenches))
    zero = _param(params, "FORCE_PLATFORM", "ZERO")
    if zero is not None and np.any(np.asarray(zero) != 0):
        notes.append(f"FORCE_PLATFORM:ZERO {[int(v) for v in np.ravel(zero)]} not applied (baseline removal is a later stage)")
    notes.append("plate moment is about the centre of the working surface, lab frame")
    vertical = Counter(w["vertical_axis"] for w in wrenches).most_common(1)[0][0]
    return ForcePlates(time_s=analog_time, plates=plates, vertical_axis=vertical), used_channels


def _other_analogs(params, analogs, used_channels, analog_time, units):
    if analog_time is None or analogs.shape[0] == 0:
        return {}
    labels, _ = unique_labels(_all_labels(params, "ANALOG")[: analogs.shape[0]])
    a_units = [str(u).strip() for u in _param(params, "ANALOG", "UNITS", [])]
    out = {}
    for i, label in enumerate(labels):
        if i in used_channels:
            continue
        out[label] = (analog_time, analogs[i].copy())
        if i < len(a_units):
            units.setdefault("analog", {})[label] = a_units[i]
    return out
