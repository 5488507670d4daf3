//! The packaged FMUs loaded through the `fmi` crate (the real FMI 2.0 C ABI,
//! dlopen of the .so inside the .fmu) and stepped.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use fmi2_export::ModelInfo;
use std::path::PathBuf;
use std::sync::OnceLock;
use stewart::{base_motion, stewart_platform};

/// Packages the FMUs from the library cargo built for this test run.
fn fmus() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let exe = std::env::current_exe().unwrap();
        let profile = stewart::package::profile_dir(&exe);
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmu_abi");
        stewart::package::write_all(&profile, &dir).unwrap();
        dir
    })
}

fn load(info: &ModelInfo) -> Fmi2Import {
    fmi::import::from_path(fmus().join(format!("{}.fmu", info.model_identifier))).unwrap()
}

fn vr(info: &ModelInfo, name: &str) -> u32 {
    info.named(name).unwrap().vr
}

#[test]
fn model_descriptions_parse_and_match_the_generated_tables() {
    for info in [&stewart_platform::INFO, &base_motion::INFO] {
        let import = load(info);
        let md = import.model_description();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.guid, info.guid);
        assert_eq!(
            md.co_simulation.as_ref().unwrap().model_identifier,
            info.model_identifier
        );
    }
}

/// The generated value-reference lookup finds every variable, and nothing
/// where no variable of the type has the value reference.
#[test]
fn the_value_reference_lookup_agrees_with_the_table() {
    use fmi2_export::description::VarType;
    for info in stewart::MODELS {
        for v in info.variables {
            let found = info.variable(v.ty, v.vr).expect("every variable is found");
            assert_eq!(found.name, v.name, "{}", info.model_identifier);
        }
        for (ty, n) in [
            (VarType::Real, info.n_real),
            (VarType::Integer, info.n_integer),
            (VarType::Boolean, info.n_boolean),
            (VarType::String, info.n_string),
        ] {
            assert!(info.variable(ty, n as u32).is_none());
            assert!(info.variable(ty, u32::MAX).is_none());
            let linear = (0..n as u32)
                .filter(|vr| info.variables.iter().any(|v| v.ty == ty && v.vr == *vr))
                .count();
            assert_eq!(
                linear, n,
                "{}: {ty:?} value references are dense",
                info.model_identifier
            );
        }
    }
}

#[test]
fn base_motion_steps_through_the_abi() {
    let import = load(&base_motion::INFO);
    let mut inst = import.instantiate_cs("deck", false, true).unwrap();
    assert_eq!(inst.get_version(), "2.0");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let z = vr(&base_motion::INFO, "base_p[3]");
    let h = 1e-3;
    for k in 0..1000 {
        inst.do_step(k as f64 * h, h, true).unwrap();
    }
    let mut out = [0.0];
    inst.get_real(&[z], &mut out).unwrap();
    let expect = 0.015 * (0.2 * std::f64::consts::PI * 1.0 - std::f64::consts::PI / 4.0).sin();
    assert!((out[0] - expect).abs() < 1e-12, "{} vs {expect}", out[0]);
}

#[test]
fn plant_falls_freely_with_passive_forces_off() {
    let info = &stewart_platform::INFO;
    let import = load(info);
    let mut inst = import.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let off = ["leg_friction", "stop_stiffness", "stop_damping"].map(|n| vr(info, n));
    inst.set_real(&off, &[0.0; 3]).unwrap();
    // No leg forces either (their start values hold the platform up).
    let legs: Vec<u32> = (1..=6)
        .map(|i| vr(info, &format!("leg_force[{i}]")))
        .collect();
    inst.set_real(&legs, &[0.0; 6]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let h = 1e-3;
    for k in 0..200 {
        inst.do_step(k as f64 * h, h, true).unwrap();
    }
    let mut z = [0.0];
    inst.get_real(&[vr(info, "p[3]")], &mut z).unwrap();
    let expect = 0.18 - 0.5 * 9.85 * 0.2f64.powi(2);
    assert!((z[0] - expect).abs() < 1e-12, "{} vs {expect}", z[0]);
}

#[test]
fn errors_come_back_as_error_statuses() {
    let info = &stewart_platform::INFO;
    let import = load(info);
    let mut inst = import.instantiate_cs("plant", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    assert!(
        inst.do_step(0.0, 1e-3, true).is_err(),
        "doStep before initialization"
    );
    assert!(
        inst.set_real(&[10_000], &[1.0]).is_err(),
        "unknown value reference"
    );
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert!(inst
        .set_real(&[vr(info, "leg_force[1]")], &[f64::NAN])
        .is_err());
    assert!(inst.do_step(0.0, -1e-3, true).is_err());
    inst.do_step(0.0, 1e-3, true)
        .expect("the rejected calls lost nothing");
}

use bench_support::controllers;

/// Controllers solving their own designs in two threads give, bit for bit,
/// what the same designs give one after another (each run in its own load
/// of the library, so each solves every design itself: no BLAS lock, no
/// shared state in the solver). `cargo bench --bench threads` times it.
#[test]
fn controllers_in_two_threads_equal_serial_runs_bit_for_bit() {
    use stewart::stewart_controller::INFO;
    let (one, other) = (load(&INFO), load(&INFO));
    // An instance kept alive keeps each library (and its design cache)
    // loaded: the `fmi` crate closes the library with each instance.
    let _keep = [&one, &other].map(|i| i.instantiate_cs("keep", false, false).unwrap());
    let jobs = controllers::own_designs(1000, 6, 200);
    let serial = controllers::serial(&one, &jobs);
    let threaded = controllers::two_threads(&other, &jobs);
    assert!(serial.iter().all(|f| f.iter().all(|x| x.is_finite())));
    assert!(
        serial.windows(2).all(|w| w[0] != w[1]),
        "the designs differ"
    );
    assert!(controllers::identical(&serial, &threaded));
}
