//! The controller's declared feedthrough (`<ModelStructure>` output
//! dependencies) is exact: perturbing an input changes an output if and only
//! if the modelDescription says the output depends on it, checked in every
//! controller mode at a stance with nonzero errors and integral states.

use fmi2_export::description::{Causality, VarType};
use stewart::master::cosim::{Direct, Unit};
use stewart::stewart_controller::{INFO, XML};

/// Output value reference -> the input value references it depends on, as
/// the modelDescription declares (indices into ModelVariables, 1-based).
fn declared() -> Vec<(u32, Vec<u32>)> {
    let doc = roxmltree::Document::parse(XML).unwrap();
    let vars: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    let vr_of = |index: usize| -> u32 {
        vars[index - 1]
            .attribute("valueReference")
            .unwrap()
            .parse()
            .unwrap()
    };
    let outputs = doc
        .descendants()
        .find(|n| n.has_tag_name("Outputs"))
        .unwrap();
    outputs
        .children()
        .filter(|n| n.has_tag_name("Unknown"))
        .map(|u| {
            let index: usize = u.attribute("index").unwrap().parse().unwrap();
            let deps = u
                .attribute("dependencies")
                .unwrap_or("")
                .split_whitespace()
                .map(|d| vr_of(d.parse().unwrap()))
                .collect();
            (vr_of(index), deps)
        })
        .collect()
}

fn name(vr: u32) -> &'static str {
    INFO.variable(VarType::Real, vr).unwrap().name
}

/// The inputs of a stance off its reference on a tilted, moving deck.
fn stance() -> Vec<(&'static str, f64)> {
    let q = stewart_core::math::quat_from_euler(&nalgebra::Vector3::new(0.02, -0.015, 0.01));
    vec![
        ("p[1]", 0.002),
        ("p[2]", -0.001),
        ("p[3]", 0.182),
        ("q[1]", q[0]),
        ("q[2]", q[1]),
        ("q[3]", q[2]),
        ("q[4]", q[3]),
        ("v[1]", 0.01),
        ("v[2]", -0.02),
        ("v[3]", 0.005),
        ("w[1]", 0.03),
        ("w[2]", -0.01),
        ("w[3]", 0.02),
        ("base_p[1]", 0.003),
        ("base_p[2]", -0.002),
        ("base_p[3]", 0.004),
        ("base_rpy[1]", 0.01),
        ("base_rpy[2]", 0.02),
        ("base_rpy[3]", -0.01),
        ("p_ref[3]", 0.18),
        ("rpy_ref[1]", 0.001),
    ]
}

/// The leg lengths and rates of the stance on its deck (the deck still),
/// with the controller's default geometry.
fn legs_of_stance() -> (Vec<f64>, Vec<f64>) {
    use stewart_core::math::{quat_from_euler, rotation};
    use stewart_core::physics::geometry::{Geometry, JointLayout};
    use stewart_core::physics::kinematics::{Legs, Pose, Twist};
    let d = stewart::stewart_controller::Parameters::default();
    let layout = JointLayout::from_code(d.joint_layout).unwrap();
    let g = Geometry::new(d.r_t, d.r_b, d.phi_t, d.phi_b, layout);
    let x: std::collections::HashMap<&str, f64> = stance().into_iter().collect();
    let v3 = |b: &str| {
        nalgebra::Vector3::new(
            x[&*format!("{b}[1]")],
            x[&*format!("{b}[2]")],
            x[&*format!("{b}[3]")],
        )
    };
    let q = nalgebra::Vector4::new(x["q[1]"], x["q[2]"], x["q[3]"], x["q[4]"]);
    let top = Pose { p: v3("p"), q };
    let base = Pose {
        p: v3("base_p"),
        q: quat_from_euler(&v3("base_rpy")),
    };
    let legs = Legs::new(&g, &top, &base);
    let twist = Twist {
        v: v3("v"),
        w: rotation(&q) * v3("w"),
    };
    let rates = legs.rates(&twist, &Twist::default());
    (legs.length.to_vec(), rates.as_slice().to_vec())
}

