"""Real-time calibration in the packaged FMUs (FMI 2.0 and 3.0) from fmpy:
an approach landing's recorder frames (runway-mu land --approach
--fmu-inputs-csv), with online_calibration on and off. The recorder has no
radio height: the approach rows take their heights from the parameter
runway_pressure_altitude."""

import csv
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import DT, runway_mu_exe

GROUND = ["drag_scale", "spoiler_drag_scale", "thrust_scale", "reverse_thrust_scale",
          "accel_bias_x", "accel_bias_z"]
APPROACH = ["lift_scale", "drag_scale", "thrust_scale", "pitch_trim", "accel_bias_x", "accel_bias_z"]
FACTORS = [f"ground_roll_{n}{s}" for n in GROUND for s in ("", "_sigma", "_status")] + \
          [f"approach_{n}{s}" for n in APPROACH for s in ("", "_sigma", "_status")] + \
          ["ground_roll_correction", "ground_roll_correction_sigma"]
OUTPUTS = ["calibration_state", "estimate_time", "valid", "mu_braking", "mu_braking_uncalibrated",
           "mu_sigma"] + FACTORS


@pytest.fixture(scope="module")
def approach_inputs(tmp_path_factory):
    """An approach landing (400 ft, 3 deg, 8 s free roll, wet) as FMU inputs."""
    out = tmp_path_factory.mktemp("approach") / "fmu_inputs.csv"
    cmd = [str(runway_mu_exe()), "land", "--approach", "--free-roll", "8", "--surface", "wet",
           "--quiet", "--in-process", "--fmu-inputs-csv", str(out)]
    subprocess.run(cmd, check=True, capture_output=True, timeout=900)
    return out


def read_signals(fmu_path, inputs):
    with open(inputs, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:] if r])
    types = {v.name: v.type for v in read_model_description(fmu_path).modelVariables}
    dtype = [("time", float)] + [(n, bool if types[n] == "Boolean" else float) for n in header[1:]]
    signals = np.zeros(len(data), dtype=dtype)
    for i, n in enumerate(header):
        signals[n] = data[:, i] != 0 if types.get(n) == "Boolean" else data[:, i]
    return signals


def runway_pressure_altitude(signals):
    """The recorder's own on-ground pressure altitude (median over the
    ground roll): what a user takes at the departure airport when it is the
    same airport."""
    ground = signals["on_ground_known"] & signals["on_ground"]
    return float(np.median(signals["pressure_altitude"][ground]))


def simulate(fmu_path, inputs, online, runway_palt=True):
    signals = read_signals(fmu_path, inputs)
    assert not np.any(signals["height_above_runway_available"]), "no radio height recorded"
    start = {"online_calibration": True} if online else {}
    if runway_palt:
        start["runway_pressure_altitude"] = runway_pressure_altitude(signals)
        start["runway_pressure_altitude_available"] = True
    t = signals["time"]
    return simulate_fmu(fmu_path, start_time=float(t[0]), stop_time=float(t[-1]) + DT,
                        output_interval=DT, input=signals, start_values=start, output=OUTPUTS)


def test_factors_freeze_at_brake_application_and_off_is_uncalibrated(fmu_path, approach_inputs):
    res = simulate(fmu_path, approach_inputs, online=True)
    state = np.asarray(res["calibration_state"])
    # Approach, free roll, frozen, in that order, never back.
    assert np.all(np.diff(state) >= 0), state
    firsts = [int(np.argmax(state == s)) for s in (1, 2, 3)]
    assert all(np.any(state == s) for s in (1, 2, 3)) and firsts == sorted(firsts), firsts
    frozen = state == 3
    k3 = firsts[2]
    # Frozen factors do not move; they did during the free roll.
    for n in FACTORS:
        v = np.asarray(res[n], dtype=float)
        assert np.all(np.isfinite(v)), n
        assert np.all(v[frozen] == v[k3]), n
    # The approach's factors were being fitted before the freeze.
    lift = np.asarray(res["approach_lift_scale"])[state == 1]
    assert lift[len(lift) // 2] != lift[-1], "the approach lift was not being fitted"
    for n in FACTORS:
        if n.endswith("_status"):
            assert set(np.unique(res[n])) <= {0, 1, 2, 3}, n
    # The approach identified its lift (status 1 or 2); the free roll's
    # drag-less-thrust combination has a sigma.
    assert res["approach_lift_scale_status"][k3] in (1, 2)
    assert res["ground_roll_correction_sigma"][k3] > 0.0
    # Before the freeze the outputs are the uncalibrated estimate. After it,
    # the calibrated one: it differs where a ground-roll factor was applied;
    # with every ground-roll factor at its prior (the correct file of this
    # landing: the free roll narrows drag less thrust to 0.86 of its prior,
    # not 0.8) it equals the uncalibrated one and the correction is zero.
    mu, mu_u = np.asarray(res["mu_braking"]), np.asarray(res["mu_braking_uncalibrated"])
    assert np.array_equal(mu[~frozen], mu_u[~frozen])
    valid = np.asarray(res["valid"], dtype=bool) & frozen
    assert valid.sum() > 20
    applied = any(res[f"ground_roll_{n}_status"][k3] != 0 for n in GROUND)
    change = np.max(np.abs(mu[valid] - mu_u[valid]))
    if applied:
        assert change > 1e-4, change
    else:
        assert change < 1e-9, change
        assert res["ground_roll_correction"][k3] == 0.0
    # Off (the default): state 0, the uncalibrated estimate, prior factors.
    off = simulate(fmu_path, approach_inputs, online=False)
    assert np.all(np.asarray(off["calibration_state"]) == 0)
    assert np.array_equal(np.asarray(off["mu_braking"]), mu_u)
    assert np.all(np.asarray(off["ground_roll_drag_scale"]) == 1.0)
    # Without the runway's pressure altitude (and no radio height) the
    # approach has no rows: every approach factor keeps its prior.
    blind = simulate(fmu_path, approach_inputs, online=True, runway_palt=False)
    for n in APPROACH:
        assert np.all(np.asarray(blind[f"approach_{n}_status"]) == 0), n
