//! The mount adapter: hand-known stances, derivatives by finite
//! differences, the slow-motion filter's response.

use nalgebra::{Rotation3, Vector3, Vector6};
use seakeeping::mount::{deck_state, Reference};
use seakeeping::{FroudeScale, Jonswap, Mount, RaoTable, Sea, ShipMotion, ShipState, SlowMotion};
use stewart_core::math::rotation;

fn at_rest(eta: Vector6<f64>) -> ShipState {
    ShipState {
        eta,
        nu: Vector6::zeros(),
        nu_dot: Vector6::zeros(),
        elevation: 0.0,
    }
}

fn fixed_reference(ship: &ShipState, mount: &Mount) -> Reference {
    let [p, _, _] = seakeeping::mount::mount_point(ship, mount);
    Reference {
        position: [p, Vector3::zeros(), Vector3::zeros()],
        heading: [ship.eta[5], 0.0, 0.0],
    }
}

#[test]
fn a_level_ship_at_rest_puts_the_base_at_the_origin_of_w() {
    let mount = Mount::new(Vector3::new(30.0, 5.0, -8.0), Vector3::new(0.0, 0.0, 0.4)).unwrap();
    let ship = at_rest(Vector6::new(100.0, 50.0, 0.0, 0.0, 0.0, 0.7));
    let d = deck_state(&ship, &mount, &fixed_reference(&ship, &mount));
    assert!(d.p.norm() < 1e-12 && d.v.norm() < 1e-12 && d.w.norm() < 1e-12);
    assert!((rotation(&d.q) - nalgebra::Matrix3::identity()).norm() < 1e-12);
}

#[test]
fn pitch_roll_and_yaw_of_the_ship_move_the_mount_as_worked_by_hand() {
    let mount = Mount::new(Vector3::new(30.0, 5.0, -8.0), Vector3::zeros()).unwrap();
    let level = at_rest(Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.7));
    let reference = fixed_reference(&level, &mount);
    let t: f64 = 0.05;
    // Bow up by t: the mount 30 m forward and 8 m above the CoG rises by
    // 30 sin t + 8 (cos t - 1) and moves by 30 (cos t - 1) - 8 sin t forward;
    // in the z-up platform axes (y port) bow up is a negative pitch.
    let pitched = at_rest(Vector6::new(0.0, 0.0, 0.0, 0.0, t, 0.7));
    let d = deck_state(&pitched, &mount, &reference);
    let expected = Vector3::new(
        30.0 * (t.cos() - 1.0) - 8.0 * t.sin(),
        0.0,
        30.0 * t.sin() + 8.0 * (t.cos() - 1.0),
    );
    assert!((d.p - expected).norm() < 1e-12, "{:?} vs {expected:?}", d.p);
    assert!(
        (d.rpy - Vector3::new(0.0, -t, 0.0)).norm() < 1e-12,
        "{:?}",
        d.rpy
    );
    // Starboard down by t: the mount 5 m to starboard drops, and moves to
    // port (8 m above the roll axis); roll keeps its sign.
    let rolled = at_rest(Vector6::new(0.0, 0.0, 0.0, t, 0.0, 0.7));
    let d = deck_state(&rolled, &mount, &reference);
    let expected = Vector3::new(
        0.0,
        -(5.0 * (t.cos() - 1.0) + 8.0 * t.sin()),
        -(5.0 * t.sin() - 8.0 * (t.cos() - 1.0)),
    );
    assert!((d.p - expected).norm() < 1e-12, "{:?} vs {expected:?}", d.p);
    assert!(
        (d.rpy - Vector3::new(t, 0.0, 0.0)).norm() < 1e-12,
        "{:?}",
        d.rpy
    );
    // Heading 0.1 rad to starboard of the reference: the base turns
    // clockwise seen from above, a negative yaw in z-up axes.
    let turned = at_rest(Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.8));
    let d = deck_state(&turned, &mount, &reference);
    assert!(
        (d.rpy - Vector3::new(0.0, 0.0, -0.1)).norm() < 1e-12,
        "{:?}",
        d.rpy
    );
    let r = Rotation3::from_axis_angle(&Vector3::z_axis(), -0.1);
    let arm = Vector3::new(30.0, -5.0, 0.0);
    assert!((d.p - (r * arm - arm)).norm() < 1e-12, "{:?}", d.p);
}

