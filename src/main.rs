//! `stewart`: packages the FMUs and co-simulates them.
//!
//! - `stewart` (no arguments): package, then co-simulate the three FMUs on
//!   the (5.4) deck motion with each controller (uncontrolled, proposed,
//!   inverse dynamics with Tables 4 and 5); writes `results/*.csv` and prints
//!   the steady-state errors.
//! - `stewart package`: only write `target/fmu/*.fmu`.
//! - `stewart design`: synthesize and print the gains, poles, mu and solve
//!   time of both designs; writes `results/design.json`.

mod master;

use master::Slave;
use nalgebra::{Matrix3, Vector3};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use stewart_fmu::math::{quat_from_euler, rotation};
use stewart_fmu::models::{base_motion, stewart_controller, stewart_platform};
use stewart_fmu::physics::kinematics::Pose;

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

/// One co-simulation case: the controller FMU's mode and tuning parameters.
struct Case {
    name: &'static str,
    file: &'static str,
    integers: Vec<(&'static str, i32)>,
    reals: Vec<(&'static str, f64)>,
}

struct Summary {
    pos_rms: f64,
    att_rms: f64,
    off_locked_ride: (f64, f64),
    max_force: f64,
}

/// Connections by name: every input of `dst` that `src` has as an output.
fn wires(src: &Slave, dst: &Slave) -> (Vec<u32>, Vec<u32>) {
    use stewart_fmu::fmi::description::Causality;
    dst.info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .filter_map(|v| {
            src.info
                .variables
                .iter()
                .find(|o| o.name == v.name && o.causality == Causality::Output)
                .map(|o| (o.vr, v.vr))
        })
        .unzip()
}

/// BaseMotion, StewartPlatform and StewartController through the FMI ABI,
/// wired by name, 0..20 s at 1 ms. Per step: deck outputs to the plant and
/// the controller, plant outputs to the controller, controller leg forces
/// (direct feedthrough) to the plant, then doStep on all three.
fn cosimulate(case: &Case, out: &Path) -> Result<Summary, String> {
    let dir = fmu_dir();
    let mut base = Slave::load(&dir.join("BaseMotion.fmu"), &base_motion::INFO, "deck")?;
    let mut plant = Slave::load(
        &dir.join("StewartPlatform.fmu"),
        &stewart_platform::INFO,
        "plant",
    )?;
    let mut ctrl = Slave::load(
        &dir.join("StewartController.fmu"),
        &stewart_controller::INFO,
        "controller",
    )?;
    let (t0, t1, h) = (0.0, 20.0, 1e-3);
    for s in [&mut base, &mut plant, &mut ctrl] {
        s.start(t0, t1)?;
    }
    base.set_integer("preset", 1)?;
    for (n, v) in &case.integers {
        ctrl.set_integer(n, *v)?;
    }
    for (n, v) in &case.reals {
        let vr = ctrl.vr(n)?;
        ctrl.set(&[vr], &[*v])?;
    }
    let (b2p, b2c, p2c, c2p) = (
        wires(&base, &plant),
        wires(&base, &ctrl),
        wires(&plant, &ctrl),
        wires(&ctrl, &plant),
    );
    let (vr_p, vr_rpy) = (plant.vrs("p", 3)?, plant.vrs("rpy", 3)?);
    let (vr_bp, vr_brpy) = (base.vrs("base_p", 3)?, base.vrs("base_rpy", 3)?);
    let p_out: Vec<(&str, u32)> = plant.real_outputs();
    let c_out: Vec<(&str, u32)> = ctrl.real_outputs();
    let mut csv = std::io::BufWriter::new(std::fs::File::create(out).map_err(|e| e.to_string())?);
    let names: Vec<&str> = p_out
        .iter()
        .chain(
            c_out
                .iter()
                .filter(|c| c.0.starts_with("control") || c.0.contains("error")),
        )
        .map(|o| o.0)
        .collect();
    writeln!(
        csv,
        "time,{},base_p[1],base_p[2],base_p[3],base_rpy[1],base_rpy[2],base_rpy[3]",
        names.join(",")
    )
    .map_err(|e| e.to_string())?;
    let c_rec: Vec<u32> = c_out
        .iter()
        .filter(|c| c.0.starts_with("control") || c.0.contains("error"))
        .map(|c| c.1)
        .collect();
    let p_rec: Vec<u32> = p_out.iter().map(|o| o.1).collect();
    let mut locked: Option<LockedRide> = None;
    let (mut se_p, mut se_a, mut n_ss, mut off, mut max_force) =
        (0.0, 0.0, 0usize, (0.0f64, 0.0f64), 0.0f64);
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        let d = base.get(&b2p.0)?;
        plant.set(&b2p.1, &d)?;
        let d = base.get(&b2c.0)?;
        ctrl.set(&b2c.1, &d)?;
        let y = plant.get(&p2c.0)?;
        ctrl.set(&p2c.1, &y)?;
        let u = ctrl.get(&c2p.0)?;
        plant.set(&c2p.1, &u)?;
        if k == 0 {
            for s in [&mut base, &mut plant, &mut ctrl] {
                s.exit_init()?;
            }
        }
        let (p, rpy, bp, brpy) = (
            plant.get(&vr_p)?,
            plant.get(&vr_rpy)?,
            base.get(&vr_bp)?,
            base.get(&vr_brpy)?,
        );
        let (top, deck) = (pose_from(&p, &rpy), pose_from(&bp, &brpy));
        let ride = locked.get_or_insert_with(|| LockedRide::new(&top, &deck));
        let dev = ride.deviation(&top, &deck);
        off = (off.0.max(dev.0), off.1.max(dev.1));
        max_force = u.iter().fold(max_force, |m, f| m.max(f.abs()));
        if t >= 10.0 {
            se_p += (top.p - Vector3::new(0.0, 0.0, 0.18)).norm_squared();
            se_a += Vector3::from_column_slice(&rpy).norm_squared();
            n_ss += 1;
        }
        let row: Vec<f64> = plant
            .get(&p_rec)?
            .into_iter()
            .chain(ctrl.get(&c_rec)?)
            .chain(bp)
            .chain(brpy)
            .collect();
        let cells: Vec<String> = row.iter().map(|x| format!("{x:.9e}")).collect();
        writeln!(csv, "{t:.6},{}", cells.join(",")).map_err(|e| e.to_string())?;
        if k < n {
            for s in [&mut base, &mut plant, &mut ctrl] {
                s.step(t, h)?;
            }
        }
    }
    csv.flush().map_err(|e| e.to_string())?;
    Ok(Summary {
        pos_rms: (se_p / n_ss as f64).sqrt(),
        att_rms: (se_a / n_ss as f64).sqrt(),
        off_locked_ride: off,
        max_force,
    })
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "uncontrolled (gravity through J)",
            file: "uncontrolled_5_4.csv",
            integers: vec![("mode", 2)],
            reals: vec![],
        },
        Case {
            name: "proposed, friction-aware design",
            file: "proposed_5_4.csv",
            integers: vec![("mode", 0)],
            reals: vec![],
        },
        Case {
            name: "inverse dynamics, Table 4",
            file: "idc_table4_5_4.csv",
            integers: vec![("mode", 1)],
            reals: vec![("Kp", 250.0), ("Kd", 50.0), ("Ki", 10.0)],
        },
        Case {
            name: "inverse dynamics, Table 5",
            file: "idc_table5_5_4.csv",
            integers: vec![("mode", 1)],
            reals: vec![("Kp", 5500.0), ("Kd", 75.0), ("Ki", 30.0)],
        },
    ]
}