/// Which outputs move when each input moves, for controller `mode` with
/// the design inertia `I_xx`, on the stance's deck or (`governed`) on a deck
/// tilted and raised beyond what the stroke compensates, where the
/// reference governor moves the reference with the deck; with the
/// disturbance observer at `observer` rad/s (certified on the default
/// envelope up to 3.5).
/// With `encoders`, the controller measures the top by its legs
/// (`measurement` = 1), whose inputs then hold the stance's lengths and
/// rates.
fn observed(
    mode: i32,
    i_xx: f64,
    governed: bool,
    observer: f64,
    encoders: bool,
) -> Vec<(u32, Vec<u32>)> {
    let mut c = Direct::of("StewartController", "deps").unwrap();
    c.start(0.0, 1.0).unwrap();
    let mode_vr = INFO.named("mode").unwrap().vr;
    c.set_integer(&[mode_vr], &[mode]).unwrap();
    if encoders {
        let measurement = INFO.named("measurement").unwrap().vr;
        c.set_integer(&[measurement], &[1]).unwrap();
    }
    c.set_real(&[c.vr("I_xx").unwrap()], &[i_xx]).unwrap();
    c.set_real(&[c.vr("observer_bandwidth").unwrap()], &[observer])
        .unwrap();
    for (n, x) in stance() {
        c.set_real(&[c.vr(n).unwrap()], &[x]).unwrap();
    }
    if encoders {
        let (lengths, rates) = legs_of_stance();
        c.set_real(&c.vrs("leg_length", 6).unwrap(), &lengths)
            .unwrap();
        c.set_real(&c.vrs("leg_rate", 6).unwrap(), &rates).unwrap();
    }
    if governed && mode == 1 {
        // One share for the whole reference: every reference component
        // then moves the governed reference (by priority, a degree of
        // freedom given up entirely rides with the deck, its reference
        // component moving nothing).
        for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
            let rank = INFO.named(&format!("give_way_{dof}")).unwrap().vr;
            c.set_integer(&[rank], &[1]).unwrap();
        }
    }
    if governed {
        for (n, x) in [
            ("base_p[3]", 0.05),
            ("base_rpy[1]", 0.3),
            ("base_rpy[2]", -0.2),
        ] {
            c.set_real(&[c.vr(n).unwrap()], &[x]).unwrap();
        }
    }
    c.exit_init().unwrap();
    for k in 0..20 {
        c.step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let share = c.get(&[c.vr("reference_share").unwrap()]).unwrap()[0];
    assert_eq!(
        share < 1.0,
        governed,
        "the governor acts only on the raised deck: share {share}"
    );
    let inputs: Vec<u32> = INFO
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let outputs: Vec<u32> = INFO
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect();
    let read = |c: &mut Direct| c.get(&outputs).unwrap();
    // The pose set again: a measurement of age 0, as every one below (the
    // command maps its wrench through the stance moved on by the age).
    let p1 = c.vr("p[1]").unwrap();
    let p1_now = c.get(&[p1]).unwrap();
    c.set_real(&[p1], &p1_now).unwrap();
    let l1 = c.vr("leg_length[1]").unwrap();
    let l1_now = c.get(&[l1]).unwrap();
    c.set_real(&[l1], &l1_now).unwrap();
    let base = read(&mut c);
    let mut moved: Vec<Vec<u32>> = vec![Vec::new(); outputs.len()];
    // The zero quaternion means "no measurement yet": the controller then
    // acts on its reference stance, so every output that changes with it
    // depends on q as a whole (a switch no small perturbation shows).
    let q: Vec<u32> = (1..=4).map(|k| c.vr(&format!("q[{k}]")).unwrap()).collect();
    let q_now = c.get(&q).unwrap();
    c.set_real(&q, &[0.0; 4]).unwrap();
    let y = read(&mut c);
    c.set_real(&q, &q_now).unwrap();
    for (k, (a, b)) in y.iter().zip(&base).enumerate() {
        if (a - b).abs() > 1e-12 * (1.0 + b.abs()) {
            moved[k].extend(&q);
        }
    }
    for &i in &inputs {
        let x = c.get(&[i]).unwrap()[0];
        c.set_real(&[i], &[x + 1e-5]).unwrap();
        let y = read(&mut c);
        c.set_real(&[i], &[x]).unwrap();
        for (k, (a, b)) in y.iter().zip(&base).enumerate() {
            if (a - b).abs() > 1e-12 * (1.0 + b.abs()) {
                moved[k].push(i);
            }
        }
    }
    outputs.into_iter().zip(moved).collect()
}

#[test]
fn the_controllers_declared_dependencies_are_exact() {
    let declared = declared();
    // Every mode; and an inertia with I_xx != I_yy, without which the z
    // torque happens not to depend on w_x and w_y (their gyroscopic term
    // (I_yy - I_xx) w_x w_y vanishes).
    // Governed (modes 0 and 1, mode 1 by one share), the force and torque
    // also follow the deck and the whole reference.
    // The observer's estimate moves with the axis velocity (mode 0 only).
    // Measured by the legs' encoders, every mode.
    let cases = [
        (0, 1.705e-4, false, 0.0, false),
        (1, 1.705e-4, false, 0.0, false),
        (2, 1.705e-4, false, 0.0, false),
        (0, 2.0e-4, false, 0.0, false),
        (1, 2.0e-4, false, 0.0, false),
        (0, 1.705e-4, true, 0.0, false),
        (1, 2.0e-4, true, 0.0, false),
        (0, 2.0e-4, false, 3.0, false),
        (0, 2.0e-4, false, 3.0, true),
        (1, 2.0e-4, true, 0.0, true),
        (2, 2.0e-4, false, 0.0, true),
    ];
    let runs: Vec<Vec<(u32, Vec<u32>)>> = cases
        .iter()
        .map(|(m, i, g, o, e)| observed(*m, *i, *g, *o, *e))
        .collect();
    for (out, deps) in &declared {
        let seen: std::collections::BTreeSet<u32> = runs
            .iter()
            .flat_map(|r| r.iter().find(|(o, _)| o == out).unwrap().1.clone())
            .collect();
        let declared: std::collections::BTreeSet<u32> = deps.iter().copied().collect();
        let undeclared: Vec<&str> = seen.difference(&declared).map(|v| name(*v)).collect();
        let unseen: Vec<&str> = declared.difference(&seen).map(|v| name(*v)).collect();
        assert!(
            undeclared.is_empty(),
            "{} moves with undeclared inputs {undeclared:?}",
            name(*out)
        );
        assert!(
            unseen.is_empty(),
            "{} is declared to depend on {unseen:?}, which never move it",
            name(*out)
        );
    }
}
