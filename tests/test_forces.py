"""Force processing against closed forms and independent computations."""
import numpy as np
import pytest

from pipeline.errors import InputError
from pipeline.bodymass import body_weight_from_quiet_standing, resolve_body_mass
from pipeline.forces import (detect_contact, force_table, landing_summary, loaded_start, remove_baseline,
                             sum_plates)
from pipeline.recording import ForcePlate, ForcePlates

RATE_HZ = 1200.0
G = 9.81


def corners(x0, x1, y0, y1, z=0.0):
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])


def plate_from_truth(name, force, cop, free, origin, plate_corners):
    """A Z-up plate as a lab system would report it: moment about the plate
    origin, COP from the textbook formulas COP_x = -M_y/F_z, COP_y = M_x/F_z."""
    up = np.array([0.0, 0.0, 1.0])
    moment = np.cross(cop - origin, force) + np.outer(free, up)
    with np.errstate(divide="ignore", invalid="ignore"):
        cop_reported = np.column_stack([origin[0] - moment[:, 1] / force[:, 2],
                                        origin[1] + moment[:, 0] / force[:, 2],
                                        np.full(len(force), origin[2])])
    return ForcePlate(name, force, moment, cop_reported, free.copy(), plate_corners)


def two_plate_landing(n=600, height_m=0.0):
    t = np.arange(n) / RATE_HZ
    f1 = np.column_stack([30 + 0 * t, 10 + 0 * t, 800 + 100 * np.sin(5 * t)])
    f2 = np.column_stack([-20 + 0 * t, 5 + 0 * t, 400 + 0 * t])
    h = height_m
    p1 = np.column_stack([0.3 + 0.05 * t, 0.2 + 0 * t, h + 0 * t])
    p2 = np.column_stack([0.9 + 0 * t, 0.25 - 0.02 * t, h + 0 * t])
    a = plate_from_truth("A", f1, p1, 2.0 + 0 * t, np.array([0.3, 0.2, h]),
                         corners(0.0, 0.6, 0.0, 0.4, h))
    b = plate_from_truth("B", f2, p2, -1.0 + 0 * t, np.array([0.9, 0.2, h]),
                         corners(0.6, 1.2, 0.0, 0.4, h))
    return t, ForcePlates(t, (a, b), vertical_axis=2), (f1, p1, 2.0), (f2, p2, -1.0)


@pytest.mark.parametrize("height_m", [0.0, 0.05])
def test_combined_cop_is_the_point_of_the_summed_wrench(height_m):
    t, plates, (f1, p1, t1), (f2, p2, t2) = two_plate_landing(height_m=height_m)
    total = sum_plates(plates)
    force = f1 + f2
    moment = np.cross(p1, f1) + np.cross(p2, f2) + np.outer(np.full(len(t), t1 + t2), [0, 0, 1])
    for k in (0, 299, 599):
        # Independent: solve M = r x F + T z for (r_x, r_y, T) with r_z = h.
        fx, fy, fz = force[k]
        h = height_m
        matrix = np.array([[0.0, fz, 0.0], [-fz, 0.0, 0.0], [fy, -fx, 1.0]])
        rx, ry, free = np.linalg.solve(matrix, moment[k] - [-h * fy, h * fx, 0.0])
        np.testing.assert_allclose(total.cop_m[k], [rx, ry, h], atol=1e-9)
        np.testing.assert_allclose(total.free_moment_nm[k], free, atol=1e-9)
    np.testing.assert_allclose(total.force_n, force)
    np.testing.assert_allclose(total.moment_nm, moment, atol=1e-9)


def test_vertical_forces_give_the_force_weighted_cop_not_the_mean_cop():
    t = np.arange(10) / RATE_HZ
    up = lambda fz: np.column_stack([0 * t, 0 * t, fz + 0 * t])  # noqa: E731
    a = plate_from_truth("A", up(900.0), np.tile([0.2, 0.1, 0.0], (10, 1)), 0 * t,
                         np.array([0.3, 0.2, 0.0]), corners(0, 0.6, 0, 0.4))
    b = plate_from_truth("B", up(300.0), np.tile([1.0, 0.3, 0.0], (10, 1)), 0 * t,
                         np.array([0.9, 0.2, 0.0]), corners(0.6, 1.2, 0, 0.4))
    cop = sum_plates(ForcePlates(t, (a, b), vertical_axis=2)).cop_m
    np.testing.assert_allclose(cop[0], [(900 * 0.2 + 300 * 1.0) / 1200,
                                        (900 * 0.1 + 300 * 0.3) / 1200, 0.0], atol=1e-12)
    assert abs(cop[0, 0] - 0.6) > 0.1          # the plain average would be 0.6


