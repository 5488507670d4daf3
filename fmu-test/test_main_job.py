"""The main job (`cargo run --release`, the Rust master through the `fmi`
crate) end to end, run once: the Rust and fmpy masters agree on its 5.3.1
trajectories, and it writes every record (Parquet), figure and report
section it claims."""

import json
import re
import subprocess

import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import ROOT, ship_archive_controller
from loop import run

SCENARIOS = [
    "5_3_1_proposed",
    "5_3_1_dissertation_design",
    "5_3_1_dissertation_design_feedforward",
    "5_3_1_dissertation_ideal_plant",
    "5_3_1_idc_table4",
    "5_3_1_idc_table4_feedforward",
    "5_3_1_idc_table5",
    "5_3_1_idc_table5_feedforward",
    "5_3_2_payload",
    "remark_5_1",
    "remark_5_1_four_harmonics",
    "5_3_3_proposed",
    "5_3_3_idc_table4",
    "5_3_3_idc_table5",
    "sea_hs1_tp8_scale25",
    "sea_hs1_tp8_beam_scale25",
    "sea_hs2_tp10_scale25",
    "sea_hs0p5_tp6_scale25",
    "fullscale_hs2p5_tp8",
]
TWINS = ["5_3_1_uncontrolled", "5_3_2_uncontrolled", "remark_5_1_uncontrolled", "5_3_3_uncontrolled",
         "sea_hs1_tp8_scale25_uncontrolled", "sea_hs1_tp8_beam_scale25_uncontrolled", "sea_hs2_tp10_scale25_uncontrolled",
         "sea_hs0p5_tp6_scale25_uncontrolled", "fullscale_hs2p5_tp8_uncontrolled"]


def record(out, stem):
    """A record of the main job as numpy columns by name."""
    table = pq.read_table(out / f"{stem}.parquet")
    return {name: table.column(name).to_numpy() for name in table.column_names}


def columns(rec, base, n):
    return np.column_stack([rec[f"{base}[{k}]"] for k in range(1, n + 1)])


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("main_job")
    exe = ROOT / "target" / "release" / "stewart"
    done = subprocess.run([str(exe)], cwd=cwd, check=True, capture_output=True, text=True)
    return cwd / "results", done.stdout


def test_rust_and_fmpy_masters_agree(results):
    rec = record(results[0], "5_3_1_proposed")
    t, p, rpy, _, _ = run(seconds=20.0)
    assert len(rec["time"]) == len(t)
    dp = np.abs(columns(rec, "p", 3) - p).max()
    da = np.abs(columns(rec, "rpy", 3) - rpy).max()
    print(f"Rust vs fmpy master, 20 s: max |dp| {dp:.2e} m, max |d rpy| {da:.2e} rad")
    # The same FMUs in the same call order, doubles stored as they are.
    assert dp == 0.0 and da == 0.0


def test_rust_and_fmpy_masters_agree_with_a_ship_in_the_loop(results):
    """The sea case, its first 10 s: ShipMotion -> ShipDeck -> plant <->
    controller, the same parameters as scenarios/sea_hs1_tp8_scale25.toml."""
    rec = record(results[0], "sea_hs1_tp8_scale25")
    rows = rec["time"] <= 10.0 + 1e-9
    rust_p = columns(rec, "p", 3)[rows]
    rust_deck = columns(rec, "base_p", 3)[rows]
    ship = {"hs": 1.0, "tp": 8.0, "froude_scale": 25.0, "ramp_duration": 4.0}
    ship_deck = {"mount_position_body[1]": 0.8, "mount_position_body[3]": -0.32, "slow_motion_period": 20.0}
    controller = ship_archive_controller()
    assert controller["measurement"] == 1, "the sea case measures as at sea"
    t, p, _, _, _ = run(seconds=10.0, ship=ship, ship_deck=ship_deck, controller=controller)
    p = p[::10]
    assert len(rust_p) == len(p)
    dp = np.abs(rust_p - p).max()
    print(f"Rust vs fmpy master with the ship, 10 s: max |dp| {dp:.2e} m")
    assert dp == 0.0
    assert np.abs(rust_deck).max() > 1e-3, "the deck moved"


def test_every_run_has_its_record_and_three_png_figures(results):
    out, _ = results
    for stem in SCENARIOS + TWINS:
        table = pq.read_table(out / f"{stem}.parquet")
        assert table.num_rows > 4000, stem
        meta = table.schema.metadata
        described = json.loads(meta[b"columns"])
        assert [c["name"] for c in described] == table.column_names, stem
        units = {c["name"]: c["unit"] for c in described}
        assert units["time"] == "s" and units["p[1]"] == "m" and units["leg_force[1]"] == "N", stem
        assert all(c["description"] for c in described), stem
        assert meta[b"scenario"].decode().strip(), stem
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
        "## Ship in the loop: sea states",
        "## Figures",
    ):
        assert heading in report, heading
    for stem in SCENARIOS + TWINS:
        assert f"({stem}_spectra.png)" in report, stem
    # The proposed controller's 5.3.1 row: its figures beside its twin's, and
    # the ratios measured (the table keeps four significant digits, so the
    # feedforward's micrometre residual is a figure, not 0.0000).
    row = next(l for l in report.splitlines() if l.startswith("| 5.3.1: (5.4) deck motion, proposed controller |"))
    controlled, uncontrolled = (float(x) for x in re.findall(r"([0-9.]+) mm", row)[:2])
    assert 0 < controlled < uncontrolled / 100 and uncontrolled > 1.0
    position_ratio, attitude_ratio = (float(x) for x in re.findall(r"([0-9.]+) x", row)[:2])
    assert position_ratio > 100 and attitude_ratio > 100
    # The tables the report holds are the ones printed on the terminal.
    assert "| 5.3.3: payload and noise, proposed controller |" in stdout
    assert "Ratios the dissertation highlights" in stdout


def test_the_sea_state_table_has_every_sea_case_with_its_verdict(results):
    out, _ = results
    report = (out / "report.md").read_text()
    section = report.split("## Ship in the loop: sea states", 1)[1].split("\n## ", 1)[0]
    rows = [l for l in section.splitlines() if l.startswith(("| Ship in the loop:", "| Full scale"))]
    assert len(rows) == 5, rows
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[1] in ("1:25", "1:1"), row
        assert cells[-1].startswith(("yes", "no (")), row
        # stroke and force used, in per cent of their limits, measured.
        assert cells[9].endswith("%") and cells[10].endswith("%"), row
        # Each residual beside its sensing floor: the ratio of the two, and
        # the residual at full scale.
        ratios = [float(x) for x in cells[5].split(",")]
        assert len(ratios) == 2 and all(0.5 < r < 1.5 for r in ratios), row
        assert cells[6].endswith(" cm") and float(cells[6][:-3]) > 0.0, row
        assert float(re.findall(r"([0-9.]+) mm", cells[2])[0]) > 0.1, "the deck moved"
    for stem in ("sea_hs1_tp8_scale25", "fullscale_hs2p5_tp8"):
        png = (out / f"{stem}_sea.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000, stem
