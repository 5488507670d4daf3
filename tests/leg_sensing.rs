//! The controller measuring the top platform by its legs' encoders
//! (`measurement` = 1: forward kinematics on the deck's pose) instead of
//! the plant's true pose: with ideal encoders the loop is the full-state
//! loop; with the shipped encoders the estimate errs by about their
//! resolution and the loop holds its stance within a few of them.

use stewart::analysis::metrics::rms;
use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Scenario, Value};

fn scenario(stop_time: f64, settings: &[(&str, Value)]) -> Scenario {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/5_3_1_proposed.toml");
    let mut sc = Scenario::load(&path).unwrap();
    sc.stop_time = stop_time;
    for (k, v) in settings {
        sc.controller.push((k.to_string(), v.clone()));
    }
    sc
}

/// Rows of `a` minus rows of `b`.
fn difference(a: &[[f64; 3]], b: &[[f64; 3]]) -> Vec<[f64; 3]> {
    a.iter()
        .zip(b)
        .map(|(x, y)| std::array::from_fn(|k| x[k] - y[k]))
        .collect()
}

fn largest(rows: &[[f64; 3]]) -> f64 {
    rows.iter().flatten().fold(0.0, |m, x| m.max(x.abs()))
}

/// The true residual: the plant's position off the reference (m).
fn residual(rec: &Recording) -> Vec<[f64; 3]> {
    let p = rec.array::<3>("p").unwrap();
    p.iter().map(|x| [x[0], x[1], x[2] - 0.18]).collect()
}

#[test]
fn ideal_encoders_give_the_loop_of_full_state_measurement() {
    let full = run_direct(&scenario(5.0, &[])).unwrap();
    let ideal = [
        ("measurement", Value::Integer(1)),
        ("encoder_resolution", Value::Real(0.0)),
        ("encoder_rate_noise", Value::Real(0.0)),
    ];
    let legs = run_direct(&scenario(5.0, &ideal)).unwrap();
    let gap = largest(&difference(&residual(&legs), &residual(&full)));
    let attitude = largest(&difference(
        &legs.array::<3>("rpy").unwrap(),
        &full.array::<3>("rpy").unwrap(),
    ));
    println!("ideal encoders against full state: {gap:.3e} m, {attitude:.3e} rad");
    assert!(
        gap < 1e-10 && attitude < 1e-9,
        "{gap:e} m, {attitude:e} rad"
    );
    // The estimate is the plant's pose.
    let estimate = difference(
        &legs.array::<3>("p_est").unwrap(),
        &legs.array::<3>("p").unwrap(),
    );
    assert!(largest(&estimate) < 1e-10, "{:e}", largest(&estimate));
}

#[test]
fn the_shipped_encoders_estimate_the_pose_to_their_resolution() {
    let rec = run_direct(&scenario(10.0, &[("measurement", Value::Integer(1))])).unwrap();
    let half = rec.rows.len() / 2;
    let error = difference(
        &rec.array::<3>("p_est").unwrap(),
        &rec.array::<3>("p").unwrap(),
    );
    let estimate_rms = rms(&error[half..]);
    let residual_rms = rms(&residual(&rec)[half..]);
    let full = run_direct(&scenario(10.0, &[])).unwrap();
    let full_rms = rms(&residual(&full)[half..]);
    println!("1 um encoders: estimate {estimate_rms:.3e} m RMS, residual {residual_rms:.3e} m RMS; full-state measurement {full_rms:.3e} m RMS");
    // The encoders' error is what is left: the full-state loop leaves less.
    assert!(full_rms < residual_rms, "{full_rms:e}");
    // Counts of 1 um round each length by up to 0.5 um (RMS 0.29 um); the
    // pose's error is a few tenths to a few um depending on the stance's
    // conditioning.
    assert!(
        estimate_rms > 5e-8 && estimate_rms < 5e-6,
        "{estimate_rms:e}"
    );
    assert!(residual_rms < 2e-5, "{residual_rms:e}");
    assert!(rec.rows.iter().flatten().all(|x| x.is_finite()));
}

fn still_deck(sc: &mut Scenario) {
    sc.deck = vec![("preset".into(), Value::Integer(0))];
    for name in ["amplitude_p", "amplitude_rpy"] {
        for k in 1..=3 {
            sc.deck.push((format!("{name}[{k}]"), Value::Real(0.0)));
        }
    }
}

fn column_rms(x: &[f64]) -> f64 {
    (x.iter().map(|y| y * y).sum::<f64>() / x.len() as f64).sqrt()
}

/// The motion reference unit's coloured heave error, measured from the
/// FMUs' outputs on a still deck with ideal encoders: the top's estimated
/// height errs by it, with its RMS (120 s over a 1 s correlation time, so
/// the RMS of one run is good to about 7 %).
#[test]
fn the_units_heave_error_reaches_the_estimate_with_its_rms() {
    let mut sc = scenario(
        120.0,
        &[
            ("measurement", Value::Integer(1)),
            ("encoder_resolution", Value::Real(0.0)),
            ("encoder_rate_noise", Value::Real(0.0)),
            ("mru_position_noise[3]", Value::Real(0.002)),
            ("mru_error_time", Value::Real(1.0)),
        ],
    );
    still_deck(&mut sc);
    sc.record_every = 10;
    let rec = run_direct(&sc).unwrap();
    let est = rec.column("p_est[3]").unwrap();
    let truth = rec.column("p[3]").unwrap();
    let error: Vec<f64> = est.iter().zip(&truth).map(|(a, b)| a - b).collect();
    let measured = column_rms(&error);
    println!("heave error: {measured:.4e} m RMS against 2e-3");
    assert!((measured / 0.002 - 1.0).abs() < 0.2, "{measured:e}");
    // The x estimate carries none of it.
    let x: Vec<f64> = rec
        .column("p_est[1]")
        .unwrap()
        .iter()
        .zip(rec.column("p[1]").unwrap())
        .map(|(a, b)| a - b)
        .collect();
    assert!(column_rms(&x) < 1e-9, "{:e}", column_rms(&x));
}

/// A heave gain error of 5 % on the (5.4) deck, nothing else: the
/// estimate's height errs by 5 % of the deck's heave.
#[test]
fn the_units_heave_gain_error_scales_the_deck_heave_in_the_estimate() {
    let sc = scenario(
        5.0,
        &[
            ("measurement", Value::Integer(1)),
            ("encoder_resolution", Value::Real(0.0)),
            ("encoder_rate_noise", Value::Real(0.0)),
            ("mru_position_gain_error[3]", Value::Real(0.05)),
        ],
    );
    let rec = run_direct(&sc).unwrap();
    let deck = rec.column("base_p[3]").unwrap();
    let est = rec.column("p_est[3]").unwrap();
    let truth = rec.column("p[3]").unwrap();
    let worst = deck
        .iter()
        .zip(est.iter().zip(&truth))
        .map(|(d, (e, t))| (e - t - 0.05 * d).abs())
        .fold(0.0, f64::max);
    println!(
        "gain error: the estimate's height off 5 % of the deck's heave by {worst:.3e} m at most"
    );
    assert!(worst < 1e-12 + 1e-6 * deck.iter().fold(0.0f64, |m, d| m.max(d.abs())));
}
