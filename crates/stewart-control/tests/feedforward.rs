//! The deck-motion feedforward, through the loop's public face: what it
//! leaves of the friction a moving deck drives through the legs, with the
//! friction given and with it estimated online.

use nalgebra::{Vector3, Vector6};
use stewart_control::control::controller::Controller;
use stewart_control::control::design_cache::design;
use stewart_control::control::friction::LegSensors;
use stewart_control::control::params::{ControllerParams, Mode};
use stewart_control::control::signals::Measurement;
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose, Twist};

/// The loop of `params` with the design the cache gives it.
fn designed(params: ControllerParams) -> Controller {
    let gains = design(&params, None).unwrap().map(|(g, _)| g);
    Controller::new(params, gains).unwrap()
}

/// Deck-motion feedforward with a known answer: the platform held still
/// at a tilted, offset stance on a deck moving at a constant twist. The
/// plant's legs give `u - c l_dot` (`Actuator::passive_force`) with `l_dot`
/// from `Legs::rates` (3.12): with the feedforward the wrench they put on
/// the platform is the one commanded without a moving deck, to rounding;
/// without it the deck's friction wrench is there in full. In every
/// feedback mode; never in gravity-only (the uncontrolled twin).
#[test]
fn the_feedforward_cancels_the_friction_a_moving_deck_drives_through_the_legs() {
    use stewart_core::physics::actuator::ActuatorParams;
    let c_leg = 50.0;
    let actuator = ActuatorParams {
        friction: c_leg,
        ..ActuatorParams::reference()
    };
    let mut m = Measurement::at_rest(0.18);
    m.p += Vector3::new(0.003, -0.002, 0.004);
    m.q = stewart_core::math::quat_from_euler(&Vector3::new(0.02, -0.01, 0.03));
    m.base.p = Vector3::new(0.001, 0.002, -0.003);
    m.base.q = stewart_core::math::quat_from_euler(&Vector3::new(-0.01, 0.015, 0.0));
    let still = m;
    m.base_twist = Twist {
        v: Vector3::new(0.05, -0.03, 0.08),
        w: Vector3::new(0.2, -0.1, 0.05),
    };
    let legs = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
    let rates = legs.rates(&Twist::default(), &m.base_twist);
    let on_platform = |u: &Vector6<f64>| {
        let f = Vector6::from_fn(|i, _| u[i] + actuator.passive_force(legs.length[i], rates[i]));
        let (force, torque) = legs.wrench_on_top(&f);
        Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    };
    let commanded = |u: &Vector6<f64>| {
        let (force, torque) = legs.wrench_on_top(u);
        Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    };
    for mode in [Mode::Proposed, Mode::InverseDynamics, Mode::GravityOnly] {
        let with = |ff: Option<f64>| {
            designed(ControllerParams {
                mode,
                feedforward_friction: ff,
                ..ControllerParams::reference()
            })
        };
        let (on, off) = (with(Some(c_leg)), with(None));
        let target = commanded(&off.command(&still).unwrap().leg_force);
        let deck_wrench = (on_platform(&off.command(&m).unwrap().leg_force) - target).norm();
        let left = (on_platform(&on.command(&m).unwrap().leg_force) - target).norm();
        println!("{mode:?}: deck's friction wrench {deck_wrench:.4e}, left with the feedforward {left:.3e}");
        assert!(deck_wrench > 1.0, "{mode:?}: the deck drives {deck_wrench}");
        if mode == Mode::GravityOnly {
            assert!((left - deck_wrench).abs() < 1e-12 * deck_wrench);
        } else {
            assert!(left < 1e-12 * deck_wrench, "{mode:?}: {left:e} left");
        }
    }
}

/// The feedforward with the online estimate, a known answer: the
/// platform held at its reference on a deck moving at a constant twist,
/// the plant's friction 75 N s/m against the estimate's prior 50. The
/// leg sensors are the plant's law (`total = applied + passive force`).
/// The friction left on the platform is `|c_hat - c| / c` of the deck's
/// friction wrench: a third at the start. The prior is as uncertain as
/// the information floor, so the first steps of moving legs outweigh
/// it: within half a memory the share left is below 1e-5.
#[test]
fn the_estimated_feedforward_cancels_a_friction_it_was_not_given() {
    use stewart_core::physics::actuator::ActuatorParams;
    let c_plant = 75.0;
    let actuator = ActuatorParams {
        friction: c_plant,
        ..ActuatorParams::reference()
    };
    let mut m = Measurement::at_rest(0.18);
    let still = m;
    m.base_twist = Twist {
        v: Vector3::new(0.05, -0.03, 0.08),
        w: Vector3::new(0.2, -0.1, 0.05),
    };
    let legs = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
    let rates = legs.rates(&Twist::default(), &m.base_twist);
    let passive = Vector6::from_fn(|i, _| actuator.passive_force(legs.length[i], rates[i]));
    let wrench = |f: &Vector6<f64>| {
        let (force, torque) = legs.wrench_on_top(f);
        Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    };
    let deck_wrench = wrench(&passive).norm();
    let mut c = designed(ControllerParams::reference());
    let memory = c.params.friction_estimation.unwrap().memory;
    let h = 1e-3;
    let left = |c: &Controller| {
        let u = c.command(&m).unwrap().leg_force;
        (wrench(&(u + passive)) - wrench(&c.command(&still).unwrap().leg_force)).norm()
            / deck_wrench
    };
    let mut shares = Vec::new();
    for k in 0..(5.0 * memory / h).round() as usize {
        if k % (memory / h / 2.0).round() as usize == 0 {
            shares.push((k as f64 * h, left(&c), c.feedforward_friction()));
        }
        let applied = c.command(&m).unwrap().leg_force;
        let mut sensed = m;
        sensed.legs = LegSensors {
            length: legs.length.into(),
            rate: rates,
            applied,
            total: applied + passive,
        };
        c.advance(&sensed, h);
    }
    shares.push((5.0 * memory, left(&c), c.feedforward_friction()));
    for (t, share, c_hat) in &shares {
        println!("t = {t:.1} s: estimate {c_hat:.4} N s/m, friction left {share:.3e} of {deck_wrench:.3} N");
        let expected = (c_hat - c_plant).abs() / c_plant;
        assert!(
            (share - expected).abs() < 1e-9,
            "{t}: {share} against {expected}"
        );
    }
    assert!((shares[0].1 - 1.0 / 3.0).abs() < 1e-9);
    assert!(shares[1..].iter().all(|s| s.1 < 1e-5), "{shares:?}");
}
