//! The controller never commands a leg force beyond its force limit: on
//! the plant away from its design point (leg friction 10 and 150 N s/m, a
//! 4 kg payload) and on deck motions two and four times (5.4), which the
//! stroke cannot compensate, every commanded force stays within 500 N and
//! every recorded value stays finite (the integral and resonant states hold
//! while the limit acts; the robust design holds them all, see
//! tests/envelope.rs).

mod common;

use common::deck_times;
use stewart::master::cosim::run_direct;
use stewart::master::scenario::Scenario;

fn check(text: &str) {
    let sc = Scenario::parse(text).unwrap();
    let rec = run_direct(&sc).unwrap();
    let mut peak = 0.0f64;
    for k in 1..=6 {
        let f = rec.column(&format!("leg_force[{k}]")).unwrap();
        peak = f.iter().fold(peak, |m, x| m.max(x.abs()));
    }
    assert!(peak <= 500.0, "{text}: a commanded leg force of {peak} N");
    assert!(
        rec.rows.iter().all(|r| r.iter().all(|x| x.is_finite())),
        "{text}: a recorded value is not finite"
    );
}

#[test]
fn commanded_leg_forces_stay_within_the_limit_away_from_the_design_point() {
    for plant in [
        "[plant]\nleg_friction = 10.0\n",
        "[plant]\nleg_friction = 150.0\n",
        "[plant]\npayload_m = 4.0\n\"payload_r[1]\" = 0.02\n\"payload_r[3]\" = 0.03\n",
    ] {
        check(&format!("stop_time = 20.0\n[deck]\npreset = 1\n{plant}"));
    }
}

#[test]
fn commanded_leg_forces_stay_within_the_limit_on_two_and_four_times_the_deck_motion() {
    for k in [2.0, 4.0] {
        check(&format!("stop_time = 20.0\n{}", deck_times(k)));
    }
}

/// Largest distance any leg went beyond its stroke [0.14, 0.27] m, and the
/// largest |position error| (m) and |attitude error| (eps).
fn excursions(text: &str) -> (f64, f64, f64) {
    let sc = Scenario::parse(text).unwrap();
    let rec = run_direct(&sc).unwrap();
    let mut beyond = 0.0f64;
    for k in 1..=6 {
        for l in rec.column(&format!("leg_length[{k}]")).unwrap() {
            beyond = beyond.max(0.14 - l).max(l - 0.27);
        }
    }
    let largest = |base: &str| {
        (1..=3)
            .flat_map(|k| rec.column(&format!("{base}[{k}]")).unwrap())
            .fold(0.0f64, |m, x| m.max(x.abs()))
    };
    (beyond, largest("position_error"), largest("attitude_error"))
}

/// Stroke awareness: on two and four times (5.4), 60 s, the reference
/// governor keeps the legs off their end stops but for brushes within a
/// millimetre (without it, at twice (5.4), legs went 10 mm beyond and the
/// platform was thrown 150 mm and 64 deg). The errors, from the user's
/// reference, are what the stroke could not compensate: bounded.
#[test]
fn the_reference_governor_keeps_the_legs_off_their_end_stops() {
    for (k, error_bound) in [(2.0, 0.1), (4.0, 0.2)] {
        let (beyond, position, attitude) =
            excursions(&format!("stop_time = 60.0\n{}", deck_times(k)));
        println!("{k} x (5.4), 60 s: legs at most {:.2} mm beyond the stroke, errors up to {:.1} mm and {:.3} (eps)", beyond.max(0.0) * 1e3, position * 1e3, attitude);
        assert!(beyond < 1e-3, "{k}: {beyond} m beyond the stroke");
        assert!(
            position < error_bound && attitude < 0.5,
            "{k}: {position} m, {attitude}"
        );
    }
}
