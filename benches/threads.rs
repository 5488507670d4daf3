//! Controller instances across threads, through the FMI C ABI: the
//! StewartController library, `--instances N` instances (default 64), run
//! one after another and then split over two threads, as a master that
//! steps many FMUs in a thread pool does. Two workloads:
//!
//! - initialize: every instance has its own design (a distinct
//!   `design_friction`, so no instance takes another's design from the
//!   cache) and solves its LMIs in fmi2ExitInitializationMode, then steps
//!   100 times;
//! - step: every instance shares one design (solved once, before timing)
//!   and steps 20 s at 1 kHz against a moving deck.
//!
//! Then every other FMU (StewartPlatform, BaseMotion, ShipMotion, ShipDeck)
//! the same way: `N` instances at their defaults, each stepping 5 s at
//! 1 ms and reading every Real output after each step.
//!
//! Checks that each instance's outputs are bit-identical in the serial
//! and threaded runs, then prints medians over 3 runs and the speed-up
//! (serial / threaded).
//!
//! `cargo bench --bench threads [-- --instances N]` (after
//! `cargo build --release`, which builds the FMU library).

use fmi::fmi2::import::Fmi2Import;
use std::path::Path;

use bench_support::controllers;
use bench_support::timing;
use controllers::{identical, own_designs, run_one, serial, two_threads, Job};
use timing::median;

/// Median seconds of serial runs (in `one`) and threaded runs (in
/// `other`) of the jobs `make(run)` gives, and whether every threaded run
/// equals its serial run bit for bit. Two loads of the library, so that
/// each solves its designs itself: a design is cached per loaded library.
fn compare(
    one: &Fmi2Import,
    other: &Fmi2Import,
    make: impl Fn(usize) -> Vec<Job>,
) -> (f64, f64, bool) {
    let (mut ts, mut tt, mut same) = (Vec::new(), Vec::new(), true);
    for run in 0..3 {
        let jobs = make(run);
        let t = std::time::Instant::now();
        let a = serial(one, &jobs);
        ts.push(t.elapsed().as_secs_f64());
        let t = std::time::Instant::now();
        let b = two_threads(other, &jobs);
        tt.push(t.elapsed().as_secs_f64());
        same &= identical(&a, &b);
    }
    (median(ts), median(tt), same)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--list") {
        return;
    }
    let n: usize = args
        .iter()
        .position(|a| a == "--instances")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.parse().expect("--instances N"))
        .unwrap_or(64);
    let exe = std::env::current_exe().unwrap();
    let profile = stewart::package::profile_dir(&exe);
    let dir = std::env::temp_dir().join("stewart_bench_threads");
    stewart::package::write_all(&profile, &dir).expect("package the FMUs");
    let fmu = dir.join("StewartController.fmu");
    let load = || -> Fmi2Import { fmi::import::from_path(Path::new(&fmu)).expect("load") };
    let (one, other) = (load(), load());
    // The `fmi` crate opens the library once per instance and closes it
    // with the instance; an instance kept alive keeps each library, and
    // its design cache, loaded for the whole bench (as a master that holds
    // its instances does).
    let _keep =
        [&one, &other].map(|i| i.instantiate_cs("keep", false, false).expect("instantiate"));
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    println!(
        "{n} StewartController instances through the FMI ABI, {cores} cores, medians of 3 runs:"
    );

    let init = |run: usize| own_designs(run * n, n, 100);
    let (s, t, same) = compare(&one, &other, init);
    report("initialize (own design each, 100 steps)", s, t, same);

    let shared =
        |_run: usize| -> Vec<Job> { (0..n).map(|k| (format!("s{k}"), 50.0, 20_000)).collect() };
    for import in [&one, &other] {
        run_one(import, &shared(0)[0]);
    }
    let (s, t, same) = compare(&one, &other, shared);
    report("step (one shared design, 20 s at 1 kHz)", s, t, same);

    for model in ["StewartPlatform", "BaseMotion", "ShipMotion", "ShipDeck"] {
        let fmu = dir.join(format!("{model}.fmu"));
        let load = || -> Fmi2Import { fmi::import::from_path(Path::new(&fmu)).expect("load") };
        let (one, other) = (load(), load());
        let _keep =
            [&one, &other].map(|i| i.instantiate_cs("keep", false, false).expect("instantiate"));
        let outputs = output_vrs(model);
        let (mut ts, mut tt, mut same) = (Vec::new(), Vec::new(), true);
        for _ in 0..3 {
            let t = std::time::Instant::now();
            let a: Vec<Vec<f64>> = (0..n).map(|k| run_model(&one, k, &outputs)).collect();
            ts.push(t.elapsed().as_secs_f64());
            let t = std::time::Instant::now();
            let b = std::thread::scope(|s| {
                let first = s.spawn(|| {
                    (0..n / 2)
                        .map(|k| run_model(&other, k, &outputs))
                        .collect::<Vec<_>>()
                });
                let rest: Vec<_> = (n / 2..n).map(|k| run_model(&other, k, &outputs)).collect();
                let mut out = first.join().expect("thread");
                out.extend(rest);
                out
            });
            tt.push(t.elapsed().as_secs_f64());
            same &= identical(&a, &b);
        }
        report(
            &format!("{model} (defaults, 5 s at 1 kHz, every output read)"),
            median(ts),
            median(tt),
            same,
        );
    }
}

/// The value references of every Real output of `model`.
fn output_vrs(model: &str) -> Vec<u32> {
    stewart::model_info(model)
        .variables
        .iter()
        .filter(|v| {
            v.causality == fmi2_export::description::Causality::Output
                && v.ty == fmi2_export::VarType::Real
        })
        .map(|v| v.vr)
        .collect()
}

/// One instance at its defaults, 5000 steps of 1 ms; every output after each.
fn run_model(import: &Fmi2Import, k: usize, outputs: &[u32]) -> Vec<f64> {
    use fmi::fmi2::instance::{CoSimulation, Common};
    let mut c = import
        .instantiate_cs(&format!("m{k}"), false, false)
        .expect("instantiate");
    c.setup_experiment(None, 0.0, None).expect("setup");
    c.enter_initialization_mode().expect("enter initialization");
    c.exit_initialization_mode().expect("exit initialization");
    let mut out = Vec::with_capacity(outputs.len() * 5000);
    let mut y = vec![0.0; outputs.len()];
    for step in 0..5000 {
        c.do_step(step as f64 * 1e-3, 1e-3, true).expect("step");
        c.get_real(outputs, &mut y).expect("outputs");
        out.extend_from_slice(&y);
    }
    out
}

fn report(what: &str, serial: f64, threaded: f64, same: bool) {
    println!(
        "  {what}: serial {serial:7.3} s, 2 threads {threaded:7.3} s, speed-up {:.2}x; bit-identical: {same}",
        serial / threaded
    );
    assert!(same, "{what}: the threaded run differs from the serial one");
}
