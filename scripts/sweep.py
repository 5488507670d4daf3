"""Sweeps: many co-simulations of one scenario on a Dask cluster.

A sweep file (TOML, see sweeps/) names a scenario, settings every case
shares, a parameter grid and/or Monte Carlo distributions with a seed, and
variants (the controlled scenario and/or its uncontrolled twin). Each case is
one run of the Rust master (`stewart case`, the three or four FMUs through
the FMI C ABI) in a subprocess of a Dask worker: a LocalCluster by default,
or the cluster of `--scheduler ADDRESS`. Every finished case is written at
once to `<out>/cases/<id>.json`, so an interrupted sweep resumes and skips
what is done; a case an FMU refuses is recorded with the FMU's reason and the
others go on; a case on a worker that dies is run again by Dask. At the end
the cases are gathered into `<out>/results.parquet` and `<out>/results.csv`.

    .venv/bin/python scripts/sweep.py sweeps/workability.toml
    .venv/bin/python scripts/sweep.py sweeps/robustness.toml --workers 2
    .venv/bin/python scripts/sweep.py sweeps/robustness.toml --scheduler tcp://10.0.0.5:8786
    .venv/bin/python scripts/sweep.py sweeps/robustness.toml --serial

On a real cluster every worker needs this project built at the same path
(`bash scripts/main.sh` or `cargo build --release && stewart package`), or
`--stewart` and `--root` pointing at a copy it can reach.
"""

import argparse
import hashlib
import itertools
import json
import math
import os
import pathlib
import random
import shutil
import subprocess
import sys
import time
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
VARIANTS = ("controlled", "uncontrolled")
# The figures of a case, in the order of the results table (stewart case).
FIGURES = ["position_rms", "attitude_rms", "position_max", "attitude_max", "max_force", "force_used",
           "stroke_used", "deck_position_rms", "deck_attitude_rms", "froude_scale",
           "gave_way_surge", "gave_way_sway", "gave_way_heave", "gave_way_roll", "gave_way_pitch", "gave_way_yaw"]


class SweepError(Exception):
    pass


