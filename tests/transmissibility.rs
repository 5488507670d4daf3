//! The transmissibility targets: the deck moving in each degree of freedom alone at
//! 0.05, 0.5, 1 and 5 Hz, under ordered and Jacobi exchange. With the
//! feedforward on the online friction estimate (the default), up to 1 Hz:
//! at least 100x in position and 30x in attitude at the design's friction,
//! at least 20x and 10x with the plant's friction 50 % below or above it
//! (the estimate starts at the design's value in every run); with and
//! without the feedforward no amplification (attenuation >= 1) up to 5 Hz.
//! A quantity the DOF does not drive (yaw moves no position) has no
//! attenuation (NaN). With the motion reference unit's noise on, the
//! residual is the sensor floor.

use stewart::analysis::transmissibility::{point, Points, DOF_NAMES};
use stewart::master::scenario::Exchange;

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

/// A motion reference unit with representative errors at the lab's scale
/// (docs/controller.md, The motion reference unit): 2 mm/s and 0.1 deg/s RMS of white
/// noise per axis.
const MRU_NOISE: &str = "[controller]\nmode = 0\nmru_noise_v = 2e-3\nmru_noise_w = 1.75e-3";

/// With the unit's noise on, what is left of the deck's motion is the
/// sensor floor (the residual of the same run with the deck still): within
/// 5 % of it for every DOF at 0.05 and 1 Hz, under both exchanges; and the
/// floor is the noise's, halving with it.
#[test]
fn with_the_motion_sensors_noise_the_residual_is_its_floor() {
    use stewart::analysis::transmissibility::{residual, scenario, sensor_floor};
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        for (dof, name) in DOF_NAMES.iter().enumerate() {
            for f in [0.05, 1.0] {
                let left = residual(&scenario(dof, f, MRU_NOISE, exchange).unwrap()).unwrap();
                let floor = sensor_floor(dof, f, MRU_NOISE, exchange).unwrap();
                let clean = residual(&scenario(dof, f, CASES[0].1, exchange).unwrap()).unwrap();
                println!(
                    "{exchange:?} {name} {f} Hz: residual {:.3e} m / {:.3e}, floor {:.3e} m / {:.3e}, without noise {:.3e} m / {:.3e}",
                    left.position, left.attitude, floor.position, floor.attitude, clean.position, clean.attitude
                );
                assert!(floor.position > 1e-6 && floor.attitude > 1e-6, "{floor:?}");
                let what = format!("{exchange:?} {name} {f}: {left:?} {floor:?} {clean:?}");
                let bound = |floor: f64, clean: f64| match exchange {
                    Exchange::Ordered => 1.05 * floor,
                    Exchange::Jacobi => 1.05 * floor.hypot(clean),
                };
                assert!(
                    left.position <= bound(floor.position, clean.position),
                    "{what}"
                );
                assert!(
                    left.attitude <= bound(floor.attitude, clean.attitude),
                    "{what}"
                );
            }
        }
    }
    let half = "[controller]\nmode = 0\nmru_noise_v = 1e-3\nmru_noise_w = 8.75e-4";
    let full = sensor_floor(3, 0.5, MRU_NOISE, Exchange::Ordered).unwrap();
    let halved = sensor_floor(3, 0.5, half, Exchange::Ordered).unwrap();
    for ratio in [
        halved.position / full.position,
        halved.attitude / full.attitude,
    ] {
        assert!((ratio - 0.5).abs() < 0.01, "{ratio}");
    }
}

/// The full-scale platform is the lab's by Froude's law, and so is its
/// curve: the attenuation at `f / 5` on the full-scale platform is the
/// lab's at `f`, here at one point per kind of DOF across the band (the
/// robust design's optimum is not unique, so the two designs differ by
/// rounding, and the residuals with the feedforward are micrometres: 5 %).
#[test]
fn the_full_scale_curve_is_the_labs_froude_scaled() {
    use stewart::analysis::transmissibility::Platform;
    let (lab, full) = (Platform::lab(), Platform::full_scale().unwrap());
    let mut points = Points::default();
    for (dof, f) in [(0, 0.05), (2, 0.5), (3, 1.0), (5, 0.2)] {
        let at = |points: &mut Points, platform: &Platform, f: f64| {
            points
                .point_on(platform, dof, f, CASES[0].1, Exchange::Ordered)
                .unwrap()
                .attenuation()
        };
        let a = at(&mut points, &lab, f);
        let b = at(&mut points, &full, f / 5.0);
        println!(
            "{} at {f} Hz (lab) / {} Hz (full scale): {:.4e} / {:.4e} and {:.4e} / {:.4e}",
            DOF_NAMES[dof],
            f / 5.0,
            a.0,
            a.1,
            b.0,
            b.1
        );
        for (x, y) in [(a.0, b.0), (a.1, b.1)] {
            assert_eq!(x.is_nan(), y.is_nan(), "{dof} {f}");
            assert!(
                x.is_nan() || (y / x - 1.0).abs() < 0.05,
                "{dof} {f}: {x} {y}"
            );
        }
    }
}

/// The feedforward's lead takes a latency back: a motion reference unit's
/// 5 ms (`feedforward_lead` the same), against the same without the lead;
/// and a Jacobi master's one exchange, which the controller takes back by
/// itself (the measurement's age), against one step of the unit's latency
/// under ordered exchange with no lead (what a Jacobi master gave before).
/// Worst over every DOF at 0.05, 0.5 and 1 Hz and at 5 Hz.
#[test]
fn the_feedforward_lead_takes_a_latency_back() {
    let worst = |settings: &str, exchange: Exchange| {
        let mut points = Points::default();
        let mut worst = [(f64::INFINITY, f64::INFINITY); 2];
        for dof in 0..6 {
            for f in [0.05, 0.5, 1.0, 5.0] {
                let a = points
                    .point(dof, f, settings, exchange)
                    .unwrap()
                    .attenuation();
                let w = &mut worst[usize::from(f > 1.0)];
                w.0 = if a.0.is_nan() { w.0 } else { w.0.min(a.0) };
                w.1 = if a.1.is_nan() { w.1 } else { w.1.min(a.1) };
            }
        }
        worst
    };
    let base = "[controller]\nmode = 0\n";
    for (what, (without, late), (with, exchange)) in [
        (
            "Jacobi",
            ("mru_latency = 0.001", Exchange::Ordered),
            ("", Exchange::Jacobi),
        ),
        (
            "5 ms latency",
            ("mru_latency = 0.005", Exchange::Ordered),
            (
                "mru_latency = 0.005\nfeedforward_lead = 0.005",
                Exchange::Ordered,
            ),
        ),
    ] {
        let off = worst(&format!("{base}{without}"), late);
        let on = worst(&format!("{base}{with}"), exchange);
        println!("{what}: up to 1 Hz {:.3e} / {:.3e} without the lead, {:.3e} / {:.3e} with it; at 5 Hz {:.3e} / {:.3e}, {:.3e} / {:.3e}", off[0].0, off[0].1, on[0].0, on[0].1, off[1].0, off[1].1, on[1].0, on[1].1);
        assert!(on[0].0 >= 1000.0 && on[0].1 >= 500.0, "{what}: {on:?}");
        assert!(
            on[1].0 >= 3.0 * off[1].0 && on[1].1 >= 3.0 * off[1].1,
            "{what}: {on:?} {off:?}"
        );
    }
}
