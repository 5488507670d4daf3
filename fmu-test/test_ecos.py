"""Ecos (ecospy from PyPI: its own native engine, FMI 2.0 Co-Simulation and
SSP 1.0) runs both shipped SSP archives as they are.

Ecos reads the parameter bindings on each component and applies them when
`init` names the set: the ship archive's sets are named after their
scenario, `sea_hs1_tp8_scale25`. Ecos exchanges Jacobi-style, like libcosim
and fmpy's simulate_ssp (every unit steps on the others' outputs of the
last communication point)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from conftest import FMU_DIR, require
from loop import run, steady_state_error

HERE = Path(__file__).resolve().parent
SCENARIO = "sea_hs1_tp8_scale25"
EXPECTED = {"ship.hs": 1.0, "ship.tp": 8.0, "ship.froude_scale": 25.0, "deck.mount_position_body[1]": 0.8,
            "deck.slow_motion_period": 20.0, "controller.communication_step": 1e-3}


def _run(script, *args):
    done = subprocess.run([sys.executable, str(HERE / script), *map(str, args)],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_ecos_runs_the_ship_ssp_with_its_scenarios_values():
    """The ship archive in Ecos with its scenario's set named: the
    parameters read back are the scenario's, and the platform moves as in
    libcosim's run of the same archive, point for point (both exchange
    Jacobi-style)."""
    ecos = _run("ecos_run.py", require(FMU_DIR / "StewartShipSystem.ssp"), 3, 0.01, SCENARIO)
    libcosim = _run("libcosim_run.py", FMU_DIR / "StewartShipSystem.ssp", 3, 0.01)
    assert ecos["parameters"] == EXPECTED
    a, b = np.array(ecos["rows"]), np.array(libcosim["rows"])
    plant = slice(1, 7)
    print(f"Ecos against libcosim, the plant's pose: largest difference {np.abs(a[:, plant] - b[:, plant]).max():.3e}")
    assert a.shape == b.shape
    assert np.abs(a[:, plant] - b[:, plant]).max() <= 1e-9
    # The hull bears the platform's weight (13.396 N) in both.
    assert np.allclose(a[-100:, 10], 13.396, atol=0.01)


def test_ecos_without_a_named_set_runs_every_model_at_its_defaults():
    """Ecos applies no binding unless `init` names its set: the archive then
    runs at ShipMotion's own defaults (full-scale Hs 2.5 m). The test pins
    the behaviour docs/cosimulation.md describes."""
    ecos = _run("ecos_run.py", require(FMU_DIR / "StewartShipSystem.ssp"), 0.1, 0.1)
    assert ecos["parameters"]["ship.hs"] == 2.5 and ecos["parameters"]["ship.froude_scale"] == 1.0


def test_ecos_runs_the_deck_ssp_and_agrees_with_the_ordered_master():
    """20 s of (5.4) with the proposed controller from StewartSystem.ssp in
    Ecos against the ordered loop (the Rust master's order): steady-state RMS
    errors within 2 %, as for simulate_ssp."""
    ecos = _run("ecos_run.py", require(FMU_DIR / "StewartSystem.ssp"), 20, 0.001)
    rows = np.array(ecos["rows"])
    t, p, rpy = rows[:, 0], rows[:, 1:4], rows[:, 4:7]
    assert np.all(np.isfinite(rows)) and len(t) == 20000
    got = steady_state_error(t, p, rpy)
    t2, p2, rpy2, _, _ = run(seconds=20.0)
    ordered = steady_state_error(t2, p2, rpy2)
    print(f"Ecos {got['pos_rms']:.4e} m {np.degrees(got['att_rms']):.4e} deg; "
          f"ordered {ordered['pos_rms']:.4e} m {np.degrees(ordered['att_rms']):.4e} deg")
    for key in ("pos_rms", "att_rms"):
        assert abs(got[key] / ordered[key] - 1.0) < 0.02, key
