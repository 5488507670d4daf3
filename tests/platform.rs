//! One platform description for plant and controller (`[platform]`), the
//! controller's check of the leg lengths it receives, and the Froude
//! scaling of the design: the full-scale platform of
//! `scenarios/fullscale_hs2p5_tp8.toml` is the Froude image of the lab one.

use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::Scenario;

fn scenario(path: &str) -> Scenario {
    Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

fn largest(rec: &Recording, name: &str) -> f64 {
    rec.column(name)
        .unwrap()
        .iter()
        .fold(0.0, |m, x| f64::max(m, x.abs()))
}

/// The full-scale scenario against the same sea and platform at 1:25 (the
/// lab platform's defaults; Hs 2.5 m seen at 1:25): lengths x25, time x5,
/// forces x25^3, angles equal, over the first 20 s at full scale.
/// The worst relative gap between the full-scale run and the lab run scaled
/// up, with the plant's `integrator` (0 exponential, 1 RK4) and the
/// controller's `design` (0 robust, 1 friction-aware).
fn froude_gap(integrator: i32, design: i32) -> f64 {
    use stewart::master::scenario::Value;
    let mut full = scenario("scenarios/fullscale_hs2p5_tp8.toml");
    full.stop_time = 20.0;
    // The dynamics' image: the true pose measured. (A platform's encoders
    // keep their counts at every scale, so sensing is no Froude image.)
    full.sensors = stewart::master::sensors::Sensors::Ideal;
    let mut lab = Scenario::parse(
        "stop_time = 4.0\nrecord_interval = 0.01\n[ship]\nhs = 2.5\ntp = 8.0\nfroude_scale = 25.0\nramp_duration = 4.0\n[ship_deck]\n\"mount_position_body[1]\" = 0.8\n\"mount_position_body[3]\" = -0.32\nslow_motion_period = 20.0\n[controller]\nmode = 0\n",
    )
    .unwrap();
    for sc in [&mut full, &mut lab] {
        sc.plant
            .push(("integrator".into(), Value::Integer(integrator)));
        sc.controller
            .push(("design".into(), Value::Integer(design)));
        // The feedforward would cancel the deck's friction and leave errors
        // too small to compare (it scales as the rest: its friction is
        // [platform]'s).
        sc.controller
            .push(("feedforward".into(), Value::Integer(0)));
    }
    let (big, small) = (run_direct(&full).unwrap(), run_direct(&lab).unwrap());
    assert_eq!(big.rows.len(), small.rows.len());
    let mut worst = 0.0f64;
    for (name, factor) in [
        ("p[1]", 25.0),
        ("p[3]", 25.0),
        ("base_p[3]", 25.0),
        ("leg_length[4]", 25.0),
        ("rpy[1]", 1.0),
        ("rpy[2]", 1.0),
        ("leg_force[2]", 15625.0),
        ("position_error[1]", 25.0),
    ] {
        let (b, s) = (big.column(name).unwrap(), small.column(name).unwrap());
        let scale = largest(&big, name);
        assert!(scale > 0.0, "{name} moved");
        let gap = b
            .iter()
            .zip(&s)
            .fold(0.0f64, |m, (b, s)| m.max((b - s * factor).abs()))
            / scale;
        println!("integrator {integrator}, design {design}, {name}: largest gap {gap:.2e} of its largest value {scale:.4}");
        worst = worst.max(gap);
    }
    // The error signals are the interesting part, not only the deck motion.
    let e = big.column("position_error[1]").unwrap();
    assert!(e.iter().any(|x| x.abs() > 1e-3));
    worst
}

/// The full-scale scenario against the same sea and platform at 1:25 (the
/// lab platform's defaults; Hs 2.5 m seen at 1:25): lengths x25, time x5,
/// forces x25^3, angles equal, over the first 20 s at full scale.
#[test]
fn the_full_scale_platform_is_the_froude_image_of_the_lab_one() {
    // Solved in normalized time, the full-scale LMIs are the lab ones, and
    // RK4's substeps follow the stiffness: with the friction-aware design
    // the two runs agree to rounding (measured: 1.5e-13).
    let rk4 = froude_gap(1, 1);
    assert!(rk4 < 1e-9, "RK4: worst relative gap {rk4:.2e}");
    // The robust design's LMIs are the lab ones to rounding as well, but
    // its gain-bound optimum is not unique (many Q and Y give the smallest
    // bound), and rounding moves Clarabel's answer within that set: the
    // gains differ by more than rounding (measured gap: 3.2e-6).
    let robust = froude_gap(1, 0);
    assert!(
        robust < 1e-4,
        "robust design, RK4: worst relative gap {robust:.2e}"
    );
    // The exponential integrator keeps its damping operator while the
    // stance changes by less than 0.1 %: a scale-free rule, but rounding of
    // the scaled numbers moves some of its decisions by a step, and each
    // moves the run by about the operator's tolerance (measured: 1.4e-7).
    let exponential = froude_gap(0, 1);
    assert!(
        exponential < 1e-6,
        "exponential: worst relative gap {exponential:.2e}"
    );
}

/// A plant and a controller set up with different base radii: the first
/// step is refused with the leg and both lengths named.
#[test]
fn a_controller_with_another_geometry_is_refused_at_the_first_step() {
    let sc = Scenario::parse("stop_time = 0.01\n[deck]\npreset = 1\n[controller]\nr_B = 0.21\n")
        .unwrap();
    let err = run_direct(&sc).unwrap_err();
    assert!(
        err.contains("leg_length[") && err.contains("different platforms"),
        "{err}"
    );
    // Within the tolerance (0.5 % of a leg): accepted.
    let sc = Scenario::parse("stop_time = 0.01\n[deck]\npreset = 1\n[controller]\nr_B = 0.2002\n")
        .unwrap();
    run_direct(&sc).unwrap();
}

/// A platform ten times the lab one, described once: no design constant
/// tuned by hand (Table 3 as printed fails (4.39a) on it), stable on the
/// (5.4) deck motion, its errors small against its size.
#[test]
fn a_platform_ten_times_larger_works_from_its_description_alone() {
    let sc = Scenario::parse(
        "stop_time = 10.0\nrecord_interval = 0.01\nstep = 0.001\n[deck]\npreset = 1\n[platform]\nr_T = 1.25\nr_B = 2.0\nm = 1360.0\nI_xx = 17.05\nI_yy = 17.05\nI_zz = 34.08\nhome_height = 1.8\nleg_friction = 15811.0\nstroke_min = 1.4\nstroke_max = 2.7\nforce_limit = 500000.0\n[plant]\nstop_stiffness = 1e7\nstop_damping = 63246.0\n[controller]\nmode = 0\n",
    )
    .unwrap();
    let rec = run_direct(&sc).unwrap();
    let z = rec.column("p[3]").unwrap();
    let half = z.len() / 2;
    let drift = z[half..].iter().fold(0.0f64, |m, z| m.max((z - 1.8).abs()));
    assert!(
        drift < 0.005,
        "largest height error {drift} m on a 1.8 m platform"
    );
    let f = largest(&rec, "leg_force[1]");
    assert!(
        f < 500000.0 && f > 1360.0 * 9.85 / 6.0 * 0.5,
        "leg force {f} N"
    );
    let mut as_printed = sc.clone();
    as_printed.controller.push((
        "design_scaling".into(),
        stewart::master::scenario::Value::Integer(0),
    ));
    let err = run_direct(&as_printed).unwrap_err();
    assert!(err.contains("(4.39a)"), "{err}");
}

/// A String parameter from a scenario file: ShipMotion's `rao_file`,
/// relative to the scenario's directory, reaches the FMU through the master
/// (here a table with the heave RAO doubled: the deck heaves twice as much).
#[test]
fn a_scenario_gives_its_own_rao_table_relative_to_itself() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("rao_scenario");
    std::fs::create_dir_all(&dir).unwrap();
    let table = seakeeping::rao::GENERIC_VESSEL;
    let mut heave = None;
    let doubled: Vec<String> = table
        .lines()
        .map(|line| {
            if line.starts_with('#') {
                return line.to_string();
            }
            let mut f: Vec<String> = line.split(',').map(str::to_string).collect();
            match heave {
                None => {
                    heave = f.iter().position(|c| c == "heave_amp_m_per_m");
                }
                Some(k) => f[k] = format!("{:?}", 2.0 * f[k].parse::<f64>().unwrap()),
            }
            f.join(",")
        })
        .collect();
    std::fs::write(dir.join("doubled heave.csv"), doubled.join("\n") + "\n").unwrap();
    let body = "stop_time = 3.0\nrecord_interval = 0.01\n[ship]\nhs = 1.0\ntp = 8.0\nfroude_scale = 25.0\nramp_duration = 1.0\nwave_heading = 3.141592653589793\n";
    std::fs::write(dir.join("plain.toml"), body).unwrap();
    std::fs::write(
        dir.join("mine.toml"),
        format!("{body}rao_file = \"doubled heave.csv\"\n"),
    )
    .unwrap();
    let plain = run_direct(&Scenario::load(&dir.join("plain.toml")).unwrap()).unwrap();
    let sc = Scenario::load(&dir.join("mine.toml")).unwrap();
    let mine = run_direct(&sc).unwrap();
    // Head seas (180 deg), the mount at the CoG: the deck's heave is the
    // ship's, twice as large, and its pitch unchanged.
    let (a, b) = (
        plain.column("base_p[3]").unwrap(),
        mine.column("base_p[3]").unwrap(),
    );
    assert!(largest(&plain, "base_p[3]") > 1e-4);
    for (a, b) in a.iter().zip(&b) {
        assert!((b - 2.0 * a).abs() <= 1e-9 * (1.0 + a.abs()), "{a} {b}");
    }
    assert_eq!(
        plain.column("cog_rpy[2]").unwrap(),
        mine.column("cog_rpy[2]").unwrap()
    );
    let missing = Scenario::parse("[ship]\nrao_file = \"nowhere.csv\"\n").unwrap();
    let err = run_direct(&missing).unwrap_err();
    assert!(
        err.contains("rao_file") && err.contains("nowhere.csv"),
        "{err}"
    );
}