def test_y_up_lab_gives_the_same_cop():
    t, plates, _, _ = two_plate_landing(50)
    z_up = sum_plates(plates)
    # Lab with Y up: (x, y, z)_zup -> (x, z, -y)_yup, a proper rotation.
    rot = np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]])
    rotated = tuple(ForcePlate(p.name, p.force_n @ rot.T, p.moment_nm @ rot.T,
                               p.cop_m @ rot.T, p.free_moment_nm, p.corners_m @ rot.T)
                    for p in plates.plates)
    y_up = sum_plates(ForcePlates(t, rotated, vertical_axis=1))
    np.testing.assert_allclose(y_up.cop_m, z_up.cop_m @ rot.T, atol=1e-9)
    np.testing.assert_allclose(y_up.free_moment_nm, z_up.free_moment_nm, atol=1e-9)


def test_cop_gated_below_threshold():
    t = np.arange(4) / RATE_HZ
    force = np.array([[0, 0, 5.0], [0, 0, 19.9], [0, 0, 20.0], [0, 0, 500.0]])
    plate = plate_from_truth("A", force, np.tile([0.3, 0.2, 0.0], (4, 1)), 0 * t,
                             np.array([0.3, 0.2, 0.0]), corners(0, 0.6, 0, 0.4))
    cop = sum_plates(ForcePlates(t, (plate,), vertical_axis=2), cop_threshold_n=20.0).cop_m
    assert np.all(np.isnan(cop[:2])) and np.all(np.isfinite(cop[2:]))


def offset_landing(corners_known=True):
    """0.3 s flight (offsets only), then a loaded phase with a moving COP.  With
    corners the moment is about the surface centre (C3D), else about the lab
    origin (OpenSim .mot), as the readers report them."""
    n_flight, n_load = 360, 600
    t = np.arange(n_flight + n_load) / RATE_HZ
    rng = np.random.default_rng(1)
    force = np.zeros((len(t), 3))
    force[n_flight:] = [40.0, -15.0, 900.0]
    cop = np.tile([0.35, 0.15, 0.0], (len(t), 1))
    cop[:, 0] += 0.1 * t
    origin = np.array([0.3, 0.2, 0.0]) if corners_known else np.zeros(3)
    plate_corners = corners(0, 0.6, 0, 0.4) if corners_known else None
    truth = plate_from_truth("A", force, cop, 0 * t, origin, plate_corners)
    d_force, d_moment = np.array([5.0, -3.0, 12.0]), np.array([1.5, -2.0, 0.4])
    noise = rng.normal(0, 0.5, force.shape)
    measured = plate_from_truth("A", force + d_force + noise, cop, 0 * t, origin,
                                plate_corners)
    measured = ForcePlate("A", measured.force_n, truth.moment_nm + d_moment,
                          np.column_stack([origin[0] - (truth.moment_nm[:, 1] + d_moment[1])
                                           / measured.force_n[:, 2],
                                           origin[1] + (truth.moment_nm[:, 0] + d_moment[0])
                                           / measured.force_n[:, 2], 0 * t]),
                          0 * t + 0.4, measured.corners_m, moment_reference_m=origin)
    return t, ForcePlates(t, (measured,), vertical_axis=2), force, cop, n_flight, noise


@pytest.mark.parametrize("corners_known", [True, False])
def test_baseline_found_in_flight_and_removed(corners_known):
    t, plates, force, cop, n_flight, noise = offset_landing(corners_known)
    corrected, report = remove_baseline(plates)
    assert report.automatic and report.window_s[1] < t[n_flight]
    np.testing.assert_allclose(report.force_offset_n["A"], [5, -3, 12], atol=0.3)
    np.testing.assert_allclose(corrected.plates[0].force_n, force + noise, atol=0.3)
    loaded = slice(n_flight, None)
    np.testing.assert_allclose(corrected.plates[0].cop_m[loaded], cop[loaded], atol=1e-3)
    assert np.all(np.isnan(corrected.plates[0].cop_m[:n_flight]))   # gated in flight
    assert plates.plates[0].force_n[0, 2] > 5                      # input untouched


def test_configured_baseline_window_is_used_and_bad_window_rejected():
    t, plates, *_ = offset_landing()
    _, report = remove_baseline(plates, quiet_window_s=(0.05, 0.15))
    assert report.window_s == (0.05, 0.15) and not report.automatic
    with pytest.raises(InputError, match="quiet_window_s"):
        remove_baseline(plates, quiet_window_s=(5.0, 6.0))


def test_no_unloaded_window_is_an_input_error():
    t = np.arange(600) / RATE_HZ
    plate = ForcePlate("A", np.tile([0, 0, 850.0], (600, 1)), np.zeros((600, 3)),
                       np.zeros((600, 3)), np.zeros(600))
    with pytest.raises(InputError, match="unloaded stretch"):
        remove_baseline(ForcePlates(t, (plate,), vertical_axis=2))


