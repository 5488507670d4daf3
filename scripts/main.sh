#!/usr/bin/env bash
# The main job on a fresh machine: install what the build needs, then
# `cargo run --release`, which builds the FMU libraries (dependencies of the
# `stewart` binary), packages them and co-simulates every scenario.
# Arguments go to `stewart` (for example `--quick`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --release -- "$@"
