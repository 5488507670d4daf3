//! `stewart`: packages the FMUs and co-simulates them.
//!
//! - `stewart` (no subcommand): the main job. Package, then co-simulate the
//!   three FMUs on every scenario of the dissertation (sections 5.3.1-5.3.3,
//!   Remark 5.1), each beside its uncontrolled twin; writes `results/*.parquet`,
//!   `*.png` and `report.md` and prints the tables. `--quick`: one scenario
//!   and its twin, 4 s, for a smoke test of the whole chain.
//! - `stewart run <scenario.toml>`: one scenario file (see scenarios/).
//! - `stewart package`: only write `target/fmu/*.fmu` and the SSP.
//! - `stewart case <scenario.toml> --set section.variable=value ...`: one
//!   case of a sweep (scripts/sweep.py), its figures as one JSON line.
//! - `stewart variables`: print docs/variables.md from the modelDescriptions.
//! - `stewart design`: synthesize and print the gains, poles, mu and solve
//!   time of both designs; writes `results/design.json`.

mod report;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use report::{Case, Outcome};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use stewart::analysis::{deviation_from_locked_ride, Errors, SeaFigures, Summary};
use stewart::master::cosim::Recording;
use stewart::master::scenario::Scenario;
use stewart::master::sensors::Sensors;
use stewart::master::Packaged;

