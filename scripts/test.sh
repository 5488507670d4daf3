#!/usr/bin/env bash
# All tests: formatting, lints, Rust unit and integration tests (the FMUs
# loaded through the `fmi` crate), then the fmpy suite in fmu-test/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
# The cdylib (the FMU binary) is built by `cargo build`, not by `cargo test`.
cargo build --release
cargo run --release --quiet -- package
cargo test --release
.venv/bin/python -m pytest fmu-test -q -p no:cacheprovider
