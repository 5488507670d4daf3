//! Issue 13's targets: the deck moving in each degree of freedom alone at
//! 0.05, 0.5, 1 and 5 Hz, under ordered and Jacobi exchange. With the
//! feedforward on the online friction estimate (the default), up to 1 Hz:
//! at least 100x in position and 30x in attitude at the design's friction,
//! at least 20x and 10x with the plant's friction 50 % below or above it
//! (the estimate starts at the design's value in every run); with and
//! without the feedforward no amplification (attenuation >= 1) up to 5 Hz.
//! A quantity the DOF does not drive (yaw moves no position) has no
//! attenuation (NaN). The motion sensor's noise is still to come.

use stewart::scenario::Exchange;
use stewart::transmissibility::{point, Points, DOF_NAMES};

/// The curves asserted: label, settings, the targets up to 1 Hz.
const CASES: [(&str, &str, (f64, f64)); 4] = [
    ("feedforward", "[controller]\nmode = 0", (100.0, 30.0)),
    (
        "feedback only",
        "[controller]\nmode = 0\nfeedforward = 0",
        (1.0, 1.0),
    ),
    (
        "friction 25",
        "[controller]\nmode = 0\n[plant]\nleg_friction = 25.0",
        (20.0, 10.0),
    ),
    (
        "friction 75",
        "[controller]\nmode = 0\n[plant]\nleg_friction = 75.0",
        (20.0, 10.0),
    ),
];

#[test]
fn the_feedforward_on_the_estimate_meets_the_attenuation_targets() {
    let at_least = |x: f64, bound: f64| x.is_nan() || x >= bound;
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        let mut points = Points::default();
        for (dof, name) in DOF_NAMES.iter().enumerate() {
            for f in [0.05, 0.5, 1.0, 5.0] {
                let mut line = format!("{exchange:?} {name} {f} Hz:");
                for (label, settings, target) in CASES {
                    let a = points
                        .point(dof, f, settings, exchange)
                        .unwrap()
                        .attenuation();
                    line += &format!(" {label} {:.3e} / {:.3e};", a.0, a.1);
                    let what = format!("{exchange:?}, {name} at {f} Hz, {label}");
                    assert!(!(a.0.is_nan() && a.1.is_nan()), "{what}: nothing driven");
                    if f <= 1.0 {
                        assert!(
                            at_least(a.0, target.0) && at_least(a.1, target.1),
                            "{what}: {a:?}"
                        );
                    }
                    assert!(at_least(a.0, 1.0) && at_least(a.1, 1.0), "{what}: {a:?}");
                }
                println!("{line}");
            }
        }
    }
    // The library's single point is the same figure as the shared one.
    let mut points = Points::default();
    let shared = points.point(0, 0.5, CASES[0].1, Exchange::Ordered).unwrap();
    assert_eq!(
        point(0, 0.5, CASES[0].1, Exchange::Ordered).unwrap(),
        shared
    );
}