/// A slowly drifting, turning reference as a smooth function of time.
fn moving_reference(t: f64) -> Reference {
    let p = |t: f64| Vector3::new(3.0 + 0.02 * t * t, -1.0 + 0.5 * t, 0.3 * (0.01 * t).sin());
    let v = |t: f64| Vector3::new(0.04 * t, 0.5, 0.003 * (0.01 * t).cos());
    let a = |t: f64| Vector3::new(0.04, 0.0, -0.00003 * (0.01 * t).sin());
    Reference {
        position: [p(t), v(t), a(t)],
        heading: [0.2 + 0.01 * t + 0.002 * t * t, 0.01 + 0.004 * t, 0.004],
    }
}

#[test]
fn deck_velocities_and_accelerations_are_the_derivatives_of_its_pose() {
    let spectrum = Jonswap::new(4.0, 9.0, 3.3).unwrap();
    let sea = Sea::irregular(&spectrum, 200, 5).unwrap();
    let ship = ShipMotion::new(
        &sea,
        &RaoTable::generic_vessel(),
        120.0,
        Vector3::zeros(),
        0.2,
        FroudeScale::new(1.0).unwrap(),
    )
    .unwrap();
    let mount = Mount::new(
        Vector3::new(-20.0, 6.0, -10.0),
        Vector3::new(0.02, -0.03, 1.2),
    )
    .unwrap();
    let at = |t: f64| deck_state(&ship.sample(t), &mount, &moving_reference(t));
    let h = 1e-4;
    let mut worst = [0.0f64; 4];
    for n in 0..100 {
        let t = 5.0 + 1.37 * n as f64;
        let (a, d, b) = (at(t - h), at(t), at(t + h));
        let rel = |x: Vector3<f64>, y: Vector3<f64>| (x - y).norm() / y.norm().max(1e-6);
        let v_fd = (b.p - a.p) / (2.0 * h);
        let a_fd = (b.v - a.v) / (2.0 * h);
        let rate_fd = (b.rpy - a.rpy) / (2.0 * h);
        // World-frame angular velocity from R(t+h) R(t-h)^T = exp(2 h S(w)),
        // read from its skew part (acos of the trace loses half the digits).
        let dr = rotation(&b.q) * rotation(&a.q).transpose();
        let s = (dr - dr.transpose()) / 2.0;
        let w_fd = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]) / (2.0 * h);
        worst = [
            worst[0].max(rel(v_fd, d.v)),
            worst[1].max(rel(a_fd, d.a)),
            worst[2].max(rel(w_fd, d.w)),
            worst[3].max(rel(rate_fd, d.rpy_rate)),
        ];
    }
    println!(
        "relative error of base_v {:.1e}, base_a {:.1e}, base_w {:.1e}, base_rpy_rate {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst.iter().all(|e| *e < 1e-6), "{worst:?}");
}

#[test]
fn the_slow_motion_filter_holds_a_still_mount_and_passes_one_wave_in_34() {
    let period = 100.0;
    let mut f = SlowMotion::new(period, Vector3::new(5.0, 6.0, 7.0), 0.3).unwrap();
    let still = Vector3::new(5.0, 6.0, 7.0);
    for _ in 0..1000 {
        f.step(0.1, &still);
    }
    assert!((f.reference(&still).position[0] - still).norm() < 1e-12);
    // A wave of a tenth of the corner period (w = 10 wc):
    // |H| = |1 + 30 j| / |1 + 10 j|^3 = 0.02957.
    let mut f = SlowMotion::new(period, Vector3::zeros(), 0.0).unwrap();
    let w = std::f64::consts::TAU / (period / 10.0);
    let dt = 0.05;
    let mut peak = 0.0f64;
    for k in 0..40_000 {
        let t = k as f64 * dt;
        let u = Vector3::new((w * t).sin(), 0.0, 0.0);
        f.step(dt, &u);
        if t > 1500.0 {
            peak = peak.max(f.reference(&u).position[0].x.abs());
        }
    }
    let gain = (1.0f64 + 900.0).sqrt() / (1.0f64 + 100.0).powf(1.5);
    println!("filter gain at a tenth of its period: {peak:.5} (analytic {gain:.5})");
    assert!((peak / gain - 1.0).abs() < 0.02, "{peak}");
}

