//! The FMUs as each platform loads them: this test runs on Linux (linux64
//! libraries) and, cross-built for x86_64-pc-windows-gnu, under wine (win64
//! DLLs), with the Rust master loading the `.fmu` archives through the `fmi`
//! crate in both.
//!
//! Each closed loop writes its record to `target/platform-records/<platform>/`
//! with a fingerprint of the source tree. The Windows run requires the
//! Linux record of the same source (the test command runs Linux first) and
//! compares every recorded column with it; on Linux a Windows record of the
//! same source, when there is one, is compared too.
//!
//! The bound: both platforms run the same Rust code, compiled by the same
//! rustc for the same x86-64 baseline, but their `sin`, `cos`, `exp` and
//! `atan2` come from different C libraries (glibc, MinGW-w64's msvcrt), and
//! their reference LAPACK from different releases and Fortran compilers
//! (Debian's 3.11, and the 3.9 that `netlib-src` builds with MinGW-w64
//! gfortran). The records first differ at the first step, in the last bit
//! of BaseMotion's roll (a `sin`); the stable closed loop carries such
//! differences on without growing them. Measured (docs/platforms.md):
//! about 1e-11 m and 1e-12 rad at most, under 1e-5 of the controlled
//! residual itself. [`RELATIVE`] asks every column to agree to 1e-4 of its
//! own largest magnitude, so every figure the report prints to four
//! significant digits is the same on both platforms.
//!
//! Encoders that count break that continuity: a length at half a count
//! rounds up on one platform and down on the other, the two loops then
//! read lengths a count apart and their samples part, though not their
//! statistics. The sea case is therefore compared twice: with the encoders
//! read without rounding, sample by sample to [`RELATIVE`]; as shipped,
//! every column's mean and RMS to [`STATISTICS`].

use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiStatus;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use stewart::master::scenario::{Scenario, Value};
use stewart::package::{Platform, HOST, PLATFORMS};

/// The largest difference between the platforms' records allowed, relative
/// to the largest magnitude of that column over the run.
const RELATIVE: f64 = 1e-4;

/// Where the encoders count, the largest difference allowed between the
/// platforms' mean of a column (relative to its largest magnitude) and
/// their RMS about it (relative to itself).
const STATISTICS: f64 = 2e-3;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Packages this platform's FMUs from the libraries cargo built for this
/// test run.
fn fmus() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let exe = std::env::current_exe().unwrap();
        let profile = stewart::package::profile_dir(&exe);
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
            .join("platforms")
            .join(HOST.folder);
        stewart::package::write_all(&profile, &dir).unwrap();
        dir
    })
}

/// A fingerprint of every source file the FMUs and the master are built
/// from, so that a record is compared only with one of the same code.
fn source_fingerprint() -> String {
    use std::hash::{Hash, Hasher};
    fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, files);
            } else {
                files.push(p);
            }
        }
    }
    let mut files = Vec::new();
    for d in [
        "src",
        "crates",
        "fmus",
        "modelDescription",
        "scenarios",
        "tests",
    ] {
        walk(&root().join(d), &mut files);
    }
    files.push(root().join("Cargo.lock"));
    let mut named: Vec<(String, PathBuf)> = files
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(root()).unwrap_or(&p).to_path_buf();
            let name = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("/");
            (name, p)
        })
        .collect();
    named.sort();
    let mut h = std::hash::DefaultHasher::new();
    for (name, path) in named {
        name.hash(&mut h);
        // Text with Windows line ends hashes as with Unix ones.
        let bytes = std::fs::read(&path).unwrap_or_default();
        let text: Vec<u8> = bytes.into_iter().filter(|b| *b != b'\r').collect();
        text.hash(&mut h);
    }
    format!("{:016x}", h.finish())
}

fn records_dir(platform: Platform) -> PathBuf {
    root().join("target/platform-records").join(platform.folder)
}

