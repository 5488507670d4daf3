//! `stewart`: packages the FMUs and co-simulates them.
//!
//! - `stewart` (no arguments): package, then co-simulate the three FMUs on
//!   every scenario of the dissertation (sections 5.3.1-5.3.3, Remark 5.1),
//!   each beside its uncontrolled twin; writes `results/*.csv`, `*.png` and
//!   `report.md` and prints the tables.
//! - `stewart run <scenario.toml>`: one scenario file (see scenarios/).
//! - `stewart package`: only write `target/fmu/*.fmu`.
//! - `stewart design`: synthesize and print the gains, poles, mu and solve
//!   time of both designs; writes `results/design.json`.

mod master;
mod plots;
mod report;

use master::Packaged;
use report::{Case, Outcome};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use stewart_fmu::analysis::{deviation_from_locked_ride, Errors, Summary};
use stewart_fmu::cosim::Recording;
use stewart_fmu::scenario::Scenario;

fn fmu_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu")
}

fn package() -> Result<Vec<PathBuf>, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let so = stewart_fmu::package::library_next_to(&exe);
    if !so.exists() {
        return Err(format!(
            "{} not found: build with `cargo build --release` first",
            so.display()
        ));
    }
    let out = stewart_fmu::package::write_all(&so, &fmu_dir()).map_err(|e| e.to_string())?;
    for p in &out {
        println!("wrote {}", p.display());
    }
    Ok(out)
}

/// The scenario's three FMUs through the FMI ABI (see [`stewart_fmu::cosim::run`]
/// for the call order), with a progress bar on the terminal if asked.
fn simulate(sc: &Scenario, progress: bool) -> Result<Recording, String> {
    let mut units = Packaged::load(&fmu_dir())?;
    let mut bar = |done: f64| {
        if progress {
            let n = (done * 40.0).round() as usize;
            eprint!(
                "\r  [{}{}] {:>3.0} %",
                "#".repeat(n),
                " ".repeat(40 - n),
                done * 100.0
            );
            if done >= 1.0 {
                eprintln!();
            }
        }
    };
    let result = stewart_fmu::cosim::run(sc, units.system(), &mut bar);
    if progress && result.is_err() {
        eprintln!();
    }
    result
}

/// Runs one scenario: its CSV, its plots, its summary.
fn run_case(sc: &Scenario, stem: &str, dir: &Path, progress: bool) -> Result<Outcome, String> {
    let rec = simulate(sc, progress)?;
    let path = dir.join(format!("{stem}.csv"));
    let mut csv = std::io::BufWriter::new(std::fs::File::create(&path).map_err(|e| e.to_string())?);
    rec.write_csv(&mut csv)
        .and_then(|_| csv.flush())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let errors = Errors::of(&rec, sc.reference())?;
    let summary = Summary::of(&errors);
    let plots = plots::write(dir, stem, &sc.name, &errors, &summary)?;
    Ok(Outcome {
        summary,
        plots,
        off_ride: deviation_from_locked_ride(&rec)?,
    })
}

fn scenario(stem: &str) -> Result<Scenario, String> {
    Scenario::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{stem}.toml")),
    )
}

/// The main job's scenarios and the stem of each one's uncontrolled twin
/// (derived by [`Scenario::uncontrolled`]; cases sharing a twin share deck,
/// plant and sensors). The ideal-actuator case has none: without friction
/// nothing but the controller holds the platform up.
const MAIN: [(&str, Option<&str>); 11] = [
    ("5_3_1_proposed", Some("5_3_1_uncontrolled")),
    ("5_3_1_dissertation_design", Some("5_3_1_uncontrolled")),
    ("5_3_1_dissertation_ideal_plant", None),
    ("5_3_1_idc_table4", Some("5_3_1_uncontrolled")),
    ("5_3_1_idc_table5", Some("5_3_1_uncontrolled")),
    ("5_3_2_payload", Some("5_3_2_uncontrolled")),
    ("remark_5_1", Some("remark_5_1_uncontrolled")),
    ("remark_5_1_four_harmonics", Some("remark_5_1_uncontrolled")),
    ("5_3_3_proposed", Some("5_3_3_uncontrolled")),
    ("5_3_3_idc_table4", Some("5_3_3_uncontrolled")),
    ("5_3_3_idc_table5", Some("5_3_3_uncontrolled")),
];
const TRIO_5_3_3: [&str; 3] = ["5_3_3_proposed", "5_3_3_idc_table4", "5_3_3_idc_table5"];

fn case(stem: &str, sc: &Scenario, dir: &Path, twin: Option<usize>) -> Case {
    let outcome = run_case(sc, stem, dir, false);
    match &outcome {
        Ok(o) => println!(
            "{:<72} {:>9.4} mm {:>8.4} deg",
            sc.name,
            o.summary.position_rms * 1e3,
            o.summary.attitude_rms.to_degrees()
        ),
        Err(e) => println!("{:<72} stopped: {e}", sc.name),
    }
    Case {
        stem: stem.to_string(),
        name: sc.name.clone(),
        outcome,
        twin,
    }
}

