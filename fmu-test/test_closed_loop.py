"""Plant + controller + BaseMotion closed in an fmpy loop on the (5.4) deck
motion: the controller holds the home stance with the plant's default leg
friction, with it 50 % lower and higher, and with the 5.3.2 payload.

Bounds: the steady state (t = 10..20 s) RMS error must stay below 0.5 mm and
0.5 deg and at least 100 times below the uncontrolled ride (gravity only),
which strays about 45 mm and 13 deg from home."""

import numpy as np
import pytest

from loop import run, steady_state_error

PAYLOAD = {"payload_m": 1.56, "payload_r[1]": 0.02, "payload_r[3]": 0.03, "payload_I[1]": 2e-4, "payload_I[2]": 2e-4, "payload_I[3]": 3e-4}


@pytest.fixture(scope="module")
def uncontrolled_run():
    return run(controller={"mode": 2})


@pytest.fixture(scope="module")
def uncontrolled(uncontrolled_run):
    t, p, r, _, _ = uncontrolled_run
    return steady_state_error(t, p, r)


@pytest.mark.parametrize(
    "name,plant",
    [("friction 50", {}), ("friction 25", {"leg_friction": 25.0}), ("friction 75", {"leg_friction": 75.0}), ("payload 5.3.2", PAYLOAD)],
)
def test_proposed_controller_holds_home(name, plant, uncontrolled):
    t, p, r, f, _ = run(plant=plant)
    e = steady_state_error(t, p, r)
    print(
        f"{name}: steady-state position error rms {e['pos_rms'] * 1e3:.4f} mm (max {e['pos_max'] * 1e3:.4f}), "
        f"attitude rms {np.degrees(e['att_rms']):.4f} deg (max {np.degrees(e['att_max']):.4f}); "
        f"uncontrolled {uncontrolled['pos_rms'] * 1e3:.1f} mm, {np.degrees(uncontrolled['att_rms']):.2f} deg; largest leg force {np.abs(f).max():.1f} N"
    )
    assert np.all(np.isfinite(f))
    assert e["pos_rms"] < 5e-4 and np.degrees(e["att_rms"]) < 0.5
    assert e["pos_rms"] < uncontrolled["pos_rms"] / 100 and e["att_rms"] < uncontrolled["att_rms"] / 100


def test_dissertation_design_on_ideal_actuators(uncontrolled):
    # The exact published design is stable when the actuators are ideal
    # (docs/dissertation.md, note 20); there the deck cannot disturb the platform at all.
    t, p, r, _, _ = run(plant={"leg_friction": 0.0}, controller={"design_friction": 0.0, "feedforward_friction": 0.0})
    e = steady_state_error(t, p, r)
    assert e["pos_max"] < 1e-5 and np.degrees(e["att_max"]) < 0.1


def test_proposed_controller_with_60_db_sensor_noise(uncontrolled, uncontrolled_run):
    # Section 5.3.3, docs/dissertation.md, note 15: the plant's sensor model, white Gaussian
    # noise with noise power = signal power / 10^6 on each of p, q, v, w; the
    # default signal powers are the channels' mean squares on the uncontrolled
    # (5.4) ride, which the last column of the uncontrolled run reproduces.
    y = uncontrolled_run[4]
    rms = np.sqrt(np.mean(y**2, axis=0))
    t, p, r, f, meas = run(plant={"sensor_noise": 1, "noise_seed": 7}, measured=True)
    e = steady_state_error(t, p, r)
    print(
        f"60 dB sensor noise (signal rms p {rms[0:3] * 1e3} mm): steady-state position error rms "
        f"{e['pos_rms'] * 1e3:.4f} mm, attitude rms {np.degrees(e['att_rms']):.4f} deg; largest leg force {np.abs(f).max():.1f} N"
    )
    noise = meas[:, 0:3] - p
    assert np.allclose(noise.std(axis=0), rms[0:3] * 1e-3, rtol=0.1)
    assert np.all(np.isfinite(f))
    assert e["pos_rms"] < uncontrolled["pos_rms"] / 100 and e["att_rms"] < uncontrolled["att_rms"] / 100
