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
//! Checks that each instance's leg forces are bit-identical in the serial
//! and threaded runs, then prints medians over 3 runs and the speed-up
//! (serial / threaded).
//!
//! `cargo bench --bench threads [-- --instances N]` (after
//! `cargo build --release`, which builds the FMU library).

use fmi::fmi2::import::Fmi2Import;
use std::path::Path;

#[path = "common/timing.rs"]
mod timing;
use timing::median;
#[path = "common/controllers.rs"]
mod controllers;
use controllers::{identical, own_designs, run_one, serial, two_threads, Job};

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
}

fn report(what: &str, serial: f64, threaded: f64, same: bool) {
    println!(
        "  {what}: serial {serial:7.3} s, 2 threads {threaded:7.3} s, speed-up {:.2}x; bit-identical: {same}",
        serial / threaded
    );
    assert!(same, "{what}: the threaded run differs from the serial one");
}