/// Type 2: a ship sailing at 1 m/s north-east and turning at 0.5 deg/s is
/// followed with no lasting offset but the half step its held input lags
/// by (a second-order low-pass would lag the speed by 2 v / wc = 32 m for
/// this 100 s period), and the reference's rate is the derivative of its
/// position.
#[test]
fn the_slow_motion_filter_follows_a_steady_voyage_without_offset() {
    let period = 100.0;
    let v = Vector3::new(0.8, 0.6, 0.0);
    let turn = 0.5f64.to_radians();
    let mut f = SlowMotion::new(period, Vector3::zeros(), 0.0).unwrap();
    let dt = 0.1;
    let mut last = None;
    let mut worst_rate = 0.0f64;
    for k in 0..20_000 {
        let t = k as f64 * dt;
        let p = v * t;
        f.observe_heading(angle_wrap(turn * t));
        let r = f.reference(&p);
        if let Some((pos, vel, t0)) = last {
            // Central difference of the position against the mean of the rates.
            let fd: Vector3<f64> = (r.position[0] - pos) / (t - t0);
            let mean: Vector3<f64> = (r.position[1] + vel) * 0.5;
            worst_rate = worst_rate.max((fd - mean).norm());
        }
        last = Some((r.position[0], r.position[1], t));
        f.step(dt, &p);
    }
    let t = 20_000.0 * dt;
    let r = f.reference(&(v * t));
    let offset = (r.position[0] - v * t).norm();
    let speed = (r.position[1] - v).norm();
    let heading = r.heading[0] - turn * t;
    println!("after 2000 s: offset {offset:.2e} m, speed error {speed:.2e} m/s, heading {heading:.2e} rad");
    // What is left is the half step the held input lags by (v dt / 2).
    assert!((offset / (0.5 * dt) - 1.0).abs() < 0.01, "{offset}");
    assert!((heading.abs() / (0.5 * turn * dt) - 1.0).abs() < 0.01 && speed < 1e-4);
    assert!(worst_rate < 1e-4, "{worst_rate}");
}

/// Started at rest, the filter lags a ship under way by up to about u / wc
/// before it catches up; set moving at the ship's rates from the start, it
/// keeps within the half held step the input lags by (v dt / 2, with the
/// filter's overshoot as that lag builds up: measured 1.25 times), throughout.
#[test]
fn a_filter_started_at_the_ships_rates_follows_a_voyage_from_the_start() {
    let period = 100.0;
    let v = Vector3::new(0.4, 0.3, 0.0);
    let turn = 0.5f64.to_radians();
    let dt = 0.01;
    let worst = |moving: bool| {
        let mut f = SlowMotion::new(period, Vector3::zeros(), 0.0).unwrap();
        if moving {
            f.set_rates(&v, turn);
        }
        let mut worst = (0.0f64, 0.0f64);
        for k in 0..30_000 {
            let t = k as f64 * dt;
            let p = v * t;
            f.observe_heading(angle_wrap(turn * t));
            let r = f.reference(&p);
            worst.0 = worst.0.max((r.position[0] - p).norm());
            worst.1 = worst.1.max(angle_wrap(r.heading[0] - turn * t).abs());
            f.step(dt, &p);
        }
        worst
    };
    let (at_rest, moving) = (worst(false), worst(true));
    println!("largest lag over 300 s: {at_rest:?} started at rest, {moving:?} started moving");
    // 0.5 m/s and wc = 2 pi / 100 s: u / wc = 8 m.
    assert!(at_rest.0 > 1.0, "{at_rest:?}");
    assert!(moving.0 < 1.5 * 0.5 * v.norm() * dt, "{moving:?}");
    assert!(moving.1 < 1.5 * 0.5 * turn * dt, "{moving:?}");
    let mut held = SlowMotion::new(0.0, Vector3::zeros(), 0.0).unwrap();
    held.set_rates(&v, turn);
    assert_eq!(
        held.reference(&Vector3::zeros()).position[1],
        Vector3::zeros()
    );
}

fn angle_wrap(a: f64) -> f64 {
    seakeeping::mount::angle_difference(a, 0.0)
}

