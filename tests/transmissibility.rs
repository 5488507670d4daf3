//! Issue 13's targets at the design's friction, as far as the feedforward
//! reaches them today: the deck moving in each degree of freedom alone at
//! 0.05, 0.5, 1 and 5 Hz, under ordered and Jacobi exchange. With the
//! feedforward: at least 100x in position and 30x in attitude up to 1 Hz;
//! with and without it no amplification (attenuation >= 1) up to 5 Hz.
//! A quantity the DOF does not drive (yaw moves no position) has no
//! attenuation (NaN). The friction off its design value and the sensor's
//! noise are the estimator's and the motion sensor's, still to come.

use stewart::scenario::Exchange;
use stewart::transmissibility::{point, residual, scenario, Point, DOF_NAMES};

#[test]
fn the_feedforward_meets_the_attenuation_targets_at_the_design_friction() {
    let at_least = |x: f64, bound: f64| x.is_nan() || x >= bound;
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        for (dof, name) in DOF_NAMES.iter().enumerate() {
            for f in [0.05, 0.5, 1.0, 5.0] {
                let base = scenario(dof, f, "mode = 0", exchange).unwrap();
                let uncontrolled = residual(&base.uncontrolled()).unwrap();
                let with = |settings: &str| {
                    let sc = scenario(dof, f, settings, exchange).unwrap();
                    let controlled = residual(&sc).unwrap();
                    Point {
                        dof,
                        frequency: f,
                        uncontrolled,
                        controlled,
                    }
                    .attenuation()
                };
                let on = with("mode = 0\nfeedforward = 1");
                let off = with("mode = 0\nfeedforward = 0");
                println!(
                    "{exchange:?} {} {f} Hz: feedforward {:.3e} / {:.3e}, feedback only {:.3e} / {:.3e}",
                    name, on.0, on.1, off.0, off.1
                );
                let what = format!("{exchange:?}, {name} at {f} Hz");
                assert!(!(on.0.is_nan() && on.1.is_nan()), "{what}: nothing driven");
                if f <= 1.0 {
                    assert!(
                        at_least(on.0, 100.0) && at_least(on.1, 30.0),
                        "{what}: {on:?}"
                    );
                }
                assert!(at_least(on.0, 1.0) && at_least(on.1, 1.0), "{what}: {on:?}");
                assert!(
                    at_least(off.0, 1.0) && at_least(off.1, 1.0),
                    "{what}: feedback only {off:?}"
                );
            }
        }
    }
    // The library's own point is the same figure.
    let p = point(0, 0.5, "mode = 0", Exchange::Ordered).unwrap();
    assert!(p.attenuation().0 > 100.0);
}