fn run_all(dir: &Path) -> Result<(), String> {
    println!("Three FMUs through the FMI ABI, 0..20 s at 1 ms; steady-state RMS errors over t = 10..20 s");
    let (mut cases, mut twins) = (Vec::new(), Vec::<(Scenario, Case)>::new());
    for (stem, twin_stem) in MAIN {
        let sc = scenario(stem)?;
        let twin = match twin_stem {
            None => None,
            Some(t) => {
                let u = sc.uncontrolled();
                let same = |o: &Scenario| {
                    (&o.deck, &o.plant, o.measured) == (&u.deck, &u.plant, u.measured)
                };
                match twins.iter().position(|(_, c)| c.stem == t) {
                    Some(i) if same(&twins[i].0) => Some(i),
                    Some(_) => {
                        return Err(format!(
                            "{stem}: its twin {t} differs in deck, plant or sensors"
                        ))
                    }
                    None => {
                        let c = case(t, &u, dir, None);
                        twins.push((u, c));
                        Some(twins.len() - 1)
                    }
                }
            }
        };
        cases.push(case(stem, &sc, dir, twin));
    }
    let twins: Vec<Case> = twins.into_iter().map(|(_, c)| c).collect();
    let report = report::write(&cases, &twins, TRIO_5_3_3, "remark_5_1");
    std::fs::write(dir.join("report.md"), &report).map_err(|e| e.to_string())?;
    println!();
    for line in report
        .lines()
        .filter(|l| l.starts_with('|') || l.starts_with("Ratios"))
    {
        println!("{line}");
    }
    println!(
        "trajectories: {0}/*.csv; plots: {0}/*.png; report: {0}/report.md",
        dir.display()
    );
    Ok(())
}

/// `stewart run <scenario.toml>`: one scenario, its trajectories and plots
/// in `results/`, a summary on the terminal.
fn run_scenario(path: &Path) -> Result<(), String> {
    let sc = Scenario::load(path)?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("scenario");
    let dir = PathBuf::from("results");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    println!("{}: 0..{} s at {} s", sc.name, sc.stop_time, sc.step);
    let o = run_case(&sc, stem, &dir, true)?;
    println!(
        "  second half: position error rms {:.4} mm, attitude rms {:.4} deg; largest leg force {:.2} N\n  trajectories: {}/{stem}.csv; plots: {}",
        o.summary.position_rms * 1e3,
        o.summary.attitude_rms.to_degrees(),
        o.summary.max_force,
        dir.display(),
        o.plots.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
    );
    Ok(())
}

fn design() -> Result<(), String> {
    use stewart_fmu::control::controller::ControllerParams;
    let mut json = String::from("{\n");
    for (label, friction) in [("friction_aware", 50.0), ("dissertation", 0.0)] {
        let p = ControllerParams {
            design_friction: friction,
            ..ControllerParams::default()
        };
        let g = p.synthesize()?;
        println!("== {label} design (design_friction = {friction} N s/m): mu = {:.6}, slowest pole {:.4}, Clarabel {:.1} ms", g.mu, g.slowest_pole, g.solve_time * 1e3);
        for (kind, designs) in [
            ("K (translation)", &g.translation),
            ("K_rt (rotation)", &g.rotation),
        ] {
            for (axis, d) in ["x", "y", "z"].iter().zip(designs.iter()) {
                let k: Vec<String> = d.k.iter().map(|x| format!("{x:.4}")).collect();
                println!("  {kind} {axis}: [{}]", k.join(", "));
                let poles: Vec<String> = d
                    .poles
                    .iter()
                    .map(|z| format!("{:.4}{:+.4}i", z.re, z.im))
                    .collect();
                let inside = d.poles.iter().all(|z| d.region.contains(*z));
                let r = d.region;
                println!("      poles: {}", poles.join(" "));
                println!(
                    "      all in the region |s + {:.2}| < {:.2}, Re s < -{:.3}: {}",
                    r.centre,
                    r.radius,
                    r.xi,
                    if inside { "yes" } else { "NO" }
                );
            }
        }
        json += &format!(
            "  \"{label}\": {{\"design_friction\": {friction}, \"mu\": {}, \"slowest_pole\": {}, \"solve_time\": {}, \"K\": {:?}, \"K_rt\": {:?}}},\n",
            g.mu,
            g.slowest_pole,
            g.solve_time,
            g.translation.iter().map(|d| d.k.as_slice().to_vec()).collect::<Vec<_>>(),
            g.rotation.iter().map(|d| d.k.as_slice().to_vec()).collect::<Vec<_>>()
        );
    }
    json = json.trim_end_matches(",\n").to_string() + "\n}\n";
    std::fs::create_dir_all("results").map_err(|e| e.to_string())?;
    std::fs::write("results/design.json", json).map_err(|e| e.to_string())?;
    println!("wrote results/design.json");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package().map(|_| ()),
        Some("design") => design(),
        Some("run") => match args.get(1) {
            Some(file) => package().and_then(|_| run_scenario(Path::new(file))),
            None => Err("usage: stewart run <scenario.toml>".into()),
        },
        None => package().and_then(|_| {
            let dir = PathBuf::from("results");
            std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
            run_all(&dir)
        }),
        Some(other) => Err(format!(
            "unknown command '{other}'; use no argument (main job), 'package' or 'design'"
        )),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Needs the packaged FMUs (`cargo run --release -- package`, as
    /// scripts/test.sh does before `cargo test`).
    #[test]
    fn a_refused_parameter_reaches_the_user_with_the_fmus_reason() {
        let sc = Scenario::parse("stop_time = 0.01\n[plant]\nm = -1.0\n").unwrap();
        let err = simulate(&sc, false).unwrap_err();
        assert!(err.contains("plant: ") && err.contains("'m'"), "{err}");
    }
}
