"""The deck archive, StewartSystem.ssp, as it is shipped, in every master
that reads SSP: fmpy's simulate_ssp, Ecos and libcosim (`from_ssp_file`
and nothing else). Each exchanges Jacobi-style (every unit steps on the
others' outputs of the last communication point) and each must give, over
20 s of (5.4) with the proposed controller, the steady-state RMS errors of
the ordered loop (the Rust master's order) within 2 %: the controller
extrapolates a measurement one exchange old over that age (with the stance
alone extrapolated, not the deck's twist, simulate_ssp left 4.5e-8 m and
2.8e-5 deg: 4.5 and 6 times the ordered figures)."""

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, require
from loop import run, steady_state_error
from masters import run_script

SSP = FMU_DIR / "StewartSystem.ssp"
SECONDS = 20.0


def _simulate_ssp():
    r = simulate_ssp(str(require(SSP)), stop_time=SECONDS, step_size=1e-3)
    p = np.column_stack([r[f"plant.p[{i}]"] for i in (1, 2, 3)])
    rpy = np.column_stack([r[f"plant.rpy[{i}]"] for i in (1, 2, 3)])
    return r["time"], p, rpy


def _script(script):
    rows = np.array(run_script(script, require(SSP), SECONDS, 0.001)["rows"])
    return rows[:, 0], rows[:, 1:4], rows[:, 4:7]


MASTERS = {
    "simulate_ssp": _simulate_ssp,
    "ecos": lambda: _script("ecos_run.py"),
    "libcosim": lambda: _script("libcosim_run.py"),
}


@pytest.fixture(scope="module")
def ordered():
    t, p, rpy, _, _ = run(seconds=SECONDS)
    return steady_state_error(t, p, rpy)


@pytest.mark.parametrize("master", sorted(MASTERS))
def test_every_master_runs_the_deck_ssp_as_the_ordered_master_does(master, ordered):
    t, p, rpy = MASTERS[master]()
    assert np.all(np.isfinite(p)) and np.all(np.isfinite(rpy)) and len(t) == 20000
    got = steady_state_error(t, p, rpy)
    print(f"{master} {got['pos_rms']:.4e} m {np.degrees(got['att_rms']):.4e} deg; "
          f"ordered {ordered['pos_rms']:.4e} m {np.degrees(ordered['att_rms']):.4e} deg")
    for key in ("pos_rms", "att_rms"):
        assert abs(got[key] / ordered[key] - 1.0) < 0.02, key
