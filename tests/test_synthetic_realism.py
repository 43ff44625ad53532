"""The lab-realism layer: each part does what its configuration says.

Statistical checks use the sampling distribution of the estimate: the sample
SD of N Gaussian values has a standard error of sd / sqrt(2 (N - 1)), a rate
counted over an exposure has a Poisson SD sqrt(count); 4 standard errors are
allowed (the seeds are fixed, so each test is deterministic; 4 SE would fail
a correct implementation for about 1 seed in 16000).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from pipeline.bodymass import body_weight_from_quiet_standing
from pipeline.errors import InputError
from pipeline.kinematics import project_landmarks, resolve_landmarks, sagittal_frame, segment_angles
from pipeline.signal import finite_runs
from pipeline.synthetic.lab import LabFrame, SagittalTrial, prepend_flight
from pipeline.synthetic.plate import (Amplifier, PlateAcquisition, PlateNoise, acquire_plate, bridge_plate,
                                      calibrated_plate)
from pipeline.synthetic.realism import LabSetup, MarkerRealism, lab_recording, options_from
from pipeline.writers.c3d import plate_loads
from tests.support import lab_trial

FRAME = LabFrame(yaw_rad=np.radians(97.0), origin_m=(1.2, 0.6, 0.0))
SILENT = PlateNoise(noise_sd_n_nm=(0,) * 6, offset_n_nm=(0,) * 6, drift_n_nm_per_s=(0,) * 6)
CLEAN_MARKERS = MarkerRealism(noise_sd_m=0.0, gap_rate_per_s=0.0)


def setup(*, markers=CLEAN_MARKERS, forces=PlateAcquisition(), plate=None):
    plate = plate or calibrated_plate(centre_m=FRAME.to_lab(np.array([[0.06, 0.0]]))[0], x_axis=(0, 1, 0))
    return LabSetup(frame=FRAME, plate=plate, lateral_offset_m=lab_trial.LATERAL_M, markers=markers,
                    forces=forces)


def sagittal_angles(markers):
    """What the pipeline measures: landmarks, detected sagittal frame, angles."""
    landmarks = resolve_landmarks(markers, spec=lab_trial.LANDMARKS)
    planar = project_landmarks(landmarks, frame=sagittal_frame(landmarks))
    return planar, segment_angles(planar)


def model_angles(trial, time_s):
    """The same angles computed on the model-frame truth at the lab's frames."""
    step = round(lab_trial.MARKER_FINE_HZ / 240.0)
    columns = {"time_s": time_s}
    for name, label in lab_trial.LANDMARKS.items():
        xy = trial.markers_m[label][::step][:len(time_s)]
        columns[f"{name}_x_m"], columns[f"{name}_y_m"] = xy[:, 0], xy[:, 1]
    planar = pd.DataFrame(columns)
    return planar, segment_angles(planar)


def test_sagittal_projection_recovers_the_model_frame():
    trial = lab_trial.landing()
    lab = lab_recording(trial, setup=setup(), rng=np.random.default_rng(1))
    markers = lab.recording.markers
    assert markers.vertical_axis == 2 and lab.touchdown_s == pytest.approx(0.25)
    planar, angles = sagittal_angles(markers)
    truth_planar, truth = model_angles(trial, markers.time_s)
    for segment in ("foot", "shank", "thigh", "trunk"):
        # exact up to double rounding of metre-scale coordinates
        assert np.max(np.abs(angles[f"{segment}_rad"] - truth[f"{segment}_rad"])) < 1e-9
    # positions: the model's, shifted by the lab origin seen in the plane
    offset = planar.filter(like="_m").to_numpy() - truth_planar.filter(like="_m").to_numpy()
    assert np.allclose(offset, offset[0], atol=1e-9)