#[derive(Parser)]
#[command(
    name = "stewart",
    version,
    about = "Ship-mounted Stewart platform FMUs: package, co-simulate, report"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Main job only: one scenario (5_3_1_proposed) and its uncontrolled
    /// twin, 4 s, with their report: a quick check of the whole chain.
    #[arg(long)]
    quick: bool,
    /// Where results (Parquet records, PNG, report.md, design.json) are written.
    #[arg(long, default_value = "results", global = true)]
    results: PathBuf,
    /// Also write every record as CSV beside its Parquet file (large: a
    /// 20 s run at 1 kHz is about 30 MB of CSV).
    #[arg(long, global = true)]
    csv: bool,
    /// The platforms the FMUs carry binaries for, FMI folder names
    /// separated by commas (`linux64`, `win64`); default every platform,
    /// or `STEWART_PLATFORMS` when set. The other platforms' libraries are
    /// built with cargo for their targets when packaging; `linux64` alone
    /// is the quick edit loop.
    #[arg(long, global = true)]
    platforms: Option<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Write target/fmu/*.fmu and target/fmu/StewartSystem.ssp.
    Package,
    /// Run one scenario file: its CSV, figures and a summary.
    Run {
        /// A scenario file, for example scenarios/5_3_1_proposed.toml.
        scenario: PathBuf,
    },
    /// Synthesize both designs and print gains, poles and solve time.
    Design,
    /// Print docs/variables.md as the modelDescriptions give it.
    Variables,
    /// Run scenarios in-process with the plant's exponential integrator
    /// (the default) and with RK4, print how far their trajectories and
    /// RMS figures lie apart, and write it to RESULTS/integrator.md.
    IntegratorCheck {
        /// Scenario files (default: every file in scenarios/).
        scenarios: Vec<PathBuf>,
    },
    /// Run one case of a sweep and print its figures as one JSON line:
    /// `status` "ok" with RMS and largest errors, forces and stroke used, or
    /// "failed" with the FMU's reason. Packages nothing: it runs the FMUs
    /// in target/fmu as they are (`stewart package` writes them).
    Case {
        /// The scenario the case varies.
        scenario: PathBuf,
        /// `KEY=VALUE`: a top-level key (`stop_time=60`) or
        /// `section.variable` (`plant.leg_friction=30`,
        /// `ship.hs=2.5`), VALUE in TOML. Repeatable.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Run the scenario's uncontrolled twin instead.
        #[arg(long)]
        uncontrolled: bool,
        /// Also write the run's record to this Parquet file.
        #[arg(long)]
        record: Option<PathBuf>,
        /// Keep the controller's designs in this directory (created if
        /// missing; the controller's `design_cache_dir`), so the cases of a
        /// sweep solve each design once.
        #[arg(long)]
        design_dir: Option<PathBuf>,
    },
}

fn fmu_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu")
}

/// Packages the FMU libraries cargo built beside this executable, for this
/// platform, and those of every other platform in `platforms` (built here
/// with cargo for their targets).
fn package(platforms: &str) -> Result<Vec<PathBuf>, String> {
    use stewart::package::{build_libraries, platforms_named, write_all_platforms};
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let profile = stewart::package::profile_dir(&exe);
    let builds = platforms_named(platforms)?
        .into_iter()
        .map(|p| build_libraries(&profile, p).map(|dir| (p, dir)))
        .collect::<Result<Vec<_>, _>>()?;
    let out = write_all_platforms(&builds, &fmu_dir())?;
    for p in &out {
        println!("wrote {}", p.display());
    }
    Ok(out)
}

fn progress_bar(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(len);
    let style = ProgressStyle::with_template("  {msg} [{bar:40}] {percent:>3} % {elapsed_precise}")
        .expect("template")
        .progress_chars("#> ");
    bar.set_style(style);
    bar.set_message(what.to_string());
    bar
}

/// The scenario's three FMUs through the FMI ABI (see [`stewart::master::cosim::run`]
/// for the call order), with a progress bar on the terminal if asked.
fn simulate(sc: &Scenario, progress: bool) -> Result<Recording, String> {
    let mut units = Packaged::load(&fmu_dir(), sc.ship.is_some())?;
    let bar = progress.then(|| progress_bar(1000, "simulating"));
    let mut report = |done: f64| {
        if let Some(b) = &bar {
            b.set_position((done * 1000.0).round() as u64);
        }
    };
    let result = stewart::master::cosim::run(sc, units.system(), &mut report);
    if let Some(b) = bar {
        if result.is_ok() {
            b.finish();
        } else {
            b.abandon();
        }
    }
    result
}

/// The steady-state RMS position and attitude residual of a controlled
/// ship case on a still sea with its sensors ([`Scenario::still_twin`]);
/// none with ideal sensors or without a controller.
fn sensing_floor(sc: &Scenario) -> Result<Option<(f64, f64)>, String> {
    let uncontrolled = sc
        .controller
        .iter()
        .any(|(n, v)| n == "mode" && *v == stewart::master::scenario::Value::Integer(2));
    let still = match sc.still_twin() {
        Some(still) if sc.sensors != Sensors::Ideal && !uncontrolled => still,
        _ => return Ok(None),
    };
    let rec = simulate(&still, false)?;
    let summary = Summary::of(&Errors::of(&rec, still.reference())?);
    Ok(Some((summary.position_rms, summary.attitude_rms)))
}

/// Runs one scenario: its CSV, its plots, its summary.
fn run_case(
    sc: &Scenario,
    stem: &str,
    dir: &Path,
    progress: bool,
    csv: bool,
) -> Result<Outcome, String> {
    let rec = simulate(sc, progress)?;
    stewart::master::record_file::write_parquet(
        &rec,
        &sc.name,
        &dir.join(format!("{stem}.parquet")),
    )?;
    if csv {
        let path = dir.join(format!("{stem}.csv"));
        let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        rec.write_csv(std::io::BufWriter::new(file))
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let errors = Errors::of(&rec, sc.reference())?;
    let summary = Summary::of(&errors);
    let mut plots = report::plots::write(dir, stem, &sc.name, &errors, &summary)?;
    let sea = match &sc.ship {
        Some(ship) => {
            let stroke = (sc.plant_real("stroke_min"), sc.plant_real("stroke_max"));
            let scale = ship.froude_scale();
            // Four times the sea's peak frequency at the model's scale.
            let f_max = 4.0 * scale.sqrt() / ship.motion_real("tp");
            plots.push(report::plots::write_sea(
                dir, stem, &sc.name, &rec, &summary, f_max,
            )?);
            let figures =
                SeaFigures::of(&rec, &summary, stroke, sc.plant_real("force_limit"), scale)?;
            Some(SeaFigures {
                floor: sensing_floor(sc)?,
                ..figures
            })
        }
        None => None,
    };
    Ok(Outcome {
        summary,
        plots,
        off_ride: deviation_from_locked_ride(&rec)?,
        sea,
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
const MAIN: [(&str, Option<&str>); 19] = [
    ("5_3_1_proposed", Some("5_3_1_uncontrolled")),
    ("5_3_1_dissertation_design", Some("5_3_1_uncontrolled")),
    (
        "5_3_1_dissertation_design_feedforward",
        Some("5_3_1_uncontrolled"),
    ),
    ("5_3_1_dissertation_ideal_plant", None),
    ("5_3_1_idc_table4", Some("5_3_1_uncontrolled")),
    ("5_3_1_idc_table4_feedforward", Some("5_3_1_uncontrolled")),
    ("5_3_1_idc_table5", Some("5_3_1_uncontrolled")),
    ("5_3_1_idc_table5_feedforward", Some("5_3_1_uncontrolled")),
    ("5_3_2_payload", Some("5_3_2_uncontrolled")),
    ("remark_5_1", Some("remark_5_1_uncontrolled")),
    ("remark_5_1_four_harmonics", Some("remark_5_1_uncontrolled")),
    ("5_3_3_proposed", Some("5_3_3_uncontrolled")),
    ("5_3_3_idc_table4", Some("5_3_3_uncontrolled")),
    ("5_3_3_idc_table5", Some("5_3_3_uncontrolled")),
    (
        "sea_hs1_tp8_scale25",
        Some("sea_hs1_tp8_scale25_uncontrolled"),
    ),
    (
        "sea_hs1_tp8_beam_scale25",
        Some("sea_hs1_tp8_beam_scale25_uncontrolled"),
    ),
    (
        "sea_hs2_tp10_scale25",
        Some("sea_hs2_tp10_scale25_uncontrolled"),
    ),
    (
        "sea_hs0p5_tp6_scale25",
        Some("sea_hs0p5_tp6_scale25_uncontrolled"),
    ),
    (
        "fullscale_hs2p5_tp8",
        Some("fullscale_hs2p5_tp8_uncontrolled"),
    ),
];
const TRIO_5_3_3: [&str; 3] = ["5_3_3_proposed", "5_3_3_idc_table4", "5_3_3_idc_table5"];
/// `--quick`: the first case only, this long.
const QUICK_STOP_TIME: f64 = 4.0;

/// Where and how the records are written.
#[derive(Clone, Copy)]
struct Output<'a> {
    dir: &'a Path,
    csv: bool,
}

fn case(stem: &str, sc: &Scenario, out: Output, twin: Option<usize>, bar: &ProgressBar) -> Case {
    bar.set_message(stem.to_string());
    let outcome = run_case(sc, stem, out.dir, false, out.csv);
    bar.inc(1);
    // Printed whether or not the bar is drawn (it is hidden off a terminal).
    let line = match &outcome {
        Ok(o) => format!(
            "{:<72} {:>9.4} mm {:>8.4} deg",
            sc.name,
            o.summary.position_rms * 1e3,
            o.summary.attitude_rms.to_degrees()
        ),
        Err(e) => format!("{:<72} stopped: {e}", sc.name),
    };
    bar.suspend(|| println!("{line}"));
    Case {
        stem: stem.to_string(),
        name: sc.name.clone(),
        outcome,
        twin,
    }
}

/// One case of the main job: its stem, its twin's stem, the scenario.
type MainCase = (&'static str, Option<&'static str>, Scenario);

/// The main job's scenarios (`quick`: the first, shortened).
fn main_scenarios(quick: bool) -> Result<Vec<MainCase>, String> {
    let list = if quick { &MAIN[..1] } else { &MAIN[..] };
    list.iter()
        .map(|(stem, twin)| {
            let mut sc = scenario(stem)?;
            if quick {
                sc.stop_time = QUICK_STOP_TIME;
            }
            Ok((*stem, *twin, sc))
        })
        .collect()
}

/// Every scenario file, sorted, when `given` is empty.
fn scenario_files(given: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    if !given.is_empty() {
        return Ok(given.to_vec());
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

fn integrator_check(given: &[PathBuf], dir: &Path) -> Result<(), String> {
    let files = scenario_files(given)?;
    let bar = progress_bar(files.len() as u64, "exponential against RK4");
    let mut results = Vec::new();
    for path in &files {
        let name = path
            .file_stem()
            .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
        let result =
            Scenario::load(path).and_then(|sc| stewart::analysis::integrator_check::compare(&sc));
        results.push((name, result));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let table = stewart::analysis::integrator_check::table(&results);
    print!("{table}");
    let out = dir.join("integrator.md");
    std::fs::write(&out, &table).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}

fn run_all(out: Output, quick: bool) -> Result<(), String> {
    let dir = out.dir;
    let scenarios = main_scenarios(quick)?;
    let stop_time = scenarios[0].2.stop_time;
    println!(
        "Three FMUs through the FMI ABI, 0..{stop_time} s at 1 ms; steady-state RMS errors over t = {}..{stop_time} s",
        stop_time / 2.0
    );
    let twin_count = {
        let mut t: Vec<&str> = scenarios.iter().filter_map(|s| s.1).collect();
        t.dedup();
        t.sort();
        t.dedup();
        t.len()
    };
    let bar = progress_bar((scenarios.len() + twin_count) as u64, "");
    let (mut cases, mut twins) = (Vec::new(), Vec::<(Scenario, Case)>::new());
    for (stem, twin_stem, sc) in scenarios {
        let twin = match twin_stem {
            None => None,
            Some(t) => {
                let u = sc.uncontrolled();
                let same = |o: &Scenario| {
                    (&o.deck, &o.platform, &o.plant, o.measured, &o.ship)
                        == (&u.deck, &u.platform, &u.plant, u.measured, &u.ship)
                };
                match twins.iter().position(|(_, c)| c.stem == t) {
                    Some(i) if same(&twins[i].0) => Some(i),
                    Some(_) => {
                        return Err(format!(
                            "{stem}: its twin {t} differs in deck, plant or sensors"
                        ))
                    }
                    None => {
                        let c = case(t, &u, out, None, &bar);
                        twins.push((u, c));
                        Some(twins.len() - 1)
                    }
                }
            }
        };
        cases.push(case(stem, &sc, out, twin, &bar));
    }
    bar.finish_and_clear();
    let twins: Vec<Case> = twins.into_iter().map(|(_, c)| c).collect();
    // The maps of the sweeps scripts/main.sh ran before this job.
    let (mut maps, _) = report::sweep::section(dir, quick)?;
    maps += &report::transmissibility::section(dir, quick)?;
    let report = report::write(&cases, &twins, TRIO_5_3_3, "remark_5_1", stop_time, &maps);
    std::fs::write(dir.join("report.md"), &report).map_err(|e| e.to_string())?;
    println!();
    for line in report
        .lines()
        .filter(|l| l.starts_with('|') || l.starts_with("Ratios"))
    {
        println!("{line}");
    }
    println!(
        "records: {0}/*.parquet; plots: {0}/*.png; report: {0}/report.md",
        dir.display()
    );
    Ok(())
}

/// `stewart run <scenario.toml>`: one scenario, its trajectories and plots
/// in the results directory, a summary on the terminal.
fn run_scenario(path: &Path, out: Output) -> Result<(), String> {
    let dir = out.dir;
    let sc = Scenario::load(path)?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("scenario");
    println!("{}: 0..{} s at {} s", sc.name, sc.stop_time, sc.step);
    let o = run_case(&sc, stem, dir, true, out.csv)?;
    println!(
        "  second half: position error rms {:.4} mm, attitude rms {:.4} deg; largest leg force {:.2} N\n  record: {}/{stem}.parquet; plots: {}",
        o.summary.position_rms * 1e3,
        o.summary.attitude_rms.to_degrees(),
        o.summary.max_force,
        dir.display(),
        o.plots.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
    );
    if let Some((p, a)) = o.sea.as_ref().and_then(|f| f.floor) {
        println!(
            "  sensing floor (still sea, same sensors): position rms {:.4} mm, attitude rms {:.4} deg",
            p * 1e3,
            a.to_degrees()
        );
    }
    Ok(())
}

/// `stewart case`: one JSON line, whatever the case's outcome.
fn run_sweep_case(path: &Path, set: &[String], uncontrolled: bool, record: Option<&Path>) {
    let t0 = std::time::Instant::now();
    let outcome = Scenario::load_with(path, set).and_then(|sc| {
        let sc = if uncontrolled { sc.uncontrolled() } else { sc };
        let rec = simulate(&sc, false)?;
        if let Some(file) = record {
            stewart::master::record_file::write_parquet(&rec, &sc.name, file)?;
        }
        stewart::master::case::CaseFigures::of(&sc, &rec)
    });
    println!(
        "{}",
        stewart::master::case::json_line(&outcome, t0.elapsed().as_secs_f64())
    );
}

/// The gains and poles of three axes; `disk`: the region has its disk (the
/// robust design places its nominal poles in the half-plane only).
fn print_axes(
    kind: &str,
    designs: &[stewart_control::control::translational::AxisDesign; 3],
    disk: bool,
) {
    for (axis, d) in ["x", "y", "z"].iter().zip(designs.iter()) {
        let k: Vec<String> = d.k.iter().map(|x| format!("{x:.4}")).collect();
        println!("  {kind} {axis}: [{}]", k.join(", "));
        let poles: Vec<String> = d
            .poles
            .iter()
            .map(|z| format!("{:.4}{:+.4}i", z.re, z.im))
            .collect();
        let r = d.region;
        println!("      poles: {}", poles.join(" "));
        if disk {
            let inside = d.poles.iter().all(|z| r.contains(*z));
            println!(
                "      all in the region |s + {:.2}| < {:.2}, Re s < -{:.3}: {}",
                r.centre,
                r.radius,
                r.xi,
                if inside { "yes" } else { "NO" }
            );
        } else {
            let inside = d.poles.iter().all(|z| z.re < -r.xi);
            println!(
                "      all left of Re s = -{:.3}: {}",
                r.xi,
                if inside { "yes" } else { "NO" }
            );
        }
    }
}

fn design(dir: &Path) -> Result<(), String> {
    use stewart_control::control::params::{ControllerParams, Design};
    use stewart_control::control::sampled;
    let mut json = serde_json::Map::new();
    for (label, friction, kind) in [
        ("robust", 50.0, Design::Robust),
        ("friction_aware", 50.0, Design::FrictionAware),
        ("dissertation", 0.0, Design::Robust),
    ] {
        let p = ControllerParams {
            design_friction: friction,
            design: kind,
            ..stewart_controller_fmu::default_params()
        };
        let g = p.synthesize()?;
        println!("== {label} design (design_friction = {friction} N s/m): mu = {:.6}, slowest pole {:.4}, Clarabel {:.1} ms", g.mu, g.slowest_pole, g.solve_time * 1e3);
        if kind == Design::Robust && friction > 0.0 {
            println!("  sampled at 1 ms, spectral radius on each plant of the envelope (ordered / Jacobi):");
            for at in sampled::plant_points(&p) {
                let r = sampled::sampled_radius_at(&p, &g, 1e-3, &at);
                println!("    {at}: {:.6} / {:.6}", r.ordered, r.jacobi);
            }
        }
        let disk = !(kind == Design::Robust && friction > 0.0);
        print_axes("K (translation)", &g.translation, disk);
        print_axes("K_rt (rotation)", &g.rotation, disk);
        let gains = |ds: &[stewart_control::control::translational::AxisDesign; 3]| {
            ds.iter()
                .map(|d| d.k.as_slice().to_vec())
                .collect::<Vec<_>>()
        };
        json.insert(
            label.to_string(),
            serde_json::json!({
                "design_friction": friction,
                "mu": g.mu,
                "slowest_pole": g.slowest_pole,
                "solve_time": g.solve_time,
                "K": gains(&g.translation),
                "K_rt": gains(&g.rotation),
            }),
        );
    }
    let path = dir.join("design.json");
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    std::fs::write(&path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let dir = cli.results.clone();
    // Every platform unless told otherwise; one scenario's run loads this
    // platform's FMUs only and packages those.
    let platforms = cli
        .platforms
        .clone()
        .or_else(|| std::env::var("STEWART_PLATFORMS").ok())
        .unwrap_or_default();
    let host_only = cli
        .platforms
        .clone()
        .unwrap_or_else(|| stewart::package::HOST.folder.to_string());
    let out = Output {
        dir: &dir,
        csv: cli.csv,
    };
    let result = std::fs::create_dir_all(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))
        .and_then(|_| match &cli.command {
            Some(Command::Package) => package(&platforms).map(|_| ()),
            Some(Command::Design) => design(&dir),
            Some(Command::Variables) => stewart::package::variables_doc::document(&stewart::MODELS)
                .map(|page| print!("{page}")),
            Some(Command::IntegratorCheck { scenarios }) => integrator_check(scenarios, &dir),
            Some(Command::Run { scenario }) => {
                package(&host_only).and_then(|_| run_scenario(scenario, out))
            }
            Some(Command::Case {
                scenario,
                set,
                uncontrolled,
                record,
                design_dir,
            }) => {
                let mut set = set.clone();
                if let Some(d) = design_dir {
                    std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
                    let text = toml::Value::String(d.to_string_lossy().into_owned());
                    set.push(format!("controller.design_cache_dir={text}"));
                }
                run_sweep_case(scenario, &set, *uncontrolled, record.as_deref());
                Ok(())
            }
            None => package(&platforms).and_then(|_| run_all(out, cli.quick)),
        });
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

    #[test]
    fn the_command_line_parses_as_documented() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
        let cli = Cli::try_parse_from(["stewart", "--quick"]).unwrap();
        assert!(cli.quick && cli.command.is_none());
        let cli = Cli::try_parse_from(["stewart", "run", "scenarios/x.toml"]).unwrap();
        assert!(matches!(cli.command, Some(Command::Run { .. })));
        assert!(Cli::try_parse_from(["stewart", "frobnicate"]).is_err());
    }
}
