#!/usr/bin/env bash
# All tests: formatting, lints, Rust unit and integration tests of every
# crate (the FMUs loaded through the `fmi` crate, their symbols and sizes),
# the same FMU tests for Windows under wine, then the fmpy suite in
# fmu-test/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --all --check
cargo clippy --release --workspace --all-targets -- -D warnings
# `stewart package` builds nothing itself: cargo builds the three FMU
# cdylibs as dependencies of the `stewart` binary it runs.
cargo run --release --quiet -- package
cargo test --release --workspace
# The win64 DLLs under wine (docs/platforms.md): the same Rust master, built
# for Windows, loads them from the .fmu archives through the `fmi` crate;
# tests/platforms.rs compares its closed loops with the linux64 records the
# line above wrote.
cargo test --release --target x86_64-pc-windows-gnu --test platforms --test fmu_abi
.venv/bin/python -m pytest fmu-test -q -p no:cacheprovider
