//! The 20 s, 1 kHz, three-FMU co-simulation of scenario 5_3_1_proposed:
//! through the FMI C ABI (the packaged .fmu files loaded by the `fmi` crate,
//! the `stewart` binary's master) and in-process (the same three models
//! behind the crate's Rust-level instance, no C ABI, no shared library, no
//! importer), with the same loop and call order. Checks that both record the
//! same trajectories bit for bit, then prints medians: wall time, real-time
//! factor, the setup part (load, instantiate, synthesize the gains at
//! initialization), the cost per communication step, and the ratios.
//!
//! `cargo bench --bench cosim` (after `cargo build --release`, which builds
//! the FMU library).

use stewart::master;

use std::path::Path;
use stewart::master::cosim::{run, run_direct, Recording};
use stewart::master::scenario::Scenario;

use bench_support::timing;
use timing::time_warm;

fn through_abi(dir: &Path, sc: &Scenario) -> Recording {
    let mut units = master::Packaged::load(dir, false).expect("load the FMUs");
    run(sc, units.system(), &mut |_| {}).expect("co-simulation through the ABI")
}

fn in_process(sc: &Scenario) -> Recording {
    run_direct(sc).expect("in-process co-simulation")
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let profile = stewart::package::profile_dir(&exe);
    let dir = std::env::temp_dir().join("stewart_bench_cosim");
    stewart::package::write_all(&profile, &dir).expect("package the FMUs");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/5_3_1_proposed.toml");
    let sc = Scenario::load(&file).unwrap();
    let setup_only = Scenario {
        stop_time: sc.step,
        ..sc.clone()
    };
    let steps = (sc.stop_time / sc.step).round();

    let (abi, rec_abi) = time_warm(5, || through_abi(&dir, &sc));
    let (direct, rec_direct) = time_warm(5, || in_process(&sc));
    let (abi_setup, _) = time_warm(5, || through_abi(&dir, &setup_only));
    let (direct_setup, _) = time_warm(5, || in_process(&setup_only));
    let identical = rec_abi == rec_direct;
    println!(
        "{}: {} s at {} s, {} communication steps, three FMUs, medians of 5",
        sc.name, sc.stop_time, sc.step, steps
    );
    println!(
        "  trajectories through the ABI and in-process identical bit for bit: {identical} ({} rows x {} columns)",
        rec_abi.rows.len(),
        rec_abi.names.len()
    );
    for (label, total, setup) in [
        ("through FMI ABI", abi, abi_setup),
        ("in-process     ", direct, direct_setup),
    ] {
        println!(
            "  {label}: {total:7.3} s wall, real-time factor {:6.1}; setup {:6.3} s; {:6.2} us per step",
            sc.stop_time / total,
            setup,
            (total - setup) / steps * 1e6
        );
    }
    println!(
        "  ABI / in-process: whole run {:.3}, per step {:.3} (the FMI overhead)",
        abi / direct,
        (abi - abi_setup) / (direct - direct_setup)
    );
    assert!(identical, "the ABI and in-process runs differ");
}
