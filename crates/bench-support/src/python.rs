//! The benches' Python: `.venv`'s interpreter with
//! `benches/requirements-bench.txt` installed (CVXPY, SCS, MuJoCo peers).

use std::process::Command;

/// The interpreter's path once `import` succeeds in it, installing the
/// bench requirements into `.venv` first if it does not; or why not.
pub fn bench_python(import: &str) -> Result<String, String> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let py = format!("{root}/.venv/bin/python");
    let have = |py: &str| {
        Command::new(py)
            .args(["-c", &format!("import {import}")])
            .status()
            .is_ok_and(|s| s.success())
    };
    if have(&py) {
        return Ok(py);
    }
    let installed = Command::new(format!("{root}/.venv/bin/pip"))
        .args([
            "install",
            "-q",
            "-r",
            &format!("{root}/benches/requirements-bench.txt"),
        ])
        .status()
        .is_ok_and(|s| s.success());
    if installed && have(&py) {
        Ok(py)
    } else {
        Err("could not install benches/requirements-bench.txt into .venv (run scripts/setup.sh first)".into())
    }
}
