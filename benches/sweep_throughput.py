"""Sweep throughput: the same cases (section 5.3.1, 16 leg frictions, 20 s
each) in a serial loop, on a LocalCluster of 1 worker and of 2 workers;
prints medians over 3 runs of cases per minute, the speed-up and the
overhead per case of Dask against the serial loop (cluster start included,
as a user pays it).

    .venv/bin/python benches/sweep_throughput.py [--cases N] [--stop-time S]

(after `cargo build --release && target/release/stewart package`).
"""

import argparse
import pathlib
import shutil
import statistics
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import sweep  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=16)
    ap.add_argument("--stop-time", type=float, default=20.0)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="sweep_bench_"))
    frictions = [40.0 + 20.0 * k / max(a.cases - 1, 1) for k in range(a.cases)]
    scenario = ROOT / "scenarios" / "5_3_1_proposed.toml"
    path = tmp / "bench.toml"
    path.write_text(f'name = "bench"\nscenario = "{scenario}"\n[set]\nstop_time = {a.stop_time}\n'
                    f'[grid]\n"plant.leg_friction" = {frictions}\n')
    modes = {"serial loop": ["--serial"], "LocalCluster, 1 worker": ["--workers", "1"],
             "LocalCluster, 2 workers": ["--workers", "2"]}
    times = {m: [] for m in modes}
    for run in range(a.runs):
        for mode, extra in modes.items():
            out = tmp / f"out_{run}_{mode.split()[-2]}"
            # Each run solves its own designs: no design directory shared
            # across runs (they would all be cache hits after the first).
            args = sweep.parser().parse_args([str(path), "--out", str(out), "--quiet", "--fresh", *extra])
            t0 = time.monotonic()
            _, counts = sweep.run(args)
            times[mode].append(time.monotonic() - t0)
            assert counts["done"] == a.cases and counts["failed"] == 0
    serial = statistics.median(times["serial loop"])
    starts = []
    for _ in range(a.runs):
        t0 = time.monotonic()
        client, cluster = sweep.client_for(sweep.parser().parse_args([str(path), "--workers", "2"]))
        client.close()
        cluster.close()
        starts.append(time.monotonic() - t0)
    print(f"\n{a.cases} cases of {a.stop_time} s (section 5.3.1), medians of {a.runs} runs:")
    for mode in modes:
        t = statistics.median(times[mode])
        print(f"  {mode:24s} {t:7.2f} s  {60 * a.cases / t:7.1f} cases/min  speed-up {serial / t:4.2f}  "
              f"overhead per case {(t - serial) / a.cases * 1e3:+7.1f} ms")
    print(f"  (starting and closing a LocalCluster of 2 workers alone: {statistics.median(starts):.2f} s)")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