def toml_value(x):
    """A Python value as a TOML value for `stewart case --set`."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if not math.isfinite(x):
            raise SweepError(f"{x} is not a finite number")
        return repr(x)
    if isinstance(x, str):
        return json.dumps(x)
    raise SweepError(f"{x!r} is not a number, a boolean or a text")


def draw(rng, key, spec):
    """One Monte Carlo draw of `key` from its distribution table."""
    if not (isinstance(spec, dict) and len(spec) == 1):
        raise SweepError(f"monte_carlo.{key}: give one distribution, e.g. {{ uniform = [a, b] }}")
    (kind, args), = spec.items()
    if kind == "uniform":
        return rng.uniform(*args)
    if kind == "normal":
        return rng.gauss(*args)
    if kind == "loguniform":
        lo, hi = args
        return math.exp(rng.uniform(math.log(lo), math.log(hi)))
    if kind == "choice":
        return rng.choice(args)
    raise SweepError(f"monte_carlo.{key}: unknown distribution '{kind}' (uniform, normal, loguniform, choice)")


def expand(point):
    """A grid point with its groups spread: a grid key whose values are
    tables (e.g. `controller = [{ "controller.mode" = 0, "controller.design" = 0 }, ...]`)
    sets every key of the chosen table together; the group's own name is
    not a setting."""
    out = {}
    for key, value in point.items():
        if isinstance(value, dict):
            if not value:
                raise SweepError(f"grid.{key}: an empty group")
            out |= value
        else:
            out[key] = value
    return out


def load_sweep(path, quick=False):
    """The sweep file and its cases: a list of dicts with `id`, `variant`
    and `settings` (key -> value), in a fixed order. `quick`: the file's
    [quick] table replaces its `set` and `grid` entries (a smoke test)."""
    path = pathlib.Path(path).resolve()
    with open(path, "rb") as f:
        doc = tomllib.load(f)
    unknown = set(doc) - {"name", "scenario", "set", "grid", "monte_carlo", "variants", "quick"}
    if unknown:
        raise SweepError(f"{path}: unknown keys {sorted(unknown)}")
    if "scenario" not in doc:
        raise SweepError(f"{path}: no scenario")
    scenario = (path.parent / doc["scenario"]).resolve()
    if not scenario.is_file():
        raise SweepError(f"{path}: scenario {scenario} is not a file")
    fixed = dict(doc.get("set", {}))
    grid = dict(doc.get("grid", {}))
    if quick:
        fixed |= doc.get("quick", {}).get("set", {})
        grid |= doc.get("quick", {}).get("grid", {})
    for key, values in grid.items():
        if not (isinstance(values, list) and values):
            raise SweepError(f"grid.{key}: give a non-empty list of values")
    mc = dict(doc.get("monte_carlo", {}))
    samples, seed = int(mc.pop("samples", 0)), int(mc.pop("seed", 0))
    variants = doc.get("variants", ["controlled"])
    if not variants or any(v not in VARIANTS for v in variants):
        raise SweepError(f"{path}: variants must be some of {VARIANTS}")
    points = [expand(dict(zip(grid, combo))) for combo in itertools.product(*grid.values())]
    cases = []
    for point in points:
        draws = [{}] if samples == 0 else []
        for k in range(samples):
            # Each sample's draws depend on the seed and its index only.
            rng = random.Random(f"{seed}:{k}")
            draws.append({key: draw(rng, key, spec) for key, spec in sorted(mc.items())} | {"sample": k})
        for d in draws:
            sample = d.pop("sample", None)
            settings = fixed | point | d
            for variant in variants:
                ident = {"variant": variant, "settings": settings, "sample": sample}
                digest = hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()[:16]
                cases.append({"id": digest, "variant": variant, "settings": settings, "sample": sample,
                              "grid": point})
    return {"name": doc.get("name", path.stem), "scenario": str(scenario), "cases": cases}


def case_command(stewart, scenario, case, design_dir=None):
    """The `stewart case` command line of one case."""
    cmd = [str(stewart), "case", str(scenario)]
    for key, value in case["settings"].items():
        cmd += ["--set", f"{key}={toml_value(value)}"]
    if case["variant"] == "uncontrolled":
        cmd.append("--uncontrolled")
    elif design_dir:
        cmd += ["--design-dir", str(design_dir)]
    return cmd


def run_command(cmd, root):
    """What a worker runs: the case's subprocess (the standard library's
    own function, so a worker needs nothing of this file)."""
    return subprocess.run(cmd, capture_output=True, text=True, cwd=root)


def case_result(case, done):
    """The case's identity and its JSON line, whatever happened."""
    lines = done.stdout.strip().splitlines()
    try:
        out = json.loads(lines[-1])
    except (IndexError, json.JSONDecodeError):
        out = {"status": "error", "reason": f"stewart case exited {done.returncode}: {done.stderr.strip()[-2000:]}"}
    return {"id": case["id"], "variant": case["variant"], "sample": case["sample"],
            "settings": case["settings"], "grid": case["grid"]} | out


def write_case(cases_dir, result):
    """Writes one case's file (to a temporary name, then renamed)."""
    target = cases_dir / f"{result['id']}.json"
    tmp = target.with_suffix(".tmp")
    tmp.write_text(json.dumps(result, sort_keys=True))
    tmp.replace(target)


def gather(out, sweep):
    """Every finished case of the sweep, in the sweep's order, into
    results.parquet and results.csv (one row per case)."""
    import csv

    import pyarrow as pa
    import pyarrow.parquet as pq

    rows = []
    for case in sweep["cases"]:
        f = out / "cases" / f"{case['id']}.json"
        if f.exists():
            rows.append(json.loads(f.read_text()))
    keys = sorted({k for r in rows for k in r["settings"]})
    columns = ["id", "variant", "sample"] + keys + ["status"] + FIGURES + ["wall_time", "reason"]
    table = [{c: (r["settings"].get(c) if c in keys else r.get(c)) for c in columns} for r in rows]
    pq.write_table(pa.Table.from_pylist(table), out / "results.parquet",
                   compression="zstd")
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(table)
    return rows


