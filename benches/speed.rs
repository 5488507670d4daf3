//! Speed, in one run: the per-step cost of the plant and of the
//! controller, in-process and through the FMI C ABI; the three-FMU loop of
//! `5_3_1_proposed` through the ABI in the master's own loop
//! (`cosim::Session`, as `stewart run` steps it, without its recording), the whole 20 s run from the archives to the last
//! step, setup from archive to first step with a cached and a cold design,
//! the same loop in-process, and the same platform in MuJoCo as the peer
//! (`benches/mujoco_platform.py`, from benches/requirements-bench.txt).
//! Prints medians, ratios and each figure against its target (the bounds
//! docs/speed.md states).
//!
//! `cargo bench --bench speed` (after `cargo build --release`, which builds
//! the FMU libraries; the bench packages them itself).

use stewart::master;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::time::Instant;
use stewart::master::cosim::{Direct, Session, System};
use stewart::master::scenario::{Scenario, Value};
use stewart::stewart_platform;
use stewart_core::motion::DeckMotion;
use stewart_core::physics::exponential::ExponentialCache;
use stewart_core::physics::kinematics::Pose;
use stewart_core::physics::plant::{
    BaseState, Integrator, PlantConfig, PlantInputs, PlantParams, PlantState,
};

const H: f64 = 1e-3;

use bench_support::python;
use bench_support::timing;
use timing::time_warm;

fn deck(motion: &DeckMotion, t: f64) -> BaseState {
    BaseState::from_deck(&motion.sample(t))
}

fn plant(integrator: Integrator) -> (PlantParams, PlantConfig) {
    let params = PlantParams {
        integrator,
        ..stewart_platform_fmu::default_params()
    };
    let cfg = params.build().unwrap();
    (params, cfg)
}

/// The inputs of `steps` plant steps on the (5.4) ride, leg forces holding
/// the weight through the current Jacobian: recorded once, replayed by the
/// timed loops so that they time the plant alone.
fn ride_inputs(integrator: Integrator, steps: usize) -> Vec<PlantInputs> {
    let (params, cfg) = plant(integrator);
    let motion = DeckMotion::eq_5_4();
    let mut x = cfg.initial_state(&params.home_pose(), &PlantInputs::zero());
    let mut cache = ExponentialCache::default();
    (0..steps)
        .map(|k| {
            let base = deck(&motion, k as f64 * H);
            let u = PlantInputs {
                leg_force: cfg.gravity_compensation(&x, &base.pose).unwrap(),
                base,
                ..PlantInputs::zero()
            };
            x = cfg.step_cached(&x, &u, H, &mut cache);
            u
        })
        .collect()
}

/// The FMU's work per step in-process: the step and the outputs at its end.
fn in_process(integrator: Integrator, inputs: &[PlantInputs]) -> PlantState {
    let (params, cfg) = plant(integrator);
    let mut x = cfg.initial_state(&params.home_pose(), &PlantInputs::zero());
    let mut cache = ExponentialCache::default();
    for u in inputs {
        x = cfg.step_cached(&x, u, H, &mut cache);
        black_box(cfg.outputs(&x, u));
    }
    x
}

/// The same replay with the plant behind the FMI ABI: per step set 18
/// inputs, doStep, get 7 outputs.
fn through_fmi(import: &Fmi2Import, inputs: &[PlantInputs]) -> [f64; 7] {
    let info = &stewart_platform::INFO;
    let arr = |b: &str, n: usize| info.array_vrs(b, n).unwrap();
    let vrs: Vec<u32> = [
        arr("base_p", 3),
        arr("base_rpy", 3),
        arr("base_v", 3),
        arr("base_w", 3),
        arr("leg_force", 6),
    ]
    .concat();
    let outs: Vec<u32> = [arr("p", 3), arr("q", 4)].concat();
    let motion = DeckMotion::eq_5_4();
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let mut y = [0.0; 7];
    for (k, u) in inputs.iter().enumerate() {
        let t = k as f64 * H;
        let s = motion.sample(t);
        let f = u.leg_force;
        let values = [
            s.p.x, s.p.y, s.p.z, s.rpy.x, s.rpy.y, s.rpy.z, s.v.x, s.v.y, s.v.z, s.w.x, s.w.y,
            s.w.z, f[0], f[1], f[2], f[3], f[4], f[5],
        ];
        inst.set_real(&vrs, &values).unwrap();
        if k == 0 {
            inst.exit_initialization_mode().unwrap();
        }
        inst.do_step(t, H, true).unwrap();
        inst.get_real(&outs, &mut y).unwrap();
    }
    y
}

