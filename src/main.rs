//! `stewart`: packages the FMUs and co-simulates them.
//!
//! - `stewart` (no arguments): package, then co-simulate the three FMUs on
//!   the (5.4) deck motion with each controller (uncontrolled, proposed,
//!   inverse dynamics with Tables 4 and 5); writes `results/*.csv` and prints
//!   the steady-state errors.
//! - `stewart run <scenario.toml>`: one scenario file (see scenarios/).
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
use stewart_fmu::scenario::{Scenario, Value};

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

struct Summary {
    pos_rms: f64,
    att_rms: f64,
    off_locked_ride: (f64, f64),
    max_force: f64,
    /// Steady state (t >= 10 s): position error (m), attitude (rad), leg forces (N).
    ss_pos: Vec<[f64; 3]>,
    ss_att: Vec<[f64; 3]>,
    ss_force: Vec<[f64; 6]>,
}

/// Sets a scenario's parameters on one FMU.
fn apply(slave: &mut Slave, settings: &[(String, Value)]) -> Result<(), String> {
    for (name, value) in settings {
        match value {
            Value::Real(x) => {
                let vr = slave.vr(name)?;
                slave.set(&[vr], &[*x])?;
            }
            Value::Integer(i) => slave.set_integer(name, *i)?,
        }
    }
    Ok(())
}