def run_on(client, todo, stewart, root, scenario, design_dir, finished):
    """The cases on the cluster, each handed to `finished` as it ends.
    The task is subprocess.run itself: the workers need nothing of this
    file, only the `stewart` binary and the FMUs at the paths given."""
    from dask.distributed import as_completed

    print(f"  Dask: {client.scheduler.address}, {len(client.scheduler_info()['workers'])} workers")
    futures = {client.submit(subprocess.run, case_command(stewart, scenario, c, design_dir),
                             capture_output=True, text=True, cwd=str(root),
                             key=f"case-{c['id']}", pure=False): c for c in todo}
    for fut in as_completed(futures):
        finished(case_result(futures[fut], fut.result()))


def client_for(args):
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def run(args, on_result=None):
    """Runs the sweep file's cases that are not done yet; returns
    (results of this run, counts). `on_result(result, n, client)` is called
    after each case is written (the tests kill a worker from it)."""
    from tqdm import tqdm

    sweep = load_sweep(args.sweep, args.quick)
    name = sweep["name"] + ("_quick" if args.quick else "")
    out = pathlib.Path(args.out or ROOT / "results" / "sweeps" / name).resolve()
    cases_dir = out / "cases"
    if args.fresh and out.exists():
        shutil.rmtree(out)
    cases_dir.mkdir(parents=True, exist_ok=True)
    todo = [c for c in sweep["cases"] if not (cases_dir / f"{c['id']}.json").exists()]
    design_dir = args.design_dir or out / "designs"
    stewart = pathlib.Path(args.stewart or ROOT / "target" / "release" / "stewart")
    root = pathlib.Path(args.root or ROOT)
    done = len(sweep["cases"]) - len(todo)
    print(f"sweep {sweep['name']}: {len(sweep['cases'])} cases, {done} already done, {len(todo)} to run -> {out}")
    results = []
    # Drawn on a terminal; off one (a CI log) only the summary lines.
    bar = tqdm(total=len(todo), unit="case", disable=True if args.quiet or not todo else None)

    client = None

    def finished(r):
        write_case(cases_dir, r)
        results.append(r)
        bar.update(1)
        if r["status"] != "ok":
            why = r.get("reason", "")
            bar.write(f"  case {r['id']} {r['variant']} {r['settings']}: {r['status']}: "
                      + (why if len(why) < 400 else why[:150] + " ... " + why[-250:]))
        if on_result:
            on_result(r, len(results), client)

    started = time.monotonic()
    try:
        if args.serial:
            for c in todo:
                done = run_command(case_command(stewart, sweep["scenario"], c, design_dir), root)
                finished(case_result(c, done))
        elif todo:
            client, cluster = client_for(args)
            try:
                run_on(client, todo, stewart, root, sweep["scenario"], design_dir, finished)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    finally:
        # Interrupted or not, what is done is in the tables.
        bar.close()
        rows = gather(out, sweep)
    elapsed = time.monotonic() - started
    failed = sum(r["status"] != "ok" for r in rows)
    print(f"sweep {sweep['name']}: {len(results)} run in {elapsed:.1f} s, {len(rows)} of {len(sweep['cases'])} done, "
          f"{failed} failed; {out / 'results.parquet'}")
    return results, {"run": len(results), "done": len(rows), "failed": failed, "seconds": elapsed, "out": out}


def parser():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", help="the sweep file (TOML)")
    ap.add_argument("--out", help="results directory (default results/sweeps/<name>)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster workers (default: the cores)")
    ap.add_argument("--serial", action="store_true", help="no Dask: run the cases one after another here")
    ap.add_argument("--stewart", help="the stewart binary the workers run (default target/release/stewart)")
    ap.add_argument("--root", help="the project directory on the workers (default this one)")
    ap.add_argument("--design-dir", help="design_cache_dir of the controlled cases (default <out>/designs)")
    ap.add_argument("--quick", action="store_true", help="the sweep file's [quick] cases (a smoke test)")
    ap.add_argument("--fresh", action="store_true", help="delete the sweep's earlier results first (no resume)")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def main():
    args = parser().parse_args()
    try:
        run(args)
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
