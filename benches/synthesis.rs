//! Synthesis cost: Theorem 4.1 (translation) split per axis against the
//! same problem written whole (21 states), and the whole problem in CVXPY
//! with its Clarabel and SCS back ends; Theorem 4.3 (rotation) per axis.
//! Model building is included. Prints medians, ratios and the optima, and
//! checks that they agree to 1e-4 relative.
//!
//! `cargo bench --bench synthesis` (installs cvxpy, clarabel and scs from
//! benches/requirements-bench.txt into .venv when missing; the full Rust
//! problem takes tens of seconds per solve).

use bench_support::python;
use bench_support::timing;
use std::process::Command;
use stewart_control::control::translational::{
    full_translational_model, synthesize, synthesize_axis, AxisSpec, Objective,
};
use timing::time;

fn matrix_json(m: &nalgebra::DMatrix<f64>) -> String {
    let rows: Vec<String> = (0..m.nrows())
        .map(|i| {
            format!(
                "[{}]",
                (0..m.ncols())
                    .map(|j| format!("{:e}", m[(i, j)]))
                    .collect::<Vec<_>>()
                    .join(",")
            )
        })
        .collect();
    format!("[{}]", rows.join(","))
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let spec = AxisSpec::dissertation();
    let (t_split, mu_split) = time(5, || {
        (0..3)
            .map(|_| synthesize_axis(&spec).unwrap().mu)
            .fold(0.0, f64::max)
    });
    let (t_full, mu_full) = time(3, || {
        let (model, t) = full_translational_model(&spec);
        synthesize(&model, &t, &spec.region, spec.margin, Objective::HInfinity)
            .unwrap()
            .mu
    });
    let (t_all, _) = time(5, || {
        stewart_controller_fmu::default_params()
            .synthesize()
            .unwrap()
    });
    println!("Theorem 4.1, translation, dissertation preset (medians):");
    println!(
        "  split into 3 axes (7 states each): {:9.3} s, mu {mu_split:.8}",
        t_split
    );
    println!(
        "  written whole (21 states):         {:9.3} s, mu {mu_full:.8}",
        t_full
    );
    println!("  whole / split time ratio: {:.1}", t_full / t_split);
    println!("all six syntheses of the default controller (translation and rotation, friction-aware): {t_all:.3} s");
    assert!(
        (mu_split - mu_full).abs() < 1e-4 * mu_split,
        "split and whole optima differ"
    );

    let (model, t) = full_translational_model(&spec);
    let json = format!(
        "{{\"a\": {}, \"b\": {}, \"t\": {}, \"radius\": {}, \"centre\": {}, \"xi\": {}, \"margin\": {}}}",
        matrix_json(&model.a),
        matrix_json(&model.b_u),
        matrix_json(&t),
        spec.region.radius,
        spec.region.centre,
        spec.region.xi,
        spec.margin
    );
    let root = env!("CARGO_MANIFEST_DIR");
    let data = std::env::temp_dir().join("theorem41_full.json");
    std::fs::write(&data, json).unwrap();
    let py = match python::bench_python("cvxpy, clarabel, scs") {
        Ok(py) => py,
        Err(e) => {
            println!("CVXPY comparison skipped: {e}");
            return;
        }
    };
    let out = Command::new(&py)
        .arg(format!("{root}/benches/synthesis_cvxpy.py"))
        .arg(&data)
        .arg("3")
        .output()
        .expect("python");
    if !out.status.success() {
        println!(
            "CVXPY comparison failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        return;
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let field = |solver: &str, key: &str| -> f64 {
        let s = &text[text.find(&format!("\"{solver}\"")).unwrap()..];
        let s = &s[s.find(&format!("\"{key}\": ")).unwrap() + key.len() + 4..];
        s[..s.find([',', '}']).unwrap()].trim().parse().unwrap()
    };
    for solver in ["clarabel", "scs"] {
        let (ts, gamma) = (field(solver, "median_s"), field(solver, "gamma"));
        let mu = gamma.max(0.0).sqrt();
        let agree = (mu - mu_full).abs() < 1e-4 * mu_full;
        println!(
            "  CVXPY + {solver:<8} whole: {ts:9.3} s, mu {mu:.8} (agrees to 1e-4: {}); ours whole / CVXPY time ratio {:.2}, ours split / CVXPY {:.4}",
            if agree { "yes" } else { "NO" },
            t_full / ts,
            t_split / ts
        );
    }
}
