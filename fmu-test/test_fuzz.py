"""The fuzz harness (fuzz.py) with a small budget: random call sequences
through the raw C ABI of each FMU, in a subprocess so that a crash shows as
its exit status, with a 5 s watchdog per call. A larger budget by hand:
`.venv/bin/python fmu-test/fuzz.py target/fmu/StewartPlatform.fmu --sequences 100000`."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import BASE, CONTROLLER, PLANT, SHIP, SHIP_DECK, require

HERE = Path(__file__).resolve().parent
# Sequences per FMU in CI: the controller's are slower (each new design is
# a synthesis of 0.1-0.4 s).
BUDGET = {"plant": (PLANT, 2000), "base": (BASE, 2000), "controller": (CONTROLLER, 150), "ship": (SHIP, 1000), "ship_deck": (SHIP_DECK, 1000)}


@pytest.mark.parametrize("which", sorted(BUDGET))
def test_random_call_sequences_never_crash_hang_or_return_non_finite_ok(which):
    path, n = BUDGET[which]
    done = subprocess.run(
        [sys.executable, str(HERE / "fuzz.py"), require(path), "--sequences", str(n), "--seed", "7"],
        capture_output=True, text=True, timeout=1800,
    )
    assert done.returncode == 0, f"exit {done.returncode}:\n{done.stdout[-4000:]}\n{done.stderr[-2000:]}"
    counts = dict(re.findall(r"(\w+)=([\d.]+)", done.stdout.splitlines()[0]))
    assert int(counts["sequences"]) == n
    assert int(counts["nonfinite_behind_ok"]) == 0 and int(counts["corrupt_accepted"]) == 0
    assert int(counts["problems"]) == 0
    # The sequences reached the model, not only the state machine's refusals.
    assert int(counts["ok"]) > 10 * n
    # In-range parameter draws initialized, and states with an edited number
    # and a recomputed CRC were restored as well as refused.
    assert int(counts["in_range_initialized"]) > 0
    assert int(counts["edited_restored"]) > 0 and int(counts["edited_refused"]) > 0
