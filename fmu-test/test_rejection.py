"""The internal model principle on the plant we have: with the deck moving
at exactly the resonant frequency (5.5), the steady-state error spectrum at
0.2 Hz falls far below the uncontrolled ride. (5.5)'s components fall on the
bins of a 10 s window at 1 kHz (0.1 Hz resolution), so there is no leakage."""

import numpy as np

from loop import run

DECK_5_5 = {"preset": 2}


def amplitude_at(signal, fs, f):
    spec = np.abs(np.fft.rfft(signal)) / len(signal)
    return spec[int(round(f * len(signal) / fs))]


def test_resonant_frequency_is_rejected():
    fs = 1000.0
    rows = {}
    for name, ctrl in (("uncontrolled", {"mode": 2}), ("proposed", {})):
        t, p, rpy, _, _ = run(controller=ctrl, deck=DECK_5_5)
        m = (t >= 10.0) & (t < 20.0)
        err = np.hstack([p[m] - np.array([0.0, 0.0, 0.18]), rpy[m]])
        rows[name] = {f: np.array([amplitude_at(err[:, k], fs, f) for k in range(6)]) for f in (0.2, 0.4)}
    for f in (0.2, 0.4):
        ratio = rows["uncontrolled"][f] / np.maximum(rows["proposed"][f], 1e-300)
        print(f"(5.5) at {f} Hz: uncontrolled / proposed amplitude per channel (x y z roll pitch yaw): {np.array2string(ratio, precision=0)}")
    # Every channel the deck drives (all six at 0.2 Hz) is rejected 100 times or more.
    assert np.all(rows["uncontrolled"][0.2] / rows["proposed"][0.2] >= 100.0)
