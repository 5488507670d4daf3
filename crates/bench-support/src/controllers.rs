//! Controller instances through the FMI C ABI, one after another or split
//! over two threads (the thread-scaling bench and its bit-identity test).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use stewart_controller_fmu::INFO;

const STEP: f64 = 1e-3;

fn vr(name: &str) -> u32 {
    INFO.named(name)
        .unwrap_or_else(|| panic!("StewartController has no {name}"))
        .vr
}

/// One controller instance: its name, its `design_friction` and how many
/// 1 ms steps it takes.
pub type Job = (String, f64, usize);

/// One controller from instantiation to its last step against a moving
/// deck and a measured position off its reference; its leg forces at every step.
pub fn run_one(import: &Fmi2Import, (name, design_friction, steps): &Job) -> Vec<f64> {
    let mut c = import
        .instantiate_cs(name, false, false)
        .expect("instantiate");
    let forces: Vec<u32> = (1..=6).map(|k| vr(&format!("leg_force[{k}]"))).collect();
    let moving = [vr("base_p[3]"), vr("base_rpy[1]"), vr("p[1]"), vr("p[3]")];
    c.setup_experiment(None, 0.0, None).expect("setup");
    c.enter_initialization_mode().expect("enter initialization");
    c.set_real(&[vr("design_friction")], &[*design_friction])
        .expect("design_friction");
    c.exit_initialization_mode().expect("exit initialization");
    let mut out = Vec::with_capacity(6 * steps);
    let mut f = [0.0; 6];
    for n in 0..*steps {
        let t = n as f64 * STEP;
        let wave = (std::f64::consts::TAU * 0.2 * t).sin();
        // The deck heaves and rolls; the measured platform is off its
        // reference by a millimetre or two, so the gains show in the forces.
        let measured = [0.001 * wave, 0.18 + 0.002 * wave];
        c.set_real(
            &moving,
            &[0.01 * wave, 0.05 * wave, measured[0], measured[1]],
        )
        .expect("deck and measured position");
        c.do_step(t, STEP, true).expect("step");
        c.get_real(&forces, &mut f).expect("leg forces");
        out.extend_from_slice(&f);
    }
    out
}

pub fn serial(import: &Fmi2Import, jobs: &[Job]) -> Vec<Vec<f64>> {
    jobs.iter().map(|job| run_one(import, job)).collect()
}

/// The first half of the jobs in a second thread, the rest in this one.
pub fn two_threads(import: &Fmi2Import, jobs: &[Job]) -> Vec<Vec<f64>> {
    let (a, b) = jobs.split_at(jobs.len() / 2);
    std::thread::scope(|s| {
        let first = s.spawn(|| serial(import, a));
        let mut rest = serial(import, b);
        let mut out = first.join().expect("thread");
        out.append(&mut rest);
        out
    })
}

/// Every run equal bit for bit.
pub fn identical(a: &[Vec<f64>], b: &[Vec<f64>]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
        })
}

/// `n` instances with designs of their own: `design_friction` 40 + 0.01 k
/// N s/m for k from `first`, each stepping `steps` times.
pub fn own_designs(first: usize, n: usize, steps: usize) -> Vec<Job> {
    (first..first + n)
        .map(|k| (format!("c{k}"), 40.0 + 0.01 * k as f64, steps))
        .collect()
}
