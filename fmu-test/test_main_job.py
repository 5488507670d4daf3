"""The main job (`cargo run --release`, the Rust master through the `fmi`
crate) end to end, run once: the Rust and fmpy masters agree on its 5.3.1
trajectories, and it writes every CSV, figure and report section it claims."""

import csv
import re
import subprocess

import numpy as np
import pytest

from conftest import ROOT
from loop import run

SCENARIOS = [
    "5_3_1_proposed",
    "5_3_1_dissertation_design",
    "5_3_1_dissertation_ideal_plant",
    "5_3_1_idc_table4",
    "5_3_1_idc_table5",
    "5_3_2_payload",
    "remark_5_1",
    "remark_5_1_four_harmonics",
    "5_3_3_proposed",
    "5_3_3_idc_table4",
    "5_3_3_idc_table5",
]
TWINS = ["5_3_1_uncontrolled", "5_3_2_uncontrolled", "remark_5_1_uncontrolled", "5_3_3_uncontrolled"]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("main_job")
    exe = ROOT / "target" / "release" / "stewart"
    done = subprocess.run([str(exe)], cwd=cwd, check=True, capture_output=True, text=True)
    return cwd / "results", done.stdout


def test_rust_and_fmpy_masters_agree(results):
    with open(results[0] / "5_3_1_proposed.csv") as f:
        rows = list(csv.DictReader(f))
    rust_p = np.array([[float(r[f"p[{i}]"]) for i in (1, 2, 3)] for r in rows])
    rust_rpy = np.array([[float(r[f"rpy[{i}]"]) for i in (1, 2, 3)] for r in rows])
    t, p, rpy, _, _ = run(seconds=20.0)
    assert len(rows) == len(t)
    dp, da = np.abs(rust_p - p).max(), np.abs(rust_rpy - rpy).max()
    print(f"Rust vs fmpy master, 20 s: max |dp| {dp:.2e} m, max |d rpy| {da:.2e} rad")
    # The CSV keeps 10 significant digits: 2e-11 m at 0.18 m.
    assert dp < 1e-9 and da < 1e-9


def test_every_run_has_its_csv_and_three_png_figures(results):
    out, _ = results
    for stem in SCENARIOS + TWINS:
        assert (out / f"{stem}.csv").stat().st_size > 1_000_000, stem
        for kind in ("errors", "spectra", "forces"):
            png = (out / f"{stem}_{kind}.png").read_bytes()
            assert png[:8] == b"\x89PNG\r\n\x1a\n", (stem, kind)
            assert len(png) > 20_000, (stem, kind)  # drawn, not blank


def test_report_is_filled_from_the_run(results):
    out, stdout = results
    report = (out / "report.md").read_text()
    for heading in (
        "## Every scenario against its uncontrolled twin",
        "## Remark 5.1",
        "### Table 6 analogue",
        "### Table 7 analogue",
        "### Table 8 analogue",
        "## Figures",
    ):
        assert heading in report, heading
    for stem in SCENARIOS + TWINS:
        assert f"({stem}_spectra.png)" in report, stem
    # The proposed controller's 5.3.1 row: a number of mm measured, beside its twin's.
    row = next(l for l in report.splitlines() if l.startswith("| 5.3.1: (5.4) deck motion, proposed controller |"))
    controlled, uncontrolled = (float(x) for x in re.findall(r"([0-9.]+) mm", row)[:2])
    assert 0 < controlled < uncontrolled / 100
    # The tables the report holds are the ones printed on the terminal.
    assert "| 5.3.3: payload and noise, proposed controller |" in stdout
    assert "Ratios the dissertation highlights" in stdout