#[test]
fn headings_are_unwrapped_through_plus_minus_pi() {
    let mut f = SlowMotion::new(50.0, Vector3::zeros(), 3.1).unwrap();
    f.observe_heading(-3.1);
    assert!((f.heading() - (2.0 * std::f64::consts::PI - 3.1)).abs() < 1e-12);
    let (z, heading) = f.memory();
    let g = SlowMotion::new(50.0, Vector3::zeros(), 0.0)
        .unwrap()
        .with_memory(z, heading)
        .unwrap();
    assert_eq!(f, g);
    let fresh = SlowMotion::new(50.0, Vector3::zeros(), 0.0).unwrap();
    assert!(fresh.with_memory(z, f64::INFINITY).is_err());
    let mut broken = z;
    broken[2][1] = f64::NAN;
    assert!(fresh.with_memory(broken, heading).is_err());
    assert!(SlowMotion::new(-1.0, Vector3::zeros(), 0.0).is_err());
    assert!(SlowMotion::new(1e-300, Vector3::zeros(), 0.0).is_err());
    assert!(Mount::new(Vector3::new(1e4, 0.0, 0.0), Vector3::zeros()).is_err());
}

/// The platform's weight on a level deck, mount 20 m forward of and 8 m
/// above the CoG: the hull feels m g downwards (body z down) and a bow-down
/// (negative) pitch moment of 20 m g, worked by hand.
#[test]
fn the_platforms_weight_loads_the_hull_as_worked_by_hand() {
    let mount = Mount::new(Vector3::new(20.0, 0.0, -8.0), Vector3::zeros()).unwrap();
    let ship = at_rest(Vector6::new(10.0, -4.0, 0.0, 0.0, 0.0, 0.9));
    let reference = fixed_reference(&ship, &mount);
    let weight = 1000.0 * 9.81;
    let (f, m) = seakeeping::mount::load_at_cog(
        &ship,
        &mount,
        &reference,
        &Vector3::new(0.0, 0.0, -weight),
        &Vector3::zeros(),
    );
    assert!((f - Vector3::new(0.0, 0.0, weight)).norm() < 1e-9, "{f:?}");
    assert!(
        (m - Vector3::new(0.0, -20.0 * weight, 0.0)).norm() < 1e-6,
        "{m:?}"
    );
}

/// Power balance: the legs' wrench on the deck does work at the rate
/// `f_W . v_W + tau_W . w_W` (mount velocity and deck angular velocity in
/// W, here inertial: a reference at rest); the load at the CoG does the
/// same work on the hull, `f_b . nu_1 + m_b . nu_2`, for any ship motion,
/// mount and wrench.
#[test]
fn the_load_at_the_cog_does_the_work_the_legs_do_on_the_deck() {
    let mount = Mount::new(
        Vector3::new(-12.0, 3.5, -6.0),
        Vector3::new(0.02, -0.03, 0.6),
    )
    .unwrap();
    for k in 0..20 {
        let x = k as f64;
        let ship = ShipState {
            eta: Vector6::new(3.0, -2.0, 0.4, 0.05 * x.sin(), 0.04 * x.cos(), 0.3 * x),
            nu: Vector6::new(1.5, -0.3 * x.cos(), 0.2, 0.03, -0.02 * x.sin(), 0.01),
            nu_dot: Vector6::zeros(),
            elevation: 0.0,
        };
        let reference = Reference {
            position: [
                Vector3::new(5.0, 1.0, -8.0),
                Vector3::zeros(),
                Vector3::zeros(),
            ],
            heading: [0.2, 0.0, 0.0],
        };
        let deck = deck_state(&ship, &mount, &reference);
        let force_w = Vector3::new(100.0 * x.cos(), -50.0, 2e4 + 10.0 * x);
        let torque_w = Vector3::new(300.0, 40.0 * x.sin(), -70.0);
        let (f, m) = seakeeping::mount::load_at_cog(&ship, &mount, &reference, &force_w, &torque_w);
        let on_deck = force_w.dot(&deck.v) + torque_w.dot(&deck.w);
        let nu1 = Vector3::new(ship.nu[0], ship.nu[1], ship.nu[2]);
        let nu2 = Vector3::new(ship.nu[3], ship.nu[4], ship.nu[5]);
        let on_hull = f.dot(&nu1) + m.dot(&nu2);
        assert!(
            (on_deck - on_hull).abs() < 1e-9 * on_deck.abs().max(1.0),
            "{on_deck} vs {on_hull}"
        );
    }
}