/// What the controller received at each step of a real run of
/// `5_3_1_proposed`: p, q, v, w, base_p, base_rpy.
fn controller_inputs(sc: &Scenario) -> Vec<[f64; 19]> {
    let rec = stewart::master::cosim::run_direct(sc).expect("the recorded run");
    let columns: Vec<Vec<f64>> = [
        ("p", 3),
        ("q", 4),
        ("v", 3),
        ("w", 3),
        ("base_p", 3),
        ("base_rpy", 3),
    ]
    .iter()
    .flat_map(|(b, n)| (1..=*n).map(move |k| format!("{b}[{k}]")))
    .map(|name| rec.column(&name).unwrap())
    .collect();
    (0..rec.rows.len())
        .map(|i| std::array::from_fn(|j| columns[j][i]))
        .collect()
}

/// A fresh controller stepping through the recorded inputs in-process:
/// command, then the resonant and integral states advanced.
fn controller_in_process(inputs: &[[f64; 19]]) -> nalgebra::Vector6<f64> {
    use stewart_control::control::controller::Controller;
    use stewart_control::control::design_cache::design;
    use stewart_control::control::signals::Measurement;
    let params = stewart_controller_fmu::default_params();
    let gains = design(&params, None).unwrap().map(|(g, _)| g);
    let mut c = Controller::new(params, gains).unwrap();
    let mut last = nalgebra::Vector6::zeros();
    for u in inputs {
        let v3 = |i: usize| nalgebra::Vector3::new(u[i], u[i + 1], u[i + 2]);
        let m = Measurement {
            p: v3(0),
            q: nalgebra::Vector4::new(u[3], u[4], u[5], u[6]),
            v: v3(7),
            w: v3(10),
            base: Pose {
                p: v3(13),
                q: stewart_core::math::quat_from_euler(&v3(16)),
            },
            base_twist: Default::default(),
            legs: Default::default(),
            age: 0.0,
        };
        last = c.command(&m).unwrap().leg_force;
        c.advance(&m, H);
    }
    last
}

