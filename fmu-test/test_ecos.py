"""Ecos (ecospy from PyPI: its own native engine, FMI 2.0 Co-Simulation and
SSP 1.0) runs the ship archive as it is shipped (the deck archive, beside
the other masters, in test_deck_ssp_in_every_master.py).

Ecos reads the parameter bindings on each component and applies them when
`init` names the set: the ship archive's sets are named after their
scenario, `sea_hs1_tp8_scale25`. Ecos exchanges Jacobi-style, like libcosim
and fmpy's simulate_ssp (every unit steps on the others' outputs of the
last communication point)."""

import numpy as np

from conftest import FMU_DIR, require
from masters import run_script

SCENARIO = "sea_hs1_tp8_scale25"
EXPECTED = {"ship.hs": 1.0, "ship.tp": 8.0, "ship.froude_scale": 25.0, "deck.mount_position_body[1]": 0.8,
            "deck.slow_motion_period": 20.0, "controller.communication_step": 1e-3}


def test_ecos_runs_the_ship_ssp_with_its_scenarios_values():
    """The ship archive in Ecos with its scenario's set named: the
    parameters read back are the scenario's, and the platform moves as in
    libcosim's run of the same archive, point for point (both exchange
    Jacobi-style)."""
    ecos = run_script("ecos_run.py", require(FMU_DIR / "StewartShipSystem.ssp"), 3, 0.01, SCENARIO)
    libcosim = run_script("libcosim_run.py", FMU_DIR / "StewartShipSystem.ssp", 3, 0.01)
    assert ecos["parameters"] == EXPECTED
    a, b = np.array(ecos["rows"]), np.array(libcosim["rows"])
    plant = slice(1, 7)
    print(f"Ecos against libcosim, the plant's pose: largest difference {np.abs(a[:, plant] - b[:, plant]).max():.3e}")
    assert a.shape == b.shape
    assert np.abs(a[:, plant] - b[:, plant]).max() <= 1e-9
    # The hull bears the platform's weight (13.396 N) in both, on average
    # (the sensors' noise moves the platform and its load a little).
    assert abs(a[:, 10].mean() / 13.396 - 1) < 0.05


def test_ecos_without_a_named_set_runs_every_model_at_its_defaults():
    """Ecos applies no binding unless `init` names its set: the archive then
    runs at ShipMotion's own defaults (full-scale Hs 2.5 m). The test pins
    the behaviour docs/cosimulation.md describes."""
    ecos = run_script("ecos_run.py", require(FMU_DIR / "StewartShipSystem.ssp"), 0.1, 0.1)
    assert ecos["parameters"]["ship.hs"] == 2.5 and ecos["parameters"]["ship.froude_scale"] == 1.0