def test_sagittal_angles_carry_only_the_marker_noise():
    """Noise sd on each coordinate moves a segment's angle by sqrt(2) sd / L
    RMS (two ends, each with one in-plane component across the segment)."""
    sd_m = 0.0005
    trial = lab_trial.landing(standing_s=3.0)
    noisy = setup(markers=MarkerRealism(noise_sd_m=sd_m, gap_rate_per_s=0.0))
    markers = lab_recording(trial, setup=noisy, rng=np.random.default_rng(2)).recording.markers
    _, angles = sagittal_angles(markers)
    _, truth = model_angles(trial, markers.time_s)
    n = len(markers.time_s)
    for segment, length in (("shank", 0.41), ("thigh", 0.425), ("trunk", 0.863)):
        rms = np.sqrt(np.mean((angles[f"{segment}_rad"] - truth[f"{segment}_rad"]) ** 2))
        expected = np.sqrt(2.0) * sd_m / length
        assert abs(rms / expected - 1.0) < 4.0 / np.sqrt(2 * n)


def test_marker_noise_has_the_configured_sd():
    trial = lab_trial.landing(standing_s=2.0)
    clean = lab_recording(trial, setup=setup(), rng=np.random.default_rng(3)).recording.markers
    sd_m = 0.0005
    noisy = lab_recording(trial, setup=setup(markers=MarkerRealism(noise_sd_m=sd_m, gap_rate_per_s=0.0)),
                          rng=np.random.default_rng(3)).recording.markers
    error = (noisy.positions_m - clean.positions_m).ravel()
    assert abs(error.std(ddof=1) / sd_m - 1.0) < 4.0 / np.sqrt(2 * (error.size - 1))
    assert abs(error.mean()) < 4.0 * sd_m / np.sqrt(error.size)


def test_gaps_are_short_as_often_as_configured_and_clear_of_touchdown():
    rate, lengths, clear = 0.5, (2, 6), (-0.05, 0.10)
    trial = lab_trial.landing(standing_s=8.0)
    options = MarkerRealism(noise_sd_m=0.0, gap_rate_per_s=rate, gap_length_samples=lengths, gap_clear_s=clear)
    lab = lab_recording(trial, setup=setup(markers=options), rng=np.random.default_rng(4))
    markers = lab.recording.markers
    gap = np.isnan(markers.positions_m)
    assert np.array_equal(gap.any(axis=2), gap.all(axis=2))          # a gap loses all three coordinates
    runs = [run for m in range(gap.shape[1]) for run in finite_runs(gap[:, m, 0])]
    assert all(stop - start >= lengths[0] for start, stop in runs)
    # overlapping gaps merge into one run of at most two gaps' length
    assert all(stop - start <= 2 * lengths[1] for start, stop in runs)
    expected = rate * (markers.time_s[-1] - markers.time_s[0]) * gap.shape[1]
    assert abs(len(runs) - expected) < 4.0 * np.sqrt(expected)
    window = (markers.time_s >= lab.touchdown_s + clear[0]) & (markers.time_s <= lab.touchdown_s + clear[1])
    assert not gap[window].any()


def still_plate(duration_s, *, rate_hz=1200.0, load_n=0.0):
    """Time and a constant vertical load at the plate's centre."""
    spec = calibrated_plate(centre_m=(1.0, 0.5, 0.0))
    t = np.arange(0.0, duration_s, 1.0 / rate_hz)
    force = np.column_stack([np.zeros_like(t), np.zeros_like(t), np.full_like(t, load_n)])
    return spec, t, force, np.tile(spec.centre_m, (len(t), 1))


def channels(plates, spec):
    return plate_loads(plates.plates[0], calibration=spec.calibration)