struct Record {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Record {
    /// The last communication point recorded.
    fn end_time(&self) -> f64 {
        self.rows.last().map_or(0.0, |r| r[0])
    }
}

/// Runs `scenario` (its stop time replaced by `stop_time` when given)
/// through this platform's FMUs, writes its record and fingerprint.
fn run_and_record(case: &str, scenario: &str, stop_time: Option<f64>) -> Record {
    run_and_record_with(case, scenario, stop_time, &[])
}

/// [`run_and_record`] with the controller's settings `controller` set after
/// the scenario's own.
fn run_and_record_with(
    case: &str,
    scenario: &str,
    stop_time: Option<f64>,
    controller: &[(&str, f64)],
) -> Record {
    let mut sc = Scenario::load(&root().join("scenarios").join(scenario)).unwrap();
    if let Some(t) = stop_time {
        sc.stop_time = t;
    }
    for (name, x) in controller {
        sc.controller.push((name.to_string(), Value::Real(*x)));
    }
    let mut units = stewart::master::Packaged::load(fmus(), sc.ship.is_some()).unwrap();
    let rec = stewart::master::cosim::run(&sc, units.system(), &mut |_| {}).unwrap();
    let dir = records_dir(HOST);
    std::fs::create_dir_all(&dir).unwrap();
    stewart::master::record_file::write_parquet(&rec, case, &dir.join(format!("{case}.parquet")))
        .unwrap();
    std::fs::write(dir.join(format!("{case}.source")), source_fingerprint()).unwrap();
    Record {
        names: rec.names,
        rows: rec.rows,
    }
}

/// The other platform's record of `case`, when it was made from this
/// source.
fn other_record(platform: Platform, case: &str) -> Option<Record> {
    let dir = records_dir(platform);
    let made_from = std::fs::read_to_string(dir.join(format!("{case}.source"))).ok()?;
    if made_from.trim() != source_fingerprint() {
        return None;
    }
    let (names, rows) =
        stewart::master::record_file::read_parquet(&dir.join(format!("{case}.parquet"))).unwrap();
    Some(Record { names, rows })
}

/// The largest difference of every column between two records, relative to
/// the column's largest magnitude; panics past [`RELATIVE`].
fn assert_records_agree(case: &str, ours: &Record, theirs: &Record, other: Platform) {
    assert_eq!(ours.names, theirs.names, "{case}: the same columns");
    assert_eq!(ours.rows.len(), theirs.rows.len(), "{case}: the same rows");
    let mut worst = (0.0f64, String::new());
    let mut identical = 0;
    for (k, name) in ours.names.iter().enumerate() {
        let scale = ours
            .rows
            .iter()
            .map(|r| r[k].abs())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let diff = ours
            .rows
            .iter()
            .zip(&theirs.rows)
            .map(|(a, b)| (a[k] - b[k]).abs())
            .fold(0.0, f64::max);
        if diff == 0.0 {
            identical += 1;
        }
        if diff / scale > worst.0 {
            worst = (diff / scale, name.clone());
        }
    }
    println!(
        "{case}: {} against {}: {identical} of {} columns bit for bit, the largest relative difference {:.3e} in '{}'",
        HOST.folder,
        other.folder,
        ours.names.len(),
        worst.0,
        worst.1
    );
    assert!(
        worst.0 <= RELATIVE,
        "{case}: {} and {} differ by {:.3e} of the range in '{}'",
        HOST.folder,
        other.folder,
        worst.0,
        worst.1
    );
}

/// The mean and the RMS about it of column `k`.
fn mean_and_rms(rec: &Record, k: usize) -> (f64, f64) {
    let n = rec.rows.len() as f64;
    let mean = rec.rows.iter().map(|r| r[k]).sum::<f64>() / n;
    let var = rec.rows.iter().map(|r| (r[k] - mean).powi(2)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// Every column's mean and RMS agree between two records: the mean to
/// [`STATISTICS`] of the column's largest magnitude, the RMS to
/// [`STATISTICS`] of itself.
fn assert_statistics_agree(case: &str, ours: &Record, theirs: &Record, other: Platform) {
    assert_eq!(ours.names, theirs.names, "{case}: the same columns");
    assert_eq!(ours.rows.len(), theirs.rows.len(), "{case}: the same rows");
    let mut worst = (0.0f64, String::new());
    for (k, name) in ours.names.iter().enumerate() {
        let scale = ours
            .rows
            .iter()
            .map(|r| r[k].abs())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let ((m0, r0), (m1, r1)) = (mean_and_rms(ours, k), mean_and_rms(theirs, k));
        let off = ((m0 - m1).abs() / scale).max((r0 - r1).abs() / r0.max(f64::MIN_POSITIVE));
        if off > worst.0 {
            worst = (off, name.clone());
        }
    }
    println!(
        "{case}: {} against {}: means and RMS agree to {:.3e} at worst, in '{}'",
        HOST.folder, other.folder, worst.0, worst.1
    );
    assert!(
        worst.0 <= STATISTICS,
        "{case}: {} and {} differ by {:.3e} in the mean or RMS of '{}'",
        HOST.folder,
        other.folder,
        worst.0,
        worst.1
    );
}

/// On Windows the Linux record must be there; on Linux a Windows record is
/// compared when one of this source exists.
fn compare_with_other_platforms(case: &str, ours: &Record) {
    compare_with_other_platforms_by(case, ours, assert_records_agree)
}

/// [`compare_with_other_platforms`] by the comparison `agree`.
fn compare_with_other_platforms_by(
    case: &str,
    ours: &Record,
    agree: fn(&str, &Record, &Record, Platform),
) {
    for other in PLATFORMS.into_iter().filter(|p| *p != HOST) {
        match other_record(other, case) {
            Some(theirs) => agree(case, ours, &theirs, other),
            None if cfg!(windows) => panic!(
                "{case}: no {} record of this source in {}: run `cargo test --release --test platforms` on Linux first (scripts/test.sh does)",
                other.folder,
                records_dir(other).display()
            ),
            None => println!("{case}: no {} record of this source yet", other.folder),
        }
    }
}

#[test]
fn the_5_3_1_closed_loop_agrees_across_platforms() {
    let ours = run_and_record("5_3_1_proposed", "5_3_1_proposed.toml", None);
    assert!((ours.end_time() - 20.0).abs() < 1e-9, "the whole 20 s");
    compare_with_other_platforms("5_3_1_proposed", &ours);
}

/// The sea case with its marine sensors, the encoders read without
/// rounding to counts: every step a continuous function of the last bits.
#[test]
fn a_sea_case_with_uncounted_encoders_agrees_across_platforms_sample_by_sample() {
    let case = "sea_hs1_tp8_scale25_10s_uncounted";
    let ours = run_and_record_with(
        case,
        "sea_hs1_tp8_scale25.toml",
        Some(10.0),
        &[("encoder_resolution", 0.0)],
    );
    assert!((ours.end_time() - 10.0).abs() < 1e-9, "the whole 10 s");
    compare_with_other_platforms(case, &ours);
}

/// The sea case as shipped, its encoders counting 1 um: a reading at a
/// half count rounds either way on a last-bit difference, after which the
/// two runs go on from readings a count apart, with the same statistics.
#[test]
fn a_sea_case_as_shipped_agrees_across_platforms_in_every_columns_statistics() {
    let case = "sea_hs1_tp8_scale25_10s";
    let ours = run_and_record(case, "sea_hs1_tp8_scale25.toml", Some(10.0));
    assert!((ours.end_time() - 10.0).abs() < 1e-9, "the whole 10 s");
    compare_with_other_platforms_by(case, &ours, assert_statistics_agree);
}

fn load(info: &fmi2_export::ModelInfo) -> fmi::fmi2::import::Fmi2Import {
    fmi::import::from_path(fmus().join(format!("{}.fmu", info.model_identifier))).unwrap()
}

fn vr(info: &fmi2_export::ModelInfo, name: &str) -> u32 {
    info.named(name).unwrap().vr
}

/// A plant stepped on from a serialized state (get, serialize, deserialize,
/// set) repeats, bit for bit, what it did the first time from there.
#[test]
fn a_serialized_state_restores_the_plant_bit_for_bit() {
    let info = &stewart::stewart_platform::INFO;
    let import = load(info);
    let mut inst = import.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let kick = vr(info, "leg_force[1]");
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = 1e-3;
    let outputs: Vec<u32> = ["p[1]", "p[2]", "p[3]", "q[1]", "q[2]", "q[3]", "q[4]"]
        .iter()
        .map(|n| vr(info, n))
        .collect();
    let run = |inst: &mut fmi::fmi2::instance::InstanceCS, from: usize| {
        for k in from..from + 100 {
            let force = if k < 120 { 60.0 } else { 45.0 };
            inst.set_real(&[kick], &[force]).unwrap();
            inst.do_step(k as f64 * h, h, true).unwrap();
        }
        let mut out = vec![0.0; outputs.len()];
        inst.get_real(&outputs, &mut out).unwrap();
        out
    };
    run(&mut inst, 0);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let first = run(&mut inst, 100);
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored)
        .ok()
        .expect("the state restores");
    let again = run(&mut inst, 100);
    assert_eq!(first, again);
    assert!(first[..3] != [0.0; 3], "the plant moved");
}

/// A NaN into an input and a step before initialization are refused with
/// an error status, and the logger callback carries the reason, naming the
/// variable.
#[test]
fn bad_input_is_refused_with_a_logged_reason() {
    stewart::master::install_log();
    let info = &stewart::stewart_platform::INFO;
    let import = load(info);
    let mut inst = import.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    stewart::master::take_messages();
    assert!(inst.do_step(0.0, 1e-3, true).is_err());
    let said = stewart::master::take_messages().join("\n");
    assert!(
        said.contains("fmi2DoStep"),
        "the log says which call: {said}"
    );
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert!(inst
        .set_real(&[vr(info, "leg_force[1]")], &[f64::NAN])
        .is_err());
    let said = stewart::master::take_messages().join("\n");
    assert!(
        said.contains("leg_force[1]") && said.contains("NaN"),
        "the log names the variable and the value: {said}"
    );
    inst.do_step(0.0, 1e-3, true)
        .expect("the refused calls lost nothing");
}

/// The logger callback passes a message through the importer's variadic
/// C logger (the `fmi` crate's, formatted by the platform's C library) as it
/// was written: a file name full of '%' conversions arrives as itself.
#[test]
fn the_logger_callback_delivers_messages_verbatim() {
    stewart::master::install_log();
    let info = &stewart::ship_motion::INFO;
    let import = load(info);
    let mut inst = import.instantiate_cs("ship", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    stewart::master::take_messages();
    let name = "no-such-table-%d%s%n%%.csv";
    let text = std::ffi::CString::new(name).unwrap();
    let refused = inst.set_string(&[vr(info, "rao_file")], &[text]).is_err()
        || inst.exit_initialization_mode().is_err();
    assert!(refused, "a missing RAO table is refused");
    let said = stewart::master::take_messages();
    assert!(
        said.iter()
            .any(|m| m.contains(name) && m.contains("rao_file")),
        "the message names the variable and the file as given: {said:?}"
    );
}
