//! The disturbance observer on the plant as the FMUs run it, under
//! ordered and Jacobi exchange. The envelope's actuator lag is 5 ms here:
//! on the default 20 ms no bandwidth above 3.5 rad/s is certified (docs/controller.md,
//! The disturbance observer), on 5 ms up to 52 rad/s is.

use stewart::analysis::transmissibility::{Points, DOFS, DOF_NAMES};
use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Exchange, Scenario};

/// The observer's settings: a bandwidth certified on a 5 ms envelope.
const OBSERVER: &str = "envelope_lag = 0.005\nobserver_bandwidth = 50.0";

fn still_deck() -> String {
    let mut deck = String::from("[deck]\npreset = 0\n");
    for name in DOFS {
        deck += &format!("\"{name}\" = 0.0\n");
    }
    deck
}

fn run(controller: &str, plant: &str, exchange: Exchange) -> Recording {
    let text = format!(
        "name = \"observer\"\nstop_time = 3.0\nrecord_interval = 0.01\n{}[plant]\n{plant}\n[controller]\nmode = 0\n{controller}\n",
        still_deck()
    );
    let mut sc = Scenario::parse(&text).unwrap();
    sc.exchange = exchange;
    run_direct(&sc).unwrap()
}

/// A known answer: a payload's weight, off the centre, on a still deck.
/// The force and torque the design model does not explain are the
/// payload's weight and its moment about O_T, `(0, r_x m_p g, 0)`; the
/// estimate settles on them, and without an observer its outputs are 0.
#[test]
fn the_estimate_of_a_payload_is_its_weight_and_moment() {
    let (m_p, r_x, g) = (0.5, 0.02, 9.85);
    let plant = format!("payload_m = {m_p}\n\"payload_r[1]\" = {r_x}");
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        let rec = run(OBSERVER, &plant, exchange);
        let force: Vec<[f64; 3]> = rec.array("disturbance_force").unwrap();
        let torque: Vec<[f64; 3]> = rec.array("disturbance_torque").unwrap();
        let (f, tq) = (force.last().unwrap(), torque.last().unwrap());
        let weight = -m_p * g;
        let moment = r_x * m_p * g;
        println!(
            "{exchange:?}: force {f:?} N (weight {weight}), torque {tq:?} N m (moment {moment})"
        );
        assert!((f[2] - weight).abs() < 1e-3 * weight.abs(), "{f:?}");
        assert!((tq[1] - moment).abs() < 1e-3 * moment, "{tq:?}");
        assert!(f[0].abs().max(f[1].abs()) < 1e-3 * weight.abs(), "{f:?}");
        assert!(tq[0].abs().max(tq[2].abs()) < 1e-3 * moment, "{tq:?}");
        let off = run("", &plant, exchange);
        let force: Vec<[f64; 3]> = off.array("disturbance_force").unwrap();
        assert!(force.iter().flatten().all(|x| *x == 0.0));
    }
}

/// What the feedforward misses, rejected: with the friction estimate off
/// and the plant's friction half the feedforward's (it cancels twice the
/// deck's friction), the observer raises the attenuation for every DOF at
/// every frequency up to 1 Hz at least 5 times, under both exchanges, and
/// makes nothing worse at 5 Hz; with the friction estimate on as well, the
/// attenuation is at least 1000x up to 1 Hz and 20x at 5 Hz (the default
/// without the observer: 881x and 676x at worst up to 1 Hz under Jacobi).
#[test]
fn the_observer_rejects_what_the_feedforward_misses() {
    let wrong = "friction_estimation = 0";
    let mut points = Points::default();
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        for (dof, name) in DOF_NAMES.iter().enumerate() {
            for f in [0.05, 0.5, 1.0, 5.0] {
                let settings = |controller: &str| {
                    format!("[controller]\nmode = 0\n{controller}\n[plant]\nleg_friction = 25.0")
                };
                let mut at = |controller: &str| {
                    points
                        .point(dof, f, &settings(controller), exchange)
                        .unwrap()
                        .attenuation()
                };
                let without = at(&format!("{wrong}\nenvelope_lag = 0.005"));
                let with = at(&format!("{wrong}\n{OBSERVER}"));
                let default = at(OBSERVER);
                println!(
                    "{exchange:?} {name} {f} Hz: fixed feedforward {:.3e} / {:.3e}, with the observer {:.3e} / {:.3e}; estimate and observer {:.3e} / {:.3e}",
                    without.0, without.1, with.0, with.1, default.0, default.1
                );
                let what = format!("{exchange:?}, {name} at {f} Hz");
                // Measured: at least 8.2x up to 1 Hz, 1.2x at 5 Hz.
                let gain = if f <= 1.0 { 5.0 } else { 1.0 };
                let better = |a: f64, b: f64| a.is_nan() || b >= gain * a;
                assert!(
                    better(without.0, with.0) && better(without.1, with.1),
                    "{what}: {without:?} -> {with:?}"
                );
                // Measured: at least 5530x up to 1 Hz, 82x at 5 Hz.
                let floor = if f <= 1.0 { 1000.0 } else { 20.0 };
                let holds = |a: f64| a.is_nan() || a >= floor;
                assert!(holds(default.0) && holds(default.1), "{what}: {default:?}");
            }
        }
    }
}
