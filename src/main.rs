//! `stewart`: packages the FMUs and co-simulates them.
//!
//! - `stewart` (no arguments): package, then co-simulate the plant on the
//!   (5.4) deck motion with gravity compensated through the current Jacobian
//!   (the uncontrolled case, NOTES item 19); writes `results/uncontrolled_5_4.csv`.
//! - `stewart package`: only write `target/fmu/*.fmu`.

mod master;

use master::Slave;
use nalgebra::{Matrix3, Vector3};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use stewart_fmu::math::{quat_from_euler, rotation};
use stewart_fmu::models::{base_motion, stewart_platform};
use stewart_fmu::physics::kinematics::Pose;
use stewart_fmu::physics::plant::{PlantParams, PlantState};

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

/// Pose of the top platform had its legs been locked at their t = 0 lengths
/// (NOTES item 18): the initial relative pose carried along by the deck.
struct LockedRide {
    r_rel: Matrix3<f64>,
    p_rel: Vector3<f64>,
}

impl LockedRide {
    fn new(top: &Pose, base: &Pose) -> Self {
        let rb = rotation(&base.q);
        Self {
            r_rel: rb.transpose() * rotation(&top.q),
            p_rel: rb.transpose() * (top.p - base.p),
        }
    }
    /// (position error in m, attitude error in rad) of `top` against the ride.
    fn deviation(&self, top: &Pose, base: &Pose) -> (f64, f64) {
        let rb = rotation(&base.q);
        let p_ref = base.p + rb * self.p_rel;
        let r_err = (rb * self.r_rel).transpose() * rotation(&top.q);
        let angle = ((r_err.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        ((top.p - p_ref).norm(), angle)
    }
}

fn pose_from(p: &[f64], rpy: &[f64]) -> Pose {
    Pose {
        p: Vector3::from_column_slice(p),
        q: quat_from_euler(&Vector3::from_column_slice(rpy)),
    }
}

fn run_uncontrolled(out: &Path) -> Result<(), String> {
    let dir = fmu_dir();
    let mut base = Slave::load(&dir.join("BaseMotion.fmu"), &base_motion::INFO, "deck")?;
    let mut plant = Slave::load(
        &dir.join("StewartPlatform.fmu"),
        &stewart_platform::INFO,
        "plant",
    )?;
    let (t0, t1, h) = (0.0, 20.0, 1e-3);
    base.start(t0, t1)?;
    plant.start(t0, t1)?;
    base.set_integer("preset", 1)?;
    // Wiring by name: every BaseMotion output the plant has as an input.
    let wires: Vec<(u32, u32)> = ["base_p", "base_rpy", "base_v", "base_w"]
        .iter()
        .flat_map(|n| {
            base.vrs(n, 3)
                .unwrap()
                .into_iter()
                .zip(plant.vrs(n, 3).unwrap())
        })
        .collect();
    let (from, to): (Vec<u32>, Vec<u32>) = wires.into_iter().unzip();
    let leg_force = plant.vrs("leg_force", 6)?;
    let (vr_p, vr_rpy) = (plant.vrs("p", 3)?, plant.vrs("rpy", 3)?);
    let (vr_bp, vr_brpy) = (base.vrs("base_p", 3)?, base.vrs("base_rpy", 3)?);
    // The "controller": gravity through the current Jacobian, nominal model.
    let nominal = PlantParams::default().build().map_err(|e| e.to_string())?;
    let outputs = plant.real_outputs();
    let out_vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let mut csv = std::io::BufWriter::new(std::fs::File::create(out).map_err(|e| e.to_string())?);
    let header: Vec<&str> = outputs.iter().map(|o| o.0).collect();
    writeln!(
        csv,
        "time,{},{}",
        header.join(","),
        [
            "base_p[1]",
            "base_p[2]",
            "base_p[3]",
            "base_rpy[1]",
            "base_rpy[2]",
            "base_rpy[3]"
        ]
        .join(",")
    )
    .map_err(|e| e.to_string())?;
    let mut locked: Option<LockedRide> = None;
    let (mut worst_p, mut worst_a, mut worst_leg) = (0.0f64, 0.0f64, (f64::INFINITY, 0.0f64));
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        let deck = base.get(&from)?;
        plant.set(&to, &deck)?;
        let (p, rpy) = (plant.get(&vr_p)?, plant.get(&vr_rpy)?);
        let (bp, brpy) = (base.get(&vr_bp)?, base.get(&vr_brpy)?);
        let (top, deck_pose) = (pose_from(&p, &rpy), pose_from(&bp, &brpy));
        let x = PlantState {
            p: top.p,
            v: Vector3::zeros(),
            q: top.q,
            w: Vector3::zeros(),
            f_act: Default::default(),
        };
        let f = nominal
            .gravity_compensation(&x, &deck_pose)
            .ok_or("singular Jacobian in gravity compensation")?;
        plant.set(&leg_force, f.as_slice())?;
        if k == 0 {
            base.exit_init()?;
            plant.exit_init()?;
            locked = Some(LockedRide::new(&top, &deck_pose));
        }
        let (dp, da) = locked.as_ref().unwrap().deviation(&top, &deck_pose);
        worst_p = worst_p.max(dp);
        worst_a = worst_a.max(da);
        let row = plant.get(&out_vrs)?;
        for l in &row[16..22] {
            worst_leg = (worst_leg.0.min(*l), worst_leg.1.max(*l));
        }
        let cells: Vec<String> = row
            .iter()
            .chain(&bp)
            .chain(&brpy)
            .map(|x| format!("{x:.9e}"))
            .collect();
        writeln!(csv, "{t:.6},{}", cells.join(",")).map_err(|e| e.to_string())?;
        if k < n {
            base.step(t, h)?;
            plant.step(t, h)?;
        }
    }
    csv.flush().map_err(|e| e.to_string())?;
    println!("uncontrolled case on the (5.4) deck motion, 0..20 s at 1 ms, through the FMI ABI:");
    println!(
        "  largest deviation from the ride on locked legs: {:.3} mm, {:.4} deg",
        worst_p * 1e3,
        worst_a.to_degrees()
    );
    println!(
        "  leg lengths stayed within [{:.1}, {:.1}] mm",
        worst_leg.0 * 1e3,
        worst_leg.1 * 1e3
    );
    println!("  trajectories: {}", out.display());
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package().map(|_| ()),
        None => package().and_then(|_| {
            let dir = PathBuf::from("results");
            std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
            run_uncontrolled(&dir.join("uncontrolled_5_4.csv"))
        }),
        Some(other) => Err(format!(
            "unknown command '{other}'; use no argument (main job) or 'package'"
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
