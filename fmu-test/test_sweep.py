"""Sweeps on Dask (scripts/sweep.py): a LocalCluster with two workers gives
what a serial loop gives, bit for bit; a case an FMU refuses is recorded
with the reason and the others finish; a worker killed mid-sweep loses no
case; an interrupted sweep resumes where it stopped."""

import json
import pathlib
import os
import signal
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import sweep  # noqa: E402

FIGURES = sweep.FIGURES


def write_sweep(tmp_path, grid, stop_time=2.0, name="t"):
    scenario = ROOT / "scenarios" / "5_3_1_proposed.toml"
    lines = [f'name = "{name}"', f'scenario = "{scenario}"', "[set]", f"stop_time = {stop_time}", "[grid]"]
    lines += [f'"{k}" = {json.dumps(v)}' for k, v in grid.items()]
    path = tmp_path / f"{name}.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def run(path, out, *extra, on_result=None):
    args = sweep.parser().parse_args([str(path), "--out", str(out), "--quiet", *extra])
    return sweep.run(args, on_result)


def figures(out):
    rows = {}
    for f in (out / "cases").glob("*.json"):
        r = json.loads(f.read_text())
        rows[r["id"]] = (r["status"], r.get("reason"), tuple(r.get(k) for k in FIGURES))
    return rows


@pytest.fixture(scope="module")
def built():
    binary = ROOT / "target" / "release" / "stewart"
    if not binary.exists() or not (ROOT / "target" / "fmu" / "StewartPlatform.fmu").exists():
        pytest.fail("build and package first: cargo build --release && target/release/stewart package")
    return binary


def test_two_workers_equal_a_serial_loop_bit_for_bit_and_a_refused_case_is_recorded(tmp_path, built):
    path = write_sweep(tmp_path, {"plant.leg_friction": [45.0, 55.0], "plant.m": [1.36, -1.0]})
    serial, cluster = tmp_path / "serial", tmp_path / "cluster"
    _, a = run(path, serial, "--serial")
    _, b = run(path, cluster, "--workers", "2")
    assert a["done"] == b["done"] == 4
    assert a["failed"] == b["failed"] == 2
    fa, fb = figures(serial), figures(cluster)
    assert fa == fb, "the cluster's figures differ from the serial loop's"
    for status, reason, values in fa.values():
        if status == "ok":
            assert all(v is not None and v == v for v in values)
        else:
            # The FMU's own words: the variable and its range.
            assert status == "failed" and "'m'" in reason and "outside" in reason
    # The gathered tables hold every case.
    import pyarrow.parquet as pq

    table = pq.read_table(cluster / "results.parquet")
    assert table.num_rows == 4 and set(table.column("status").to_pylist()) == {"ok", "failed"}
    assert (cluster / "results.csv").read_text().count("\n") == 5


def test_a_worker_killed_mid_sweep_loses_no_case(tmp_path, built):
    path = write_sweep(tmp_path, {"plant.leg_friction": [40.0, 44.0, 48.0, 52.0, 56.0, 60.0, 64.0, 68.0]}, stop_time=3.0)
    killed = []

    def kill_one(result, n, client):
        if n == 1 and client is not None:
            pids = client.run(os.getpid)
            pid = next(iter(pids.values()))
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    out = tmp_path / "killed"
    _, counts = run(path, out, "--workers", "2", on_result=kill_one)
    assert killed, "no worker was killed"
    assert counts["done"] == 8 and counts["failed"] == 0
    assert len(list((out / "cases").glob("*.json"))) == 8
    # And the killed worker's cases came out as a serial loop gives them.
    _, _ = run(path, tmp_path / "serial", "--serial")
    assert figures(out) == figures(tmp_path / "serial")