/// The controller's measurement inputs from the plant's sensor outputs
/// (`p[1]` from `p_meas[1]` and so on).
fn measured_wires(plant: &Slave, ctrl: &Slave) -> Result<(Vec<u32>, Vec<u32>), String> {
    let (mut from, mut to) = (Vec::new(), Vec::new());
    for (base, n) in [("p", 3), ("q", 4), ("v", 3), ("w", 3)] {
        from.extend(plant.vrs(&format!("{base}_meas"), n)?);
        to.extend(ctrl.vrs(base, n)?);
    }
    Ok((from, to))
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
fn cosimulate(sc: &Scenario, out: &Path, progress: bool) -> Result<Summary, String> {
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
    let (t0, t1, h) = (0.0, sc.stop_time, sc.step);
    for s in [&mut base, &mut plant, &mut ctrl] {
        s.start(t0, t1)?;
    }
    apply(&mut base, &sc.deck)?;
    apply(&mut plant, &sc.plant)?;
    apply(&mut ctrl, &sc.controller)?;
    let (b2p, b2c, p2c, c2p) = (
        wires(&base, &plant),
        wires(&base, &ctrl),
        if sc.measured {
            measured_wires(&plant, &ctrl)?
        } else {
            wires(&plant, &ctrl)
        },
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
    let (mut ss_pos, mut ss_att, mut ss_force) = (Vec::new(), Vec::new(), Vec::new());
    let (mut se_p, mut se_a, mut n_ss, mut off, mut max_force) =
        (0.0, 0.0, 0usize, (0.0f64, 0.0f64), 0.0f64);
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        if progress && k % (n / 20).max(1) == 0 {
            eprint!("\r  {:>3.0} %  t = {t:6.2} s", 100.0 * k as f64 / n as f64);
        }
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
        if t >= 0.5 * t1 && k < n {
            let e = top.p - Vector3::new(0.0, 0.0, 0.18);
            se_p += e.norm_squared();
            se_a += Vector3::from_column_slice(&rpy).norm_squared();
            n_ss += 1;
            ss_pos.push([e.x, e.y, e.z]);
            ss_att.push([rpy[0], rpy[1], rpy[2]]);
            ss_force.push([u[0], u[1], u[2], u[3], u[4], u[5]]);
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
    if progress {
        eprintln!();
    }
    Ok(Summary {
        pos_rms: (se_p / n_ss as f64).sqrt(),
        att_rms: (se_a / n_ss as f64).sqrt(),
        off_locked_ride: off,
        max_force,
        ss_pos,
        ss_att,
        ss_force,
    })
}

fn scenario(stem: &str) -> Result<Scenario, String> {
    Scenario::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{stem}.toml")),
    )
}

/// The main job's scenarios: (5.4) with three controllers, then 5.3.3.
const MAIN_5_4: [&str; 3] = [
    "5_3_1_uncontrolled",
    "5_3_1_proposed",
    "5_3_1_dissertation_design",
];
const MAIN_5_3_3: [&str; 3] = ["5_3_3_proposed", "5_3_3_idc_table4", "5_3_3_idc_table5"];

/// Table 7's figures for one run over t = 10..20 s at 1 kHz.
struct Figures {
    pos: f64,
    att: f64,
    effort: f64,
    swing: [f64; 6],
}

fn figures(s: &Summary) -> Figures {
    use stewart_fmu::metrics::{control_swing, integral_of_square};
    let dt = 1e-3;
    Figures {
        pos: integral_of_square(&s.ss_pos, dt),
        att: integral_of_square(&s.ss_att, dt),
        effort: integral_of_square(&s.ss_force, dt),
        swing: control_swing(&s.ss_force, 25),
    }
}

fn run_all(dir: &Path) -> Result<(), String> {
    println!("(5.4) deck motion, 0..20 s at 1 ms, three FMUs through the FMI ABI; plant leg friction 50 N s/m");
    println!(
        "{:<40} {:>16} {:>16} {:>14}",
        "controller", "pos rms 10-20 s", "att rms 10-20 s", "max |f_leg|"
    );
    let mut lines = Vec::new();
    for stem in MAIN_5_4 {
        let case = scenario(stem)?;
        match cosimulate(&case, &dir.join(format!("{stem}.csv")), false) {
            Ok(s) => {
                let line = format!(
                    "| {} | {:.4} mm | {:.4} deg | {:.2} N |",
                    case.name,
                    s.pos_rms * 1e3,
                    s.att_rms.to_degrees(),
                    s.max_force
                );
                println!(
                    "{:<40} {:>13.4} mm {:>12.4} deg {:>12.2} N",
                    case.name,
                    s.pos_rms * 1e3,
                    s.att_rms.to_degrees(),
                    s.max_force
                );
                lines.push(line);
                if case
                    .controller
                    .contains(&("mode".to_string(), Value::Integer(2)))
                {
                    println!(
                        "{:<40} off the locked-leg ride by at most {:.2} mm, {:.3} deg",
                        "",
                        s.off_locked_ride.0 * 1e3,
                        s.off_locked_ride.1.to_degrees()
                    );
                }
            }
            Err(e) => {
                println!("{:<40} stopped: {e}", case.name);
                lines.push(format!(
                    "| {} | stopped: {} | | |",
                    case.name,
                    e.replace('|', "/")
                ));
            }
        }
    }
    println!("\nSection 5.3.3: (5.4), payload m_l = 1.56 kg off-centre, 60 dB sensor noise; figures over t = 10..20 s");
    let mut rows = Vec::new();
    for stem in MAIN_5_3_3 {
        let case = scenario(stem)?;
        let s = cosimulate(&case, &dir.join(format!("{stem}.csv")), false)?;
        rows.push((case.name, figures(&s)));
    }
    let report = report(&lines, &rows);
    std::fs::write(dir.join("report.md"), &report).map_err(|e| e.to_string())?;
    for line in report.lines().filter(|l| l.starts_with('|')) {
        println!("{line}");
    }
    println!(
        "trajectories: {0}/*.csv; report: {0}/report.md",
        dir.display()
    );
    Ok(())
}

/// report.md: the tables are filled from this run; the dissertation's
/// published figures stand beside them for comparison.
fn report(lines_5_4: &[String], rows: &[(String, Figures)]) -> String {
    let mut r = String::from("# Co-simulation report\n\nGenerated by `cargo run --release` from this run: BaseMotion, StewartPlatform and StewartController through the FMI 2.0 C ABI at 1 ms, 0..20 s, plant leg friction 50 N s/m.\n\n");
    r += "## (5.4) deck motion, true measurements\n\nSteady-state RMS errors from home over t = 10..20 s.\n\n| controller | position error | attitude error | largest leg force |\n|---|---|---|---|\n";
    for l in lines_5_4 {
        r += l;
        r += "\n";
    }
    r += "\n## Section 5.3.3: payload and 60 dB sensor noise\n\nPayload m_l = 1.56 kg at (20, 0, 30) mm from O_T (the text gives no offset); noise from the plant's sensor model (seed 1), the controller measuring `*_meas`.\n\n";
    r += "### Table 6 analogue: control swing (largest max - min over 25 samples at 1 kHz, per actuator, N)\n\n| controller | f1 | f2 | f3 | f4 | f5 | f6 |\n|---|---|---|---|---|---|---|\n";
    for (name, f) in rows {
        r += &format!(
            "| {name} | {} |\n",
            f.swing
                .iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
    r += "| dissertation: suggested | 0.6588 | 0.6843 | 0.6653 | 0.6584 | 0.6786 | 0.6712 |\n| dissertation: IDC, similar control signal | 0.7385 | 0.6809 | 0.7158 | 0.7180 | 0.6802 | 0.7200 |\n| dissertation: IDC, similar system response | 8.8455 | 8.8296 | 8.6450 | 8.5948 | 8.8067 | 8.6967 |\n";
    r += "\n### Table 7 analogue: integrals of squares over t = 10..20 s (the (2.29) form without the root, NOTES item 12), and their roots\n\n| controller | int |e_p|^2 dt (mm^2 s) | root (mm s^0.5) | int |e_att|^2 dt (deg^2 s) | root | int |f|^2 dt (N^2 s) | root | largest swing (N) |\n|---|---|---|---|---|---|---|---|\n";
    for (name, f) in rows {
        let (p, a) = (f.pos * 1e6, f.att * (180.0 / std::f64::consts::PI).powi(2));
        r += &format!(
            "| {name} | {p:.4} | {:.4} | {a:.4} | {:.4} | {:.2} | {:.2} | {:.4} |\n",
            p.sqrt(),
            a.sqrt(),
            f.effort,
            f.effort.sqrt(),
            f.swing.iter().fold(0.0f64, |m, x| m.max(*x))
        );
    }
    r += "\nThe dissertation's Table 7 (units not stated): position error 0.7320 / 16.3439 / 0.7360, attitude error 0.0556 / 0.0612 / 0.0241, control effort 852.46 / 871.91 / 873.03, control swing 1.6054 / 1.7372 / 21.4010 (suggested / IDC similar signal / IDC similar response).\n";
    if let [(_, s), (_, i4), (_, i5)] = rows {
        use stewart_fmu::metrics::relative_to;
        let sw = |f: &Figures| f.swing.iter().fold(0.0f64, |m, x| m.max(*x));
        r += "\n### Table 8 analogue: relative to the proposed controller, (proposed - other) / proposed on the roots above\n\n| controller | position error | attitude error | control effort | control swing |\n|---|---|---|---|---|\n";
        for (name, o) in [("IDC, Table 4", i4), ("IDC, Table 5", i5)] {
            r += &format!(
                "| {name} | {:+.1} % | {:+.1} % | {:+.1} % | {:+.1} % |\n",
                100.0 * relative_to(s.pos.sqrt(), o.pos.sqrt()),
                100.0 * relative_to(s.att.sqrt(), o.att.sqrt()),
                100.0 * relative_to(s.effort.sqrt(), o.effort.sqrt()),
                100.0 * relative_to(sw(s), sw(o))
            );
        }
        r += "| dissertation: IDC, similar control signal | -2,132 % | -10.07 % | -2.28 % | -8.20 % |\n| dissertation: IDC, similar system response | -0.54 % | +56.65 % | -2.41 % | -1,233 % |\n";
        r += &format!(
            "\nRatios the dissertation highlights: IDC (Table 4) position error / proposed = {:.1} here (published about 22); IDC (Table 5) control swing / proposed = {:.1} here (published about 13).\n",
            (i4.pos / s.pos).sqrt(),
            sw(i5) / sw(s)
        );
    }
    r += "\nWhy the figures differ from the dissertation's: this plant integrates the platform's dynamics on legs with 50 N s/m friction each (NOTES items 14, 19-20), so the deck drags the platform through the legs; the inverse dynamics controller's torques, scaled by the 1.7e-4 kg m^2 inertia (Kp I_m = 0.04 N m/rad with Table 4), are small against the legs' rotational friction (about 1.8 N m s), and its attitude rides with the deck; its position error under the payload is dominated by the sag (m - m0) g / (m0 Kp). The proposed controller is the friction-aware design (README), not the published gains, which diverge on this plant.\n";
    r
}

/// `stewart run <scenario.toml>`: one scenario, its trajectories to
/// `results/<stem>.csv`, a summary on the terminal.
fn run_scenario(path: &Path) -> Result<(), String> {
    let sc = Scenario::load(path)?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("scenario");
    std::fs::create_dir_all("results").map_err(|e| e.to_string())?;
    let out = PathBuf::from("results").join(format!("{stem}.csv"));
    println!("{}: 0..{} s at {} s", sc.name, sc.stop_time, sc.step);
    let s = cosimulate(&sc, &out, true)?;
    println!(
        "  second half: position error rms {:.4} mm, attitude rms {:.4} deg; largest leg force {:.2} N\n  trajectories: {}",
        s.pos_rms * 1e3,
        s.att_rms.to_degrees(),
        s.max_force,
        out.display()
    );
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
        Some("run") => match args.get(1) {
            Some(file) => package().and_then(|_| run_scenario(Path::new(file))),
            None => Err("usage: stewart run <scenario.toml>".into()),
        },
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
