#!/usr/bin/env bash
# The main job on a fresh machine: install what the build needs, build,
# package the FMUs and run the co-simulation (`cargo run --release`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --release -- "$@"