/// The same through the controller FMU's ABI: a fresh instance (its design
/// from the library's memory), then per step set 19 inputs, get 6 leg
/// forces, doStep; seconds of the steps alone.
fn controller_through_fmi(import: &Fmi2Import, inputs: &[[f64; 19]]) -> f64 {
    let info = &stewart::stewart_controller::INFO;
    let arr = |b: &str, n: usize| info.array_vrs(b, n).unwrap();
    let vrs: Vec<u32> = [
        arr("p", 3),
        arr("q", 4),
        arr("v", 3),
        arr("w", 3),
        arr("base_p", 3),
        arr("base_rpy", 3),
    ]
    .concat();
    let legs = arr("leg_force", 6);
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let mut f = [0.0; 6];
    inst.set_real(&vrs, &inputs[0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let start = Instant::now();
    for (k, u) in inputs.iter().enumerate() {
        inst.set_real(&vrs, u).unwrap();
        inst.get_real(&legs, &mut f).unwrap();
        inst.do_step(k as f64 * H, H, true).unwrap();
    }
    black_box(f);
    start.elapsed().as_secs_f64()
}

/// The scenario with the controller's design directory set.
fn with_designs(sc: &Scenario, design_dir: &Path) -> Scenario {
    let mut sc = sc.clone();
    let dir = design_dir.to_string_lossy().into_owned();
    sc.controller
        .push(("design_cache_dir".into(), Value::Text(dir)));
    sc
}

/// The master's loop without recording: `steps` communication steps.
fn run_steps(session: &mut Session, steps: usize) {
    for _ in 0..steps {
        session.advance().unwrap();
    }
}

/// Seconds from the archives to the first step, and from there to the
/// last of `steps`.
fn whole_run(dir: &Path, sc: &Scenario, design_dir: &Path, steps: usize) -> (f64, f64) {
    let t0 = Instant::now();
    let mut fmus = master::Packaged::load(dir, false).unwrap();
    let master::Packaged {
        deck,
        plant,
        controller,
        ..
    } = &mut fmus;
    let system = System {
        ship: None,
        deck,
        plant,
        controller,
    };
    let mut session = Session::start(&with_designs(sc, design_dir), system).unwrap();
    let setup = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    run_steps(&mut session, steps);
    (setup, t1.elapsed().as_secs_f64())
}

/// The loop's steps in-process: the same three models behind the crate's
/// Rust-level instances.
fn in_process_loop(sc: &Scenario, design_dir: &Path, steps: usize) -> f64 {
    let mut deck = Direct::of("BaseMotion", "deck").unwrap();
    let mut plant = Direct::of("StewartPlatform", "plant").unwrap();
    let mut ctrl = Direct::of("StewartController", "controller").unwrap();
    let system = System {
        ship: None,
        deck: &mut deck,
        plant: &mut plant,
        controller: &mut ctrl,
    };
    let mut session = Session::start(&with_designs(sc, design_dir), system).unwrap();
    let t = Instant::now();
    run_steps(&mut session, steps);
    t.elapsed().as_secs_f64()
}

/// The MuJoCo peer's microseconds per step, or why there is none.
fn mujoco_step(steps: usize) -> Result<(f64, String), String> {
    let root = env!("CARGO_MANIFEST_DIR");
    let py = python::bench_python("mujoco")?;
    let out = Command::new(&py)
        .arg(format!("{root}/benches/mujoco_platform.py"))
        .args([steps.to_string(), "5".to_string()])
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let line = String::from_utf8_lossy(&out.stdout).into_owned();
    let v: serde_json::Value = serde_json::from_str(line.trim()).map_err(|e| e.to_string())?;
    let us = v["step_us"].as_f64().ok_or("no step_us")?;
    let about = format!(
        "MuJoCo {}, nv {}, {} connect constraints, top moved {:.1e} m from home after {} steps",
        v["mujoco"].as_str().unwrap_or("?"),
        v["nv"],
        v["neq"],
        v["top_excursion_m"].as_f64().unwrap_or(f64::NAN),
        v["steps"]
    );
    Ok((us, about))
}

fn verdict(value: f64, target: f64) -> &'static str {
    if value <= target {
        "met"
    } else {
        "NOT met"
    }
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    const STEPS: usize = 20_000;
    let inputs = ride_inputs(Integrator::Exponential, STEPS);
    let plant_exp = time_warm(5, || in_process(Integrator::Exponential, &inputs)).0 / STEPS as f64;
    let rk4_inputs = ride_inputs(Integrator::Rk4, STEPS);
    let plant_rk4 = time_warm(3, || in_process(Integrator::Rk4, &rk4_inputs)).0 / STEPS as f64;
    let exe = std::env::current_exe().unwrap();
    let profile = stewart::package::profile_dir(&exe);
    let dir = std::env::temp_dir().join("stewart_bench_speed");
    stewart::package::write_all(&profile, &dir).expect("package the FMUs");
    let import: Fmi2Import = fmi::import::from_path(dir.join("StewartPlatform.fmu")).unwrap();
    let plant_abi = time_warm(5, || through_fmi(&import, &inputs)).0 / STEPS as f64;
    drop(import);

    let sc = Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/5_3_1_proposed.toml"),
    )
    .unwrap();
    let measured = controller_inputs(&sc);
    let ctrl_step = time_warm(5, || controller_in_process(&measured)).0 / measured.len() as f64;
    let cimport: Fmi2Import = fmi::import::from_path(dir.join("StewartController.fmu")).unwrap();
    // The `fmi` crate loads the library per instance: one kept alive keeps
    // the library, and the design in its memory, loaded between the runs.
    let keep = cimport.instantiate_cs("keep", false, false).unwrap();
    let runs: Vec<f64> = (0..6)
        .map(|_| controller_through_fmi(&cimport, &measured))
        .skip(1)
        .collect();
    let ctrl_abi = timing::median(runs) / measured.len() as f64;
    drop(keep);
    drop(cimport);

    let cached = std::env::temp_dir().join("stewart_bench_speed_designs");
    std::fs::create_dir_all(&cached).unwrap();
    whole_run(&dir, &sc, &cached, 10);
    let runs: Vec<(f64, f64)> = (0..5)
        .map(|_| whole_run(&dir, &sc, &cached, STEPS))
        .collect();
    let setup_cached = timing::median(runs.iter().map(|r| r.0).collect());
    let loop_abi = timing::median(runs.iter().map(|r| r.1).collect()) / STEPS as f64;
    let archive_to_last = timing::median(runs.iter().map(|r| r.0 + r.1).collect());
    let cold: Vec<f64> = (0..3)
        .map(|k| {
            let fresh = std::env::temp_dir().join(format!(
                "stewart_bench_speed_cold_{}_{k}",
                std::process::id()
            ));
            std::fs::create_dir_all(&fresh).unwrap();
            let s = whole_run(&dir, &sc, &fresh, 1).0;
            std::fs::remove_dir_all(&fresh).ok();
            s
        })
        .collect();
    let setup_cold = timing::median(cold);
    let loop_direct = time_warm(5, || in_process_loop(&sc, &cached, STEPS)).0;
    let factor_per_core = STEPS as f64 * H / loop_direct;
    let loop_direct = loop_direct / STEPS as f64;
    let peer = mujoco_step(STEPS);

    let us = |s: f64| s * 1e6;
    println!("Speed on this machine, medians (20 000 steps of 1 ms on the (5.4) ride; scenario 5_3_1_proposed for the loop):");
    println!(
        "  plant step + outputs, in-process, exponential (default): {:7.2} us",
        us(plant_exp)
    );
    println!("  plant step + outputs, in-process, RK4 (validation):      {:7.2} us  ({:.1}x the exponential)", us(plant_rk4), plant_rk4 / plant_exp);
    println!("  plant through the ABI (set 18, doStep, get 7):          {:7.2} us  (ABI / in-process {:.2})", us(plant_abi), plant_abi / plant_exp);
    println!(
        "  controller step, in-process:                           {:7.2} us",
        us(ctrl_step)
    );
    println!("  controller through the ABI (set 19, get 6, doStep):     {:7.2} us  (ABI / in-process {:.2})", us(ctrl_abi), ctrl_abi / ctrl_step);
    println!(
        "  three-FMU loop through the ABI, per step:              {:7.2} us",
        us(loop_abi)
    );
    println!("  three-FMU loop in-process, per step:                   {:7.2} us  (ABI / in-process {:.2})", us(loop_direct), loop_abi / loop_direct);
    println!(
        "  in-process loop: {:.0}x real time on one core",
        factor_per_core
    );
    println!(
        "  setup, archives to first step, cached design: {:7.1} ms",
        setup_cached * 1e3
    );
    println!(
        "  setup, archives to first step, cold design:   {:7.1} ms",
        setup_cold * 1e3
    );
    println!(
        "  whole 20 s run, archives to last step:        {:7.1} ms  (real-time factor {:.0})",
        archive_to_last * 1e3,
        20.0 / archive_to_last
    );
    let mujoco = match &peer {
        Ok((step, about)) => {
            println!(
                "  MuJoCo peer, mj_step of the same platform:             {:7.2} us  ({about})",
                step
            );
            println!("  plant / MuJoCo: {:.2}", us(plant_exp) / step);
            Some(*step)
        }
        Err(e) => {
            println!("  MuJoCo peer skipped: {e}");
            None
        }
    };
    println!("Targets:");
    println!(
        "  plant step <= 2.5 us: {:.2} us, {}",
        us(plant_exp),
        verdict(us(plant_exp), 2.5)
    );
    if let Some(m) = mujoco {
        println!(
            "  plant step <= half of MuJoCo's: {:.2} of {:.2} us, {}",
            us(plant_exp),
            m,
            verdict(us(plant_exp), 0.5 * m)
        );
    }
    println!(
        "  three-FMU step through the ABI <= 6 us: {:.2} us, {}",
        us(loop_abi),
        verdict(us(loop_abi), 6.0)
    );
    println!(
        "  setup with a cached design <= 50 ms: {:.1} ms, {}",
        setup_cached * 1e3,
        verdict(setup_cached, 0.05)
    );
    println!(
        "  setup with a cold design <= 100 ms: {:.1} ms, {}",
        setup_cold * 1e3,
        verdict(setup_cold, 0.1)
    );
    println!(
        "  in-process master >= 1000x real time per core: {:.0}x, {}",
        factor_per_core,
        verdict(1000.0, factor_per_core)
    );
}