def synthetic_drop(standing_first=True):
    """Quiet standing (optional), 0.3 s flight with a noise spike, landing."""
    rng = np.random.default_rng(2)
    parts = [np.full(600, 850.0)] if standing_first else []
    flight = rng.normal(0, 2.0, 360)
    flight[100] = 45.0                               # a one-sample spike in flight
    parts.append(flight)
    touchdown = sum(len(p) for p in parts)
    impact = 850 * (1 + 10 * np.sin(np.pi * np.arange(60) / 60))
    parts += [impact, np.full(1200, 850.0) + rng.normal(0, 4.0, 1200), np.zeros(240)]
    force = np.concatenate(parts)
    return np.arange(len(force)) / RATE_HZ, force, touchdown, touchdown + 1260


@pytest.mark.parametrize("standing_first", [True, False])
def test_touchdown_and_liftoff_at_known_samples(standing_first):
    t, force, touchdown, liftoff = synthetic_drop(standing_first)
    events = detect_contact(force, time_s=t)
    assert events.touchdown_index == touchdown      # impact starts at 850 N > 20 N
    assert events.touchdown_s == pytest.approx(t[touchdown])
    assert events.liftoff_index == liftoff


def test_a_record_that_starts_loaded_says_which_landing_is_analysed():
    """A drop jump exported trimmed to the trial's time range starts inside the drop
    landing: that landing's touchdown is not in the record, and the landing after the
    jump's flight is the one found; standing first gives the same sentence. A record
    that starts in flight says nothing."""
    t, force, touchdown, _ = synthetic_drop(standing_first=False)
    jump = np.concatenate([force[touchdown + 30:], np.zeros(300), force[touchdown:]])   # into the landing, flight, landing
    time = np.arange(len(jump)) / RATE_HZ
    events = detect_contact(jump, time_s=time)
    assert events.touchdown_index == len(jump) - len(force) + touchdown     # the second landing
    text = loaded_start(jump, time_s=time, contact=events)
    assert text.startswith(f"the record starts loaded ({jump[0]:.0f} N at 0 s")
    assert f"at {events.touchdown_s:g} s" in text
    standing = synthetic_drop(standing_first=True)
    assert "starts loaded (850 N" in loaded_start(standing[1], time_s=standing[0],
                                                  contact=detect_contact(standing[1], time_s=standing[0]))
    assert loaded_start(force, time_s=t, contact=detect_contact(force, time_s=t)) is None


def test_no_touchdown_is_an_input_error():
    t = np.arange(1200) / RATE_HZ
    for force in (np.full(1200, 850.0), np.zeros(1200)):
        with pytest.raises(InputError, match="vertical force: expected a rise above 20 N"):
            detect_contact(force, time_s=t)


def test_quiet_standing_mass_recovered():
    t, force, touchdown, _ = synthetic_drop(standing_first=False)
    standing = body_weight_from_quiet_standing(force, time_s=t)
    assert standing.mass_kg == pytest.approx(850.0 / G, abs=0.1)
    assert standing.sd_n == pytest.approx(4.0, rel=0.25)
    assert standing.window_s[0] >= t[touchdown + 60]
    with pytest.raises(InputError, match="quiet-standing plateau"):
        body_weight_from_quiet_standing(np.zeros(1200), time_s=t[:1200])


def test_resolve_body_mass_flags_disagreement():
    agree = resolve_body_mass(from_force_kg=86.0, from_subject_kg=85.0)
    assert agree.mass_kg == 85.0 and not agree.flagged
    differ = resolve_body_mass(from_force_kg=76.0, from_subject_kg=85.0)
    assert differ.flagged and "DISAGREE" in differ.note
    assert resolve_body_mass(from_force_kg=76.0, from_subject_kg=85.0,
                             prefer="force").mass_kg == 76.0
    assert resolve_body_mass(from_force_kg=None, from_subject_kg=85.0).source == "subject"
    with pytest.raises(InputError, match="body mass") as error:
        resolve_body_mass(from_force_kg=None, from_subject_kg=-1.0)
    # every way to a mass is named, so a user whose trimmed exports leave none knows what to give
    assert "anthropometry.body_mass_kg" in str(error.value) and "flight on both sides" in str(error.value)


