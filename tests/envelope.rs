//! What the robust design must hold: the default (robust) controller at every corner of
//! its envelope (leg friction 10 and 150 N s/m, no payload and 4 kg at the
//! offsets of 5.3.2, actuator lag 0 and 20 ms) and on two and four times
//! (5.4), 60 s each under ordered and Jacobi exchange: every commanded leg
//! force within the force limit, every value finite, the errors bounded
//! and not growing, and at the corners within the robustness map's limit.

mod common;

use common::deck_times;
use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Exchange, Scenario};

const FORCE_LIMIT: f64 = 500.0;

/// What a run must keep, and what it showed.
struct Figures {
    peak_force: f64,
    /// RMS of |position error| (m) and |attitude error| (eps), 30-60 s.
    rms: (f64, f64),
    /// Largest |position error| (m) over 20-40 s and over 40-60 s.
    position_max: (f64, f64),
    attitude_max: (f64, f64),
}

fn figures(rec: &Recording) -> Figures {
    assert!(
        rec.rows.iter().all(|r| r.iter().all(|x| x.is_finite())),
        "a recorded value is not finite"
    );
    let mut peak_force = 0.0f64;
    for k in 1..=6 {
        let f = rec.column(&format!("leg_force[{k}]")).unwrap();
        peak_force = f.iter().fold(peak_force, |m, x| m.max(x.abs()));
    }
    let t = rec.column("time").unwrap();
    let norms = |base: &str| -> Vec<f64> {
        let rows: Vec<[f64; 3]> = rec.array(base).unwrap();
        rows.iter()
            .map(|r| (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt())
            .collect()
    };
    let (p, a) = (norms("position_error"), norms("attitude_error"));
    let over = |x: &[f64], lo: f64, hi: f64| {
        x.iter()
            .zip(&t)
            .filter(|(_, t)| **t >= lo && **t <= hi)
            .fold(0.0f64, |m, (x, _)| m.max(*x))
    };
    let rms = |x: &[f64]| {
        let tail: Vec<f64> = x
            .iter()
            .zip(&t)
            .filter(|(_, t)| **t >= 30.0)
            .map(|(x, _)| *x)
            .collect();
        (tail.iter().map(|x| x * x).sum::<f64>() / tail.len() as f64).sqrt()
    };
    Figures {
        peak_force,
        rms: (rms(&p), rms(&a)),
        position_max: (over(&p, 20.0, 40.0), over(&p, 40.0, 60.0)),
        attitude_max: (over(&a, 20.0, 40.0), over(&a, 40.0, 60.0)),
    }
}

fn run(text: &str, exchange: Exchange) -> Figures {
    let sc = Scenario {
        exchange,
        ..Scenario::parse(text).unwrap()
    };
    figures(&run_direct(&sc).unwrap())
}

/// Not growing: the last 20 s peak no higher than the 20 s before it (a
/// periodic steady state repeats its peak; a slow divergence would not).
fn assert_not_growing(what: &str, (before, after): (f64, f64), floor: f64) {
    assert!(
        after <= before * 1.05 + floor,
        "{what}: peak {after:e} over 40-60 s against {before:e} over 20-40 s"
    );
}

#[test]
fn every_corner_of_the_envelope_holds_for_60_s_under_both_exchanges() {
    corners_hold(0.02, "");
}

/// The disturbance observer at a bandwidth its envelope certifies (an
/// actuator lag up to 5 ms: up to 52 rad/s) at every corner of that
/// envelope and on two and four times (5.4): the same bounds.
#[test]
fn with_the_observer_every_corner_of_its_envelope_holds() {
    let observer = "[controller]\nenvelope_lag = 0.005\nobserver_bandwidth = 50.0\n";
    corners_hold(0.005, observer);
    amplitudes_hold(observer);
}

/// The corners of friction, payload and lag (up to `longest_lag`) with the
/// controller's settings `controller`.
fn corners_hold(longest_lag: f64, controller: &str) {
    for friction in [10.0, 150.0] {
        for payload in [0.0, 4.0] {
            for lag in [0.0, longest_lag] {
                let text = format!(
                    "stop_time = 60.0\n[deck]\npreset = 1\n[plant]\nleg_friction = {friction}\nactuator_lag = {lag}\npayload_m = {payload}\n\"payload_r[1]\" = 0.02\n\"payload_r[3]\" = 0.03\n\"payload_I[1]\" = 2e-4\n\"payload_I[2]\" = 2e-4\n\"payload_I[3]\" = 3e-4\n{controller}"
                );
                for exchange in [Exchange::Ordered, Exchange::Jacobi] {
                    let f = run(&text, exchange);
                    let what = format!(
                        "friction {friction}, payload {payload} kg, lag {lag} s, {exchange:?}, {controller:?}"
                    );
                    println!(
                        "{what}: RMS {:.3e} m, {:.3e} (eps); peak force {:.1} N",
                        f.rms.0, f.rms.1, f.peak_force
                    );
                    assert!(f.peak_force <= FORCE_LIMIT, "{what}: {} N", f.peak_force);
                    // The robustness map's limit: 1 mm and 1 deg (eps 0.0087).
                    assert!(f.rms.0 < 1e-3 && f.rms.1 < 0.0087, "{what}");
                    assert_not_growing(&what, f.position_max, 1e-6);
                    assert_not_growing(&what, f.attitude_max, 1e-5);
                }
            }
        }
    }
}

#[test]
fn two_and_four_times_the_deck_motion_hold_for_60_s_under_both_exchanges() {
    amplitudes_hold("");
}

/// (5.4) times two and four, 60 s under both exchanges, with the
/// controller's settings `controller`: forces within the limit, peaks not
/// growing. The reference gives way by one share here: a degree of freedom given up
/// entirely rides with the deck, and (5.4)'s sway, of a 100 s period, then
/// makes the error's peak differ from one 20 s window to the next however
/// stable the loop (`tests/give_way.rs` runs the priority).
fn amplitudes_hold(controller: &str) {
    let table = if controller.is_empty() {
        "[controller]\n"
    } else {
        controller
    };
    let one_share: String = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        .iter()
        .map(|dof| format!("give_way_{dof} = 1\n"))
        .collect();
    for k in [2.0, 4.0] {
        let text = format!("stop_time = 60.0\n{}{table}{one_share}", deck_times(k));
        for exchange in [Exchange::Ordered, Exchange::Jacobi] {
            let f = run(&text, exchange);
            let what = format!("{k} x (5.4), {exchange:?}, {controller:?}");
            println!(
                "{what}: RMS {:.3} mm, {:.3e} (eps); peaks {:.1} / {:.1} mm; peak force {:.1} N",
                f.rms.0 * 1e3,
                f.rms.1,
                f.position_max.0 * 1e3,
                f.position_max.1 * 1e3,
                f.peak_force
            );
            assert!(f.peak_force <= FORCE_LIMIT, "{what}: {} N", f.peak_force);
            assert_not_growing(&what, f.position_max, 1e-4);
            assert_not_growing(&what, f.attitude_max, 1e-3);
        }
    }
}
