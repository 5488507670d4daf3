"""The Rust master (`cargo run --release`, through the `fmi` crate) and the
fmpy loop of loop.py, with the same step and the same call order, give the
same trajectories on the (5.4) scenario with the proposed controller."""

import csv
import subprocess

import numpy as np

from conftest import ROOT
from loop import run


def test_rust_and_fmpy_masters_agree(tmp_path):
    exe = ROOT / "target" / "release" / "stewart"
    subprocess.run([str(exe)], cwd=tmp_path, check=True, capture_output=True)
    with open(tmp_path / "results" / "5_3_1_proposed.csv") as f:
        rows = list(csv.DictReader(f))
    rust_p = np.array([[float(r[f"p[{i}]"]) for i in (1, 2, 3)] for r in rows])
    rust_rpy = np.array([[float(r[f"rpy[{i}]"]) for i in (1, 2, 3)] for r in rows])
    t, p, rpy, _, _ = run(seconds=20.0)
    assert len(rows) == len(t)
    dp, da = np.abs(rust_p - p).max(), np.abs(rust_rpy - rpy).max()
    print(f"Rust vs fmpy master, 20 s: max |dp| {dp:.2e} m, max |d rpy| {da:.2e} rad")
    # The CSV keeps 10 significant digits: 2e-11 m at 0.18 m.
    assert dp < 1e-9 and da < 1e-9