def test_summary_of_a_triangular_impact():
    mass_kg = 80.0
    weight = mass_kg * G
    n_rise = 24                                       # 20 ms at 1200 Hz
    force = np.concatenate([np.zeros(120), np.linspace(weight, 10 * weight, n_rise + 1),
                            np.linspace(10 * weight, weight, 120)[1:], np.zeros(60)])
    t = np.arange(len(force)) / RATE_HZ
    events = detect_contact(force, time_s=t)
    summary = landing_summary(force, time_s=t, contact=events, body_mass_kg=mass_kg)
    assert summary["peak_vertical_bw"] == pytest.approx(10.0)
    assert summary["time_to_peak_s"] == pytest.approx(0.020)
    assert summary["loading_rate_bw_per_s"] == pytest.approx(10 / 0.02)
    assert summary["max_loading_rate_bw_per_s"] == pytest.approx(9 / 0.02)
    plate = ForcePlate("v", np.column_stack([0.5 * force, 0 * t, force]), np.zeros((len(t), 3)),
                       np.full((len(t), 3), np.nan), np.zeros(len(t)))
    table = force_table(plate, time_s=t, vertical_axis=2, touchdown_s=events.touchdown_s,
                        body_mass_kg=mass_kg, forward=[-1.0, 0, 0])
    assert table.time_s.iloc[events.touchdown_index] == 0.0
    np.testing.assert_allclose(table.vertical_bw, force / weight)
    np.testing.assert_allclose(table.horizontal_bw, -0.5 * force / weight)


def _foot(name, time_s, *, touchdown_s, peak_n, rise_s):
    """One foot's plate: nothing, then a half-sine landing of ``peak_n`` [N] peaking ``rise_s`` after
    its own touchdown, settling on its share of the weight."""
    t = time_s - touchdown_s
    force = np.where((t >= 0) & (t <= 2 * rise_s), peak_n * np.sin(np.pi * t / (2 * rise_s)), 0.0)
    force = np.where(t > 2 * rise_s, 0.0, force) + np.where(t > 0, 0.3 * peak_n * (1 - np.exp(-t / 0.05)), 0.0)
    n = time_s.size
    return ForcePlate(name, np.column_stack([0 * force, 0 * force, force]), np.zeros((n, 3)),
                      np.full((n, 3), np.nan), np.zeros(n), None)


def test_each_feet_plate_gives_its_own_touchdown_peak_and_share():
    """Two feet 5 ms apart, 1200 and 700 N: each plate's touchdown, peak and share of the summed
    peak come back to within a sample (0.5 ms at 2000 Hz) and the shares add to one."""
    from pipeline.forces import plate_asymmetry, plate_landings

    time_s = np.arange(0.0, 1.0, 0.0005)
    right = _foot("R", time_s, touchdown_s=0.305, peak_n=1200.0, rise_s=0.040)
    left = _foot("L", time_s, touchdown_s=0.300, peak_n=700.0, rise_s=0.055)
    empty = ForcePlate("3", np.zeros((time_s.size, 3)), np.zeros((time_s.size, 3)),
                       np.full((time_s.size, 3), np.nan), np.zeros(time_s.size), None)
    plates = ForcePlates(time_s, (right, left, empty), vertical_axis=2)
    total = right.force_n[:, 2] + left.force_n[:, 2]
    touchdown = int(np.argmax(total > 20.0))
    landings = plate_landings(plates, touchdown_index=touchdown, threshold_n=20.0)
    assert [p["plate"] for p in landings] == ["R", "L"]          # the unloaded plate is left out
    by = {p["plate"]: p for p in landings}
    t0 = time_s[touchdown]
    # the first foot's plate crosses the threshold when the sum does; a half-sine crosses 20 N
    # after about (2/pi)(20/peak) of its rise: about 1 ms here, a sample either way
    assert by["L"]["touchdown_offset_s"] == 0.0 and t0 == pytest.approx(0.301, abs=6e-4)
    assert by["R"]["touchdown_offset_s"] - by["L"]["touchdown_offset_s"] == pytest.approx(0.005, abs=1e-3)
    for plate, (td, rise, peak) in {"R": (0.305, 0.040, 1200.0), "L": (0.300, 0.055, 700.0)}.items():
        # the settling term adds 0.3 peak (1 - e^(-t/50 ms)) and moves the peak a little later
        settle = 0.3 * peak * (1 - np.exp(-rise / 0.05))
        assert by[plate]["peak_vertical_n"] == pytest.approx(peak + settle, rel=0.02)
        assert by[plate]["time_of_peak_s"] == pytest.approx(td + rise - t0, abs=0.006)
    assert by["R"]["share_at_summed_peak"] + by["L"]["share_at_summed_peak"] == pytest.approx(1.0)
    summary = plate_asymmetry(landings)
    assert summary["plates_loaded"] == 2 and summary["largest_plate"] == "R"
    assert summary["plate_touchdown_spread_ms"] == pytest.approx(5.0, abs=1.0)
    assert summary["largest_plate_share"] > 0.55
    one = plate_asymmetry(landings[:1])
    assert one["plates_loaded"] == 1 and np.isnan(one["largest_plate_share"]) and one["largest_plate"] == ""
