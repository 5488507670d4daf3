//! Recovery after a burst: when the deck's motion falls back within
//! what the stroke compensates, the platform recovers without a large
//! overshoot. BaseMotion's burst: (5.4) grows to 4 times its amplitude
//! from 10 s (2 s ramp), holds to 30 s and falls back by 32 s; 70 s under
//! ordered and Jacobi exchange, the default controller.

use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Exchange, Scenario};

const FORCE_LIMIT: f64 = 500.0;
const STROKE: (f64, f64) = (0.14, 0.27);

fn run(burst: bool, exchange: Exchange) -> Recording {
    let deck = if burst {
        "[deck]\npreset = 1\nburst_factor = 4.0\nburst_start = 10.0\nburst_end = 30.0\nburst_ramp = 2.0\n"
    } else {
        "[deck]\npreset = 1\n"
    };
    let text = format!(
        "name = \"recovery\"\nstop_time = 70.0\nrecord_interval = 0.01\n{deck}[controller]\nmode = 0\n"
    );
    let mut sc = Scenario::parse(&text).unwrap();
    sc.exchange = exchange;
    run_direct(&sc).unwrap()
}

/// |x| of a recorded 3-vector per row.
fn norms(rec: &Recording, base: &str) -> Vec<f64> {
    let rows: Vec<[f64; 3]> = rec.array(base).unwrap();
    rows.iter()
        .map(|r| (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt())
        .collect()
}

/// The values of `x` at times within `[lo, hi]`.
fn window(rec: &Recording, x: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let t = rec.column("time").unwrap();
    x.iter()
        .zip(&t)
        .filter(|(_, t)| **t >= lo && **t <= hi)
        .map(|(x, _)| *x)
        .collect()
}

fn max(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn after_a_burst_the_platform_recovers_without_overshoot() {
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        let (calm, burst) = (run(false, exchange), run(true, exchange));
        assert!(burst.rows.iter().all(|r| r.iter().all(|x| x.is_finite())));
        let share = burst.column("reference_share").unwrap();
        let e = norms(&burst, "position_error");
        let e_calm = norms(&calm, "position_error");
        let a = norms(&burst, "attitude_error");
        let lowest_share = window(&burst, &share, 12.0, 30.0)
            .iter()
            .fold(1.0f64, |m, s| m.min(*s));
        let recovered_at = burst
            .column("time")
            .unwrap()
            .iter()
            .zip(&share)
            .filter(|(t, s)| **t >= 30.0 && **s < 1.0)
            .map(|(t, _)| *t)
            .fold(30.0f64, f64::max);
        let mut peak_force = 0.0f64;
        let (mut shortest, mut longest) = (f64::INFINITY, 0.0f64);
        for k in 1..=6 {
            let f = burst.column(&format!("leg_force[{k}]")).unwrap();
            peak_force = peak_force.max(max(&f));
            let l = burst.column(&format!("leg_length[{k}]")).unwrap();
            shortest = l.iter().fold(shortest, |m, x| m.min(*x));
            longest = l.iter().fold(longest, |m, x| m.max(*x));
        }
        let during = max(&window(&burst, &e, 12.0, 30.0));
        let falling = max(&window(&burst, &e, 30.0, 32.0));
        let after = max(&window(&burst, &e, 32.0, 70.0));
        let settled = max(&window(&burst, &e, recovered_at + 2.0, 70.0));
        let tail = rms(&window(&burst, &e, 55.0, 70.0));
        let tail_calm = rms(&window(&calm, &e_calm, 55.0, 70.0));
        let tail_att = rms(&window(&burst, &a, 55.0, 70.0));
        println!(
            "{exchange:?}: share down to {lowest_share:.3}, back to 1 at {recovered_at:.2} s; |e_p| peaks {:.3} mm during, {:.3} mm falling back, {:.3} mm after, {:.2e} mm 2 s after recovery; RMS 55-70 s {:.2e} mm (calm {:.2e}), attitude {tail_att:.2e}; legs {shortest:.4}..{longest:.4} m; peak force {peak_force:.1} N",
            during * 1e3,
            falling * 1e3,
            after * 1e3,
            settled * 1e3,
            tail * 1e3,
            tail_calm * 1e3
        );
        assert!(lowest_share < 1.0, "the governor never acted");
        assert!(peak_force <= FORCE_LIMIT * (1.0 + 1e-12));
        // The governor keeps the legs 3 mm inside the stroke on the
        // measured deck; the tracking error at 4 times (5.4) lets them brush
        // the stops, by at most half a millimetre (50 N on the stop spring).
        let beyond = (STROKE.0 - shortest).max(longest - STROKE.1);
        assert!(beyond <= 5e-4, "{beyond} m beyond an end stop");
        // Back to the user's reference at the governor's rate (0.2 / s),
        // rank after rank (heave, roll and pitch; surge and sway; yaw),
        // each from the lowest share it gave up to.
        let shares: Vec<[f64; 6]> = burst.array("dof_share").unwrap();
        let lowest = |k: usize| shares.iter().fold(1.0f64, |m, s| m.min(s[k]));
        let ranks_back: f64 = [2, 0, 5].iter().map(|&k| (1.0 - lowest(k)) / 0.2).sum();
        assert!(
            recovered_at <= 32.0 + ranks_back + 0.5,
            "{recovered_at} against {ranks_back} s of recovery after 32 s"
        );
        // No overshoot: after the fall-back the error never exceeds what it
        // was while the motion fell back, and once the reference is the
        // user's it stays below 2 % of that.
        assert!(after <= falling, "{after} > {falling}");
        assert!(settled <= 0.02 * falling, "{settled}");
        // And it is back at the calm run's figures.
        assert!(tail <= 2.0 * tail_calm + 1e-7, "{tail} against {tail_calm}");
    }
}
