//! The reference governor gives way by priority: on (5.4)'s deck motion at
//! twice and four times its amplitudes (every phase 0), beyond what the
//! stroke compensates, yaw gives way first, then surge and sway, and
//! heave, roll and pitch only when those are gone; no leg reaches an end
//! stop; and heave, roll and pitch keep more of their compensation than
//! when the whole reference gives way by one share (at four times, heave
//! about as much: the stroke goes to the tilt).

mod common;

use common::deck_times;
use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Exchange, Scenario};

const STROKE: (f64, f64) = (0.14, 0.27);

/// 20 s of the default controller on (5.4) times `factor` under
/// `exchange`, the governor's ranks `ranks` (surge, sway, heave, roll,
/// pitch, yaw) when given.
fn run(factor: f64, ranks: Option<[i32; 6]>, exchange: Exchange) -> Recording {
    let mut controller = String::from("[controller]\nmode = 0\n");
    if let Some(r) = ranks {
        for (dof, rank) in ["surge", "sway", "heave", "roll", "pitch", "yaw"]
            .iter()
            .zip(r)
        {
            controller += &format!("give_way_{dof} = {rank}\n");
        }
    }
    let text = format!(
        "name = \"give way\"\nstop_time = 20.0\nrecord_interval = 0.01\n{}{controller}",
        deck_times(factor)
    );
    let sc = Scenario {
        exchange,
        ..Scenario::parse(&text).unwrap()
    };
    run_direct(&sc).unwrap()
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// RMS over the run's second half of each residual: position error x, y,
/// z (m) and attitude error about x, y, z (the error quaternion's vector
/// part, rad / 2).
fn residuals(rec: &Recording) -> [f64; 6] {
    let t = rec.column("time").unwrap();
    let half = t.last().unwrap() / 2.0;
    let late = |name: &str| -> Vec<f64> {
        let x = rec.column(name).unwrap();
        x.iter()
            .zip(&t)
            .filter(|(_, t)| **t >= half)
            .map(|(x, _)| *x)
            .collect()
    };
    std::array::from_fn(|k| {
        let name = if k < 3 {
            format!("position_error[{}]", k + 1)
        } else {
            format!("attitude_error[{}]", k - 2)
        };
        rms(&late(&name))
    })
}

fn shares(rec: &Recording) -> Vec<[f64; 6]> {
    rec.array::<6>("dof_share").unwrap()
}

#[test]
fn yaw_then_surge_and_sway_give_way_before_heave_roll_and_pitch() {
    for factor in [2.0, 4.0] {
        let rec = run(factor, None, Exchange::Ordered);
        let s = shares(&rec);
        let vertical_gave = s.iter().filter(|r| r[2] < 1.0).count();
        assert!(vertical_gave > 0, "{factor} x (5.4) is beyond the stroke");
        for r in &s {
            // Each rank gives way together.
            assert_eq!(r[0], r[1], "surge and sway: {r:?}");
            assert!(r[2] == r[3] && r[3] == r[4], "heave, roll, pitch: {r:?}");
        }
        let first = s.iter().filter(|r| r[5] < 1.0).count();
        assert!(first >= vertical_gave, "yaw gives way at least as often");
        // Rank by rank: while heave, roll and pitch give way, surge, sway
        // and yaw hold nothing (the governor's targets are so, and the
        // ranks recover in the reverse order).
        let out_of_order = s
            .iter()
            .filter(|r| r[2] < 1.0 && (r[0] > 0.0 || r[5] > 0.0))
            .count();
        assert_eq!(
            out_of_order, 0,
            "{factor} x: heave, roll and pitch gave way while surge, sway or yaw held some"
        );
    }
}

#[test]
fn no_leg_reaches_an_end_stop_and_heave_roll_pitch_keep_more_than_one_share_gives() {
    for factor in [2.0, 4.0] {
        for exchange in [Exchange::Ordered, Exchange::Jacobi] {
            let rec = run(factor, None, exchange);
            let legs: Vec<[f64; 6]> = rec.array("leg_length").unwrap();
            let (lo, hi) = legs
                .iter()
                .flatten()
                .fold((f64::INFINITY, 0.0f64), |(lo, hi), l| {
                    (lo.min(*l), hi.max(*l))
                });
            println!("{factor} x (5.4), {exchange:?}: legs within [{lo:.4}, {hi:.4}] m");
            assert!(
                lo > STROKE.0 && hi < STROKE.1,
                "{factor} x, {exchange:?}: a leg reached an end stop: [{lo}, {hi}]"
            );
        }
        let by_priority = residuals(&run(factor, None, Exchange::Ordered));
        let by_one_share = residuals(&run(factor, Some([1; 6]), Exchange::Ordered));
        println!("{factor} x: residual RMS by priority {by_priority:.4?}, by one share {by_one_share:.4?}");
        // At twice (5.4) each of the three keeps more. At four times the
        // deck pitches 48 deg, far past what the stroke tilts, and heave,
        // roll and pitch give way half the time either way: roll and pitch
        // still keep more, heave as much within a tenth.
        for (k, dof) in [(2, "heave"), (3, "roll"), (4, "pitch")] {
            let allowed = if factor > 2.0 && dof == "heave" {
                1.1
            } else {
                1.0
            };
            assert!(
                by_priority[k] < allowed * by_one_share[k],
                "{factor} x: {dof} by priority {} against {} by one share",
                by_priority[k],
                by_one_share[k]
            );
        }
    }
}