def test_plate_noise_has_the_configured_sd_and_quantisation_adds_a_step_squared_over_12():
    sd = np.array([0.5, 0.8, 1.5, 0.2, 0.3, 0.1])
    spec, t, force, cop = still_plate(10.0)
    noise = replace(SILENT, noise_sd_n_nm=tuple(sd))
    plain = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(5),
                          acquisition=PlateAcquisition(amplifier=None, noise=noise, quantise=False))
    measured = channels(plain, spec).std(axis=0, ddof=1)
    assert np.all(np.abs(measured / sd - 1.0) < 4.0 / np.sqrt(2 * (len(t) - 1)))
    # a diagonal calibration: each channel's ADC step in load units is L_ii x volts per count
    step = np.diag(spec.load_per_volt) * spec.volts_per_count
    wide = replace(SILENT, noise_sd_n_nm=tuple(3.0 * step))       # Sheppard's correction holds for sd >~ step
    quantised = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(6),
                              acquisition=PlateAcquisition(amplifier=None, noise=wide, quantise=True))
    expected = np.sqrt((3.0 * step) ** 2 + step ** 2 / 12.0)
    measured = channels(quantised, spec).std(axis=0, ddof=1)
    assert np.all(np.abs(measured / expected - 1.0) < 4.0 / np.sqrt(2 * (len(t) - 1)))


def test_offset_drifts_linearly_over_the_trial():
    spec, t, force, cop = still_plate(2.0, load_n=800.0)
    noise = replace(SILENT, offset_n_nm=(3.0, -2.0, 8.0, 0.5, -0.8, 0.2),
                    drift_n_nm_per_s=(0.2, -0.2, 1.0, 0.05, -0.05, 0.02))
    clean = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(7),
                          acquisition=PlateAcquisition(amplifier=None, noise=SILENT, quantise=False))
    drifted = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(7),
                            acquisition=PlateAcquisition(amplifier=None, noise=noise, quantise=False))
    expected = np.asarray(noise.offset_n_nm) + np.outer(t, noise.drift_n_nm_per_s)
    assert np.allclose(channels(drifted, spec) - channels(clean, spec), expected, rtol=0, atol=1e-9)


@pytest.mark.parametrize("make", [calibrated_plate, bridge_plate])
def test_adc_step_is_the_configured_one(make):
    """12 bits over +/-5 V: 10 V / 4096 per count, through the calibration."""
    spec = replace(make(centre_m=(1.0, 0.5, 0.0)), adc_bits=12, adc_range_v=5.0)
    assert spec.volts_per_count == 10.0 / 4096
    t = np.arange(0.0, 2.0, 1.0 / 1200.0)
    force = np.column_stack([np.zeros_like(t), np.zeros_like(t), 500.0 + 200.0 * t])    # a slow ramp
    plates = acquire_plate(t, force, np.tile(spec.centre_m, (len(t), 1)), spec=spec,
                           rng=np.random.default_rng(8),
                           acquisition=PlateAcquisition(amplifier=None, noise=SILENT, quantise=True))
    volts = channels(plates, spec) @ np.linalg.inv(spec.load_per_volt).T
    counts = volts / spec.volts_per_count
    assert np.max(np.abs(counts - np.rint(counts))) < 1e-6
    fz_counts = np.unique(np.rint(counts[:, 2]))
    assert np.min(np.diff(fz_counts)) == 1.0                     # the ramp walks through single counts
    assert np.max(np.abs(channels(plates, spec)[:, 2] - force[:, 2])) > 0.1 * spec.load_per_volt[2, 2] \
        * spec.volts_per_count                                   # and the values did move onto the grid


