//! Plant cost: one 1 ms doStep and 20 s of simulated time on the (5.4) deck
//! ride with gravity compensated through the current Jacobian, in-process
//! and through the FMI C ABI (the packaged .fmu loaded by the `fmi` crate).
//! Prints medians over repeated runs, the cost per step, the real-time factor
//! and the FMI overhead ratio.
//!
//! `cargo bench --bench plant_step` (after `cargo build --release`, which
//! builds the FMU library).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use nalgebra::Vector6;
use std::hint::black_box;
use stewart::stewart_platform;
use stewart_core::motion::DeckMotion;
use stewart_core::physics::kinematics::Pose;
use stewart_core::physics::plant::{BaseState, PlantConfig, PlantInputs, PlantParams, PlantState};

const H: f64 = 1e-3;

#[path = "common/timing.rs"]
mod timing;
use timing::time_warm;

fn deck(motion: &DeckMotion, t: f64) -> BaseState {
    BaseState::from_deck(&motion.sample(t))
}

fn forces(cfg: &PlantConfig, x: &PlantState, base: &BaseState) -> Vector6<f64> {
    cfg.gravity_compensation(x, &base.pose).unwrap()
}

/// `steps` plant steps in-process, outputs evaluated each step as the FMU does.
fn in_process(steps: usize) {
    let params = PlantParams::default();
    let cfg = params.build().unwrap();
    let motion = DeckMotion::eq_5_4();
    let mut x = cfg.initial_state(&params.home_pose(), &PlantInputs::zero());
    for k in 0..steps {
        let base = deck(&motion, k as f64 * H);
        let u = PlantInputs {
            leg_force: forces(&cfg, &x, &base),
            base,
            ..PlantInputs::zero()
        };
        x = cfg.step(&x, &u, H);
        black_box(cfg.outputs(&x, &u));
    }
}

