#!/usr/bin/env bash
# The main job on a fresh machine: install what the build needs, build the
# FMU libraries and the `stewart` master and package the FMUs, run the
# sweeps of sweeps/ on a Dask LocalCluster (scripts/sweep.py), then
# `cargo run --release`, which co-simulates every scenario and writes the
# report with the sweeps' maps. Arguments go to `stewart` (for example
# `--quick`, which also runs each sweep's small [quick] grid).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo build --release
./target/release/stewart package
quick=()
for a in "$@"; do
  if [ "$a" = "--quick" ]; then quick=(--quick); fi
done
for sweep in sweeps/workability.toml sweeps/robustness.toml sweeps/amplitude.toml; do
  .venv/bin/python scripts/sweep.py "$sweep" --fresh "${quick[@]}"
done
cargo run --release -- "$@"