def test_adc_overrange_is_an_error_naming_the_range():
    spec, t, force, cop = still_plate(0.5, load_n=60e3)           # 60 kN: beyond +/-10 V at 4 N/mV
    with pytest.raises(InputError, match="adc_range_v") as error:
        acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(9),
                      acquisition=PlateAcquisition(amplifier=None, noise=SILENT))
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("frequency_hz", [100.0, 300.0, 500.0])
def test_amplifier_attenuates_a_sinusoid_as_its_transfer_function_says(frequency_hz):
    """A sine on the 12 kHz grid through the 2nd-order 500 Hz Butterworth,
    sampled at 1200 Hz: gain |H(j 2 pi f)| and phase arg H. The simulation
    treats the input as linear between grid samples (first-order hold); that
    interpolant's fundamental is the sine times sinc^2(f / 12 kHz) (the
    triangle kernel's transform), 0.6 % at 500 Hz, so that factor is part of
    the expectation; what remains (start-up transient after 50 ms, images
    folded back) is below 1e-4."""
    fine_hz, amplitude_n = 12000.0, 1000.0
    spec, t, force, cop = still_plate(0.3, rate_hz=fine_hz)
    force[:, 2] = 2000.0 + amplitude_n * np.sin(2 * np.pi * frequency_hz * t)
    amplifier = Amplifier(cutoff_hz=500.0, order=2)
    plates = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(10),
                           acquisition=PlateAcquisition(amplifier=amplifier, noise=SILENT, quantise=False))
    ts, fz = plates.time_s, plates.plates[0].force_n[:, 2]
    keep = (ts >= 0.05) & (ts < 0.25)                             # a whole number of periods
    design = np.column_stack([np.sin(2 * np.pi * frequency_hz * ts), np.cos(2 * np.pi * frequency_hz * ts),
                              np.ones_like(ts)])[keep]
    (a, b, _), *_ = np.linalg.lstsq(design, fz[keep], rcond=None)
    h = amplifier.response(frequency_hz)[0] * np.sinc(frequency_hz / fine_hz) ** 2
    assert np.hypot(a, b) / amplitude_n == pytest.approx(abs(h), rel=1e-4)
    assert np.arctan2(b, a) == pytest.approx(np.angle(h), abs=1e-4)


def test_amplifier_is_causal_and_passes_the_static_load():
    spec, t, force, cop = still_plate(0.2, rate_hz=12000.0)
    force[t >= 0.1, 2] = 1000.0                                   # a step at 0.1 s
    plates = acquire_plate(t, force, cop, spec=spec, rng=np.random.default_rng(11),
                           acquisition=PlateAcquisition(noise=SILENT, quantise=False))
    fz, ts = plates.plates[0].force_n[:, 2], plates.time_s
    assert np.all(fz[ts < 0.1] == 0.0)
    assert fz[-1] == pytest.approx(1000.0, rel=1e-9)


def test_flight_is_free_fall_and_the_lab_clock_starts_at_the_first_frame():
    trial = lab_trial.landing(flight_s=0.25, standing_s=0.0)
    heel = trial.markers_m["HEEL"]
    dt = 1.0 / lab_trial.MARKER_FINE_HZ
    flight = trial.marker_time_s < trial.touchdown_s
    second = np.diff(heel[flight | np.roll(flight, 1)][:, 1], 2) / dt ** 2
    assert np.allclose(second, -9.81, atol=1e-6)
    assert np.all(trial.grf_n[trial.force_time_s < trial.touchdown_s] == 0.0)
    lab = lab_recording(trial, setup=setup(), rng=np.random.default_rng(12))
    assert lab.recording.markers.time_s[0] == 0.0 and lab.recording.forces.time_s[0] == 0.0
    assert lab.touchdown_s == pytest.approx(0.25, abs=1e-12)


def test_quiet_standing_after_landing_gives_the_body_weight():
    weight_n = 85.0 * 9.81
    trial = lab_trial.landing(standing_s=3.0)
    standing = body_weight_from_quiet_standing(trial.grf_n[:, 1], time_s=trial.force_time_s)
    # the 1 % sway averages out over the stretch, and the pipeline's 3 % steadiness
    # test may take in the last of the landing's decay: both stay within 1 %
    assert standing.weight_n == pytest.approx(weight_n, rel=0.01)
    assert standing.window_s[1] == pytest.approx(trial.force_time_s[-1], abs=0.3)


