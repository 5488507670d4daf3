#!/usr/bin/env bash
# All tests: formatting, lints, Rust unit and integration tests of every
# crate (the FMUs loaded through the `fmi` crate, their symbols and sizes),
# then the fmpy suite in fmu-test/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --all --check
cargo clippy --release --workspace --all-targets -- -D warnings
# `stewart package` builds nothing itself: cargo builds the three FMU
# cdylibs as dependencies of the `stewart` binary it runs.
cargo run --release --quiet -- package
cargo test --release --workspace
.venv/bin/python -m pytest fmu-test -q -p no:cacheprovider