/// The same loop with the plant behind the FMI ABI: per step set 18 inputs,
/// doStep, get 7 outputs.
fn through_fmi(import: &Fmi2Import, steps: usize) {
    let info = &stewart_platform::INFO;
    let arr = |b: &str, n: usize| info.array_vrs(b, n).unwrap();
    let inputs: Vec<u32> = [
        arr("base_p", 3),
        arr("base_rpy", 3),
        arr("base_v", 3),
        arr("base_w", 3),
        arr("leg_force", 6),
    ]
    .concat();
    let outs: Vec<u32> = [arr("p", 3), arr("q", 4)].concat();
    let params = PlantParams::default();
    let cfg = params.build().unwrap();
    let motion = DeckMotion::eq_5_4();
    let mut inst = import.instantiate_cs("bench", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let mut y = [0.0; 7];
    for k in 0..steps {
        let t = k as f64 * H;
        let base = deck(&motion, t);
        let s = motion.sample(t);
        inst.get_real(&outs, &mut y).unwrap();
        let x = PlantState {
            p: nalgebra::Vector3::new(y[0], y[1], y[2]),
            q: nalgebra::Vector4::new(y[3], y[4], y[5], y[6]),
            ..cfg.initial_state(&params.home_pose(), &PlantInputs::zero())
        };
        let f = forces(&cfg, &x, &base);
        let mut u = vec![
            s.p.x, s.p.y, s.p.z, s.rpy.x, s.rpy.y, s.rpy.z, s.v.x, s.v.y, s.v.z, s.w.x, s.w.y,
            s.w.z,
        ];
        u.extend_from_slice(f.as_slice());
        inst.set_real(&inputs, &u).unwrap();
        if k == 0 {
            inst.exit_initialization_mode().unwrap();
        }
        inst.do_step(t, H, true).unwrap();
    }
    black_box(&y);
}

/// One controller step in-process: command from a measurement, then the
/// resonant and integral states advanced.
fn controller_in_process(c: &mut stewart_control::control::controller::Controller, steps: usize) {
    use stewart_control::control::controller::Measurement;
    let motion = DeckMotion::eq_5_4();
    for k in 0..steps {
        let s = motion.sample(k as f64 * H);
        let m = Measurement {
            p: nalgebra::Vector3::new(0.001, -0.002, 0.181),
            v: nalgebra::Vector3::zeros(),
            q: stewart_core::math::quat_from_euler(&nalgebra::Vector3::new(0.01, -0.02, 0.0)),
            w: nalgebra::Vector3::zeros(),
            base: Pose { p: s.p, q: s.q },
        };
        black_box(c.command(&m).unwrap());
        c.advance(&m, H);
    }
}

/// The controller FMU behind the ABI: set 19 inputs, get 6 leg forces, doStep.
fn controller_through_fmi(
    inst: &mut fmi::fmi2::instance::Instance<fmi::CS>,
    t0: f64,
    steps: usize,
) {
    let info = &stewart::stewart_controller::INFO;
    let arr = |b: &str, n: usize| info.array_vrs(b, n).unwrap();
    let inputs: Vec<u32> = [
        arr("p", 3),
        arr("q", 4),
        arr("v", 3),
        arr("w", 3),
        arr("base_p", 3),
        arr("base_rpy", 3),
    ]
    .concat();
    let legs = arr("leg_force", 6);
    let motion = DeckMotion::eq_5_4();
    let mut f = [0.0; 6];
    for k in 0..steps {
        let t = t0 + k as f64 * H;
        let s = motion.sample(t);
        let u = [
            0.001, -0.002, 0.181, 1.0, 0.001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, s.p.x, s.p.y,
            s.p.z, s.rpy.x, s.rpy.y, s.rpy.z,
        ];
        inst.set_real(&inputs, &u).unwrap();
        inst.get_real(&legs, &mut f).unwrap();
        inst.do_step(t, H, true).unwrap();
    }
    black_box(&f);
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let step = time_warm(15, || in_process(1000)).0 / 1000.0;
    let run20 = time_warm(5, || in_process(20_000)).0;
    let exe = std::env::current_exe().unwrap();
    let profile = stewart::package::profile_dir(&exe);
    let dir = std::env::temp_dir().join("stewart_bench_fmu");
    stewart::package::write_all(&profile, &dir).expect("package the FMUs");
    let import: Fmi2Import = fmi::import::from_path(dir.join("StewartPlatform.fmu")).unwrap();
    let fmi_step = time_warm(15, || through_fmi(&import, 1000)).0 / 1000.0;
    let fmi20 = time_warm(5, || through_fmi(&import, 20_000)).0;
    let substeps = PlantParams::default().build().unwrap().substeps_for(H);
    println!("plant step of 1 ms ({substeps} RK4 substeps), (5.4) ride, medians:");
    println!("  in-process:      {:8.2} us per step", step * 1e6);
    println!("  through FMI ABI: {:8.2} us per step", fmi_step * 1e6);
    println!("20 s of simulated time at 1 ms, medians:");
    println!(
        "  in-process:      {:8.3} s, real-time factor {:6.1}",
        run20,
        20.0 / run20
    );
    println!(
        "  through FMI ABI: {:8.3} s, real-time factor {:6.1}",
        fmi20,
        20.0 / fmi20
    );
    println!(
        "FMI / in-process time ratio (the FMI overhead): {:.3}",
        fmi20 / run20
    );
    let mut ctrl = stewart_control::control::controller::Controller::new(
        stewart_control::control::controller::ControllerParams::default(),
    )
    .unwrap();
    let c_step = time_warm(15, || controller_in_process(&mut ctrl, 1000)).0 / 1000.0;
    let cimport: Fmi2Import = fmi::import::from_path(dir.join("StewartController.fmu")).unwrap();
    let mut cinst = cimport.instantiate_cs("bench", false, false).unwrap();
    cinst.setup_experiment(None, 0.0, None).unwrap();
    cinst.enter_initialization_mode().unwrap();
    cinst.exit_initialization_mode().unwrap();
    let mut t0 = 0.0;
    let c_fmi = time_warm(15, || {
        controller_through_fmi(&mut cinst, t0, 1000);
        t0 += 1000.0 * H;
    })
    .0 / 1000.0;
    println!("controller step (friction-aware proposed design; synthesis excluded), medians:");
    println!("  in-process:      {:8.2} us per step", c_step * 1e6);
    println!(
        "  through FMI ABI: {:8.2} us per step (set 19, get 6, doStep); ratio {:.2}",
        c_fmi * 1e6,
        c_fmi / c_step
    );
}