@pytest.mark.parametrize("make, field", [
    (lambda: MarkerRealism(noise_sd_m=-0.001), "noise_sd_m"),
    (lambda: MarkerRealism(gap_length_samples=(5, 2)), "gap_length_samples"),
    (lambda: MarkerRealism(gap_rate_per_s=float("nan")), "gap_rate_per_s"),
    (lambda: Amplifier(order=0), "amplifier.order"),
    (lambda: Amplifier(cutoff_hz=-5), "amplifier.cutoff_hz"),
    (lambda: PlateNoise(noise_sd_n_nm=(1, 2)), "noise_sd_n_nm"),
    (lambda: PlateAcquisition(rate_hz=0), "plate rate_hz"),
    (lambda: replace(calibrated_plate(centre_m=(0, 0, 0)), origin_m=(0, 0, 0.04)), "origin_m"),
    (lambda: replace(calibrated_plate(centre_m=(0, 0, 0)), load_per_volt=np.zeros((6, 6))), "load_per_volt"),
    (lambda: replace(calibrated_plate(centre_m=(0, 0, 0)), adc_bits=40), "adc_bits"),
    (lambda: LabFrame(origin_m=(1, 2)), "origin_m"),
    (lambda: options_from(MarkerRealism, {"noise_sd_mm": 0.5}, field_name="markers"), "markers.noise_sd_mm"),
    (lambda: lab_recording(lab_trial.landing(standing_s=0), rng=np.random.default_rng(0),
                           setup=replace(setup(), lateral_offset_m={})), "lateral_offset_m"),
    (lambda: lab_recording(lab_trial.landing(standing_s=0), rng=np.random.default_rng(0),
                           setup=setup(markers=MarkerRealism(rate_hz=250.0))), "marker rate_hz"),
    (lambda: prepend_flight(lab_trial.landing(standing_s=0), duration_s=0.10001,
                            velocity_m_per_s={}), "flight duration_s"),
])
def test_bad_realism_options_are_one_line_naming_the_option(make, field):
    with pytest.raises(InputError) as error:
        make()
    assert error.value.field == field
    assert "\n" not in str(error.value)


def test_sagittal_trial_rejects_misshapen_signals():
    with pytest.raises(InputError, match="markers_m.HEEL"):
        SagittalTrial(np.arange(3.0), {"HEEL": np.zeros((2, 2))}, np.arange(3.0), np.zeros((3, 2)),
                      np.zeros(3), touchdown_s=0.0)


def test_forces_stage_reads_the_plate_as_a_labs():
    """The pipeline's own force processing on the realism output: the
    baseline comes from the flight, touchdown within 2 samples of the truth
    (the 20 N threshold on a 15 BW sin^2 rise is crossed 0.4 ms in; the
    amplifier delays by sqrt(2) / (2 pi 500 Hz) = 0.45 ms; samples are 0.83 ms)."""
    from pipeline import forces as plate_forces
    lab = lab_recording(lab_trial.landing(), setup=setup(), rng=np.random.default_rng(13))
    plates, baseline = plate_forces.remove_baseline(lab.recording.forces)
    assert baseline.window_s[1] < lab.touchdown_s
    total = plate_forces.sum_plates(plates)
    contact = plate_forces.detect_contact(total.force_n[:, 2], time_s=plates.time_s)
    assert 0.0 <= contact.touchdown_s - lab.touchdown_s <= 2.0 / 1200.0


def test_a_trial_without_markers_records_the_plate_alone(tmp_path):
    from pipeline.adapters.lab_files import write_qtm_trial
    from pipeline.readers import read
    weight_n = 70.0 * 9.81
    t = np.arange(0.0, 3.0, 1.0 / lab_trial.FORCE_FINE_HZ)
    static = SagittalTrial(t[::5], {}, t, np.column_stack([np.zeros_like(t), np.full_like(t, weight_n)]),
                           np.full(len(t), 0.02), touchdown_s=0.0)
    lab = lab_recording(static, setup=setup(), rng=np.random.default_rng(14))
    assert lab.recording.markers is None
    paths = write_qtm_trial(tmp_path / "stand01.tsv", lab.recording, time_stamp="2006-05-04, 10:00:00")
    assert [p.name for p in paths] == ["stand01_f_1.tsv"]
    plate = read(paths[0]).forces.plates[0]
    # body weight plus the configured Fz offset and its drift over the trial
    drift_mean_n = PlateNoise().offset_n_nm[2] + PlateNoise().drift_n_nm_per_s[2] * 1.5
    assert np.mean(plate.force_n[:, 2]) == pytest.approx(weight_n + drift_mean_n, abs=0.5)
