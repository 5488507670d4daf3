"""How long the controller's fmi2ExitInitializationMode takes when it must
solve its design (a fresh process for each case, so no design is cached),
for the designs of the declared ranges that cost the most: every
n_harmonics, the friction-aware and the dissertation's exact design, and a
scheduled resonator_range. docs/fmi.md's call bounds quote its output.

Usage: .venv/bin/python scripts/initialization_times.py [--repeat 3]
(after `cargo run --release -- package`). Prints one line per case: whether
the initialization succeeded or was refused (a design the LMIs or the
sampled certificate do not admit), and the median and longest of the
repeats."""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

CASES = [
    ("n_harmonics 1", {"n_harmonics": 1}),
    ("n_harmonics 2 (default)", {}),
    ("n_harmonics 3, envelope_lag 10 ms", {"n_harmonics": 3, "envelope_lag": 0.01}),
    ("n_harmonics 4, envelope_lag 5 ms", {"n_harmonics": 4, "envelope_lag": 0.005}),
    ("friction-aware design (design 1)", {"design": 1}),
    ("exact design (design_friction 0)", {"design_friction": 0.0}),
    ("scheduled resonators (resonator_range 2)", {"resonator_range": 2.0}),
    ("friction-aware design, n_harmonics 4", {"design": 1, "n_harmonics": 4}),
    ("exact design, n_harmonics 4", {"design_friction": 0.0, "n_harmonics": 4}),
    ("scheduled resonators (resonator_range 10), n_harmonics 4, envelope_lag 5 ms",
     {"resonator_range": 10.0, "n_harmonics": 4, "envelope_lag": 0.005}),
]

ONE = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from conftest import CONTROLLER, Unpacked
u = Unpacked(str(CONTROLLER))
f = u.slave("times")
f.instantiate()
f.setupExperiment(startTime=0.0)
for name, x in json.loads(sys.argv[2]).items():
    if isinstance(x, int):
        f.setInteger([u.vr[name]], [x])
    else:
        f.setReal([u.vr[name]], [x])
f.enterInitializationMode()
t = time.perf_counter()
try:
    f.exitInitializationMode()
    refused = False
except Exception:
    refused = True
print(json.dumps([time.perf_counter() - t, refused]))
"""


def once(values):
    done = subprocess.run([sys.executable, "-c", ONE, str(ROOT / "fmu-test"), json.dumps(values)],
                          capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        raise SystemExit(f"{values}: {done.stderr[-1500:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    for label, values in CASES:
        runs = [once(values) for _ in range(a.repeat)]
        times = [t for t, _ in runs]
        outcome = "refused" if runs[0][1] else "initialized"
        print(f"{label}: {outcome}, median {statistics.median(times):.3f} s, longest {max(times):.3f} s of {a.repeat}",
              flush=True)


if __name__ == "__main__":
    main()