def test_an_interrupted_sweep_resumes_and_skips_finished_cases(tmp_path, built):
    path = write_sweep(tmp_path, {"plant.leg_friction": [45.0, 50.0, 55.0]})
    out = tmp_path / "resume"

    class Stop(Exception):
        pass

    def interrupt(result, n, client):
        if n == 1:
            raise Stop

    with pytest.raises(Stop):
        run(path, out, "--serial", on_result=interrupt)
    assert len(list((out / "cases").glob("*.json"))) == 1
    # What was done before the interruption is in the tables already.
    assert (out / "results.csv").read_text().count("\n") == 2
    results, counts = run(path, out, "--serial")
    assert len(results) == 2 and counts["done"] == 3


def test_a_sweep_file_with_monte_carlo_draws_is_reproducible(tmp_path):
    text = write_sweep(tmp_path, {"plant.actuator_lag": [0.0]}).read_text()
    text += '[monte_carlo]\nsamples = 3\nseed = 5\n"plant.leg_friction" = { uniform = [25.0, 75.0] }\n'
    path = tmp_path / "mc.toml"
    path.write_text(text)
    a, b = sweep.load_sweep(path), sweep.load_sweep(path)
    draws = [c["settings"]["plant.leg_friction"] for c in a["cases"]]
    assert draws == [c["settings"]["plant.leg_friction"] for c in b["cases"]]
    assert len(set(draws)) == 3 and all(25.0 <= x <= 75.0 for x in draws)
    assert len({c["id"] for c in a["cases"]}) == 3
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("uniform", "triangular"))
    with pytest.raises(sweep.SweepError, match="unknown distribution"):
        sweep.load_sweep(bad)


def test_a_grid_group_sets_its_keys_together(tmp_path):
    """A grid key whose values are tables: each table is one point, its keys
    set together (a controller and its design), crossed with the rest."""
    path = tmp_path / "groups.toml"
    path.write_text(
        f'scenario = "{ROOT / "scenarios/5_3_1_proposed.toml"}"\n'
        '[grid]\n"plant.leg_friction" = [10.0, 50.0]\n'
        'controller = [{ "controller.mode" = 0, "controller.design" = 0 },'
        ' { "controller.mode" = 0, "controller.design" = 1 }, { "controller.mode" = 1 }]\n')
    cases = sweep.load_sweep(path)["cases"]
    got = [c["settings"] for c in cases]
    assert len(got) == 6 and len({c["id"] for c in cases}) == 6
    assert {"plant.leg_friction": 10.0, "controller.mode": 0, "controller.design": 1} in got
    assert {"plant.leg_friction": 50.0, "controller.mode": 1} in got
    assert all("controller" not in g for g in got)
    path.write_text(path.read_text().replace('{ "controller.mode" = 1 }', "{}"))
    with pytest.raises(sweep.SweepError, match="empty group"):
        sweep.load_sweep(path)


def test_a_sweep_runs_on_a_cluster_given_by_its_scheduler_address(tmp_path, built):
    """A real cluster's way in: a `dask scheduler` and a `dask worker`
    started from the command line, the sweep given the scheduler's address."""
    import subprocess
    import time

    bin_dir = pathlib.Path(sys.executable).parent
    info = tmp_path / "scheduler.json"
    scheduler = subprocess.Popen([str(bin_dir / "dask"), "scheduler", "--scheduler-file", str(info),
                                  "--no-dashboard", "--host", "127.0.0.1"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = None
    try:
        for _ in range(200):
            if info.exists() and info.read_text().strip():
                break
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        worker = subprocess.Popen([str(bin_dir / "dask"), "worker", address, "--nworkers", "1",
                                   "--nthreads", "1", "--no-dashboard"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        path = write_sweep(tmp_path, {"plant.leg_friction": [45.0, 55.0]})
        _, counts = run(path, tmp_path / "remote", "--scheduler", address)
        assert counts["done"] == 2 and counts["failed"] == 0
        _, _ = run(path, tmp_path / "serial", "--serial")
        assert figures(tmp_path / "remote") == figures(tmp_path / "serial")
    finally:
        for p in (worker, scheduler):
            if p is not None:
                p.terminate()
                p.wait(timeout=30)