fn run_all(dir: &Path) -> Result<(), String> {
    println!("(5.4) deck motion, 0..20 s at 1 ms, three FMUs through the FMI ABI; plant leg friction 50 N s/m");
    println!(
        "{:<36} {:>16} {:>16} {:>14}",
        "controller", "pos rms 10-20 s", "att rms 10-20 s", "max |f_leg|"
    );
    for case in cases() {
        let path = dir.join(case.file);
        let s = cosimulate(&case, &path)?;
        println!(
            "{:<36} {:>13.4} mm {:>12.4} deg {:>12.2} N",
            case.name,
            s.pos_rms * 1e3,
            s.att_rms.to_degrees(),
            s.max_force
        );
        if case.integers.contains(&("mode", 2)) {
            println!(
                "{:<36} off the locked-leg ride by at most {:.2} mm, {:.3} deg",
                "",
                s.off_locked_ride.0 * 1e3,
                s.off_locked_ride.1.to_degrees()
            );
        }
    }
    println!("trajectories: {}/*.csv", dir.display());
    Ok(())
}

fn design() -> Result<(), String> {
    use stewart_fmu::control::controller::ControllerParams;
    let mut json = String::from("{\n");
    for (label, friction) in [("friction_aware", 50.0), ("dissertation", 0.0)] {
        let p = ControllerParams {
            design_friction: friction,
            ..ControllerParams::default()
        };
        let g = p.synthesize()?;
        println!("== {label} design (design_friction = {friction} N s/m): mu = {:.6}, slowest pole {:.4}, Clarabel {:.1} ms", g.mu, g.slowest_pole, g.solve_time * 1e3);
        for (kind, designs) in [
            ("K (translation)", &g.translation),
            ("K_rt (rotation)", &g.rotation),
        ] {
            for (axis, d) in ["x", "y", "z"].iter().zip(designs.iter()) {
                let k: Vec<String> = d.k.iter().map(|x| format!("{x:.4}")).collect();
                println!("  {kind} {axis}: [{}]", k.join(", "));
                let poles: Vec<String> = d
                    .poles
                    .iter()
                    .map(|z| format!("{:.4}{:+.4}i", z.re, z.im))
                    .collect();
                let inside = d.poles.iter().all(|z| d.region.contains(*z));
                let r = d.region;
                println!("      poles: {}", poles.join(" "));
                println!(
                    "      all in the region |s + {:.2}| < {:.2}, Re s < -{:.3}: {}",
                    r.centre,
                    r.radius,
                    r.xi,
                    if inside { "yes" } else { "NO" }
                );
            }
        }
        json += &format!(
            "  \"{label}\": {{\"design_friction\": {friction}, \"mu\": {}, \"slowest_pole\": {}, \"solve_time\": {}, \"K\": {:?}, \"K_rt\": {:?}}},\n",
            g.mu,
            g.slowest_pole,
            g.solve_time,
            g.translation.iter().map(|d| d.k.as_slice().to_vec()).collect::<Vec<_>>(),
            g.rotation.iter().map(|d| d.k.as_slice().to_vec()).collect::<Vec<_>>()
        );
    }
    json = json.trim_end_matches(",\n").to_string() + "\n}\n";
    std::fs::create_dir_all("results").map_err(|e| e.to_string())?;
    std::fs::write("results/design.json", json).map_err(|e| e.to_string())?;
    println!("wrote results/design.json");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package().map(|_| ()),
        Some("design") => design(),
        None => package().and_then(|_| {
            let dir = PathBuf::from("results");
            std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
            run_all(&dir)
        }),
        Some(other) => Err(format!(
            "unknown command '{other}'; use no argument (main job), 'package' or 'design'"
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
