//! Frequency-adaptive resonators: with `resonator_range`
//! above 1 the resonators follow the deck frequency estimate, with gains
//! scheduled from one design certified over the range. Against resonators
//! fixed at sigma_r, on a deck moving at a frequency they do not have and
//! on two irregular seas from the ship-motion FMU.

use stewart::analysis::transmissibility::{residual_of, scenario, Residual};
use stewart::master::cosim::{run_direct, Recording};
use stewart::master::scenario::{Exchange, Scenario};
use stewart::master::sensors::Sensors;

fn last(rec: &Recording, name: &str) -> f64 {
    *rec.column(name).unwrap().last().unwrap()
}

/// Roll alone at 0.3 Hz (1.5 sigma_r, between the fixed resonators at
/// sigma_r and 2 sigma_r), the feedforward off so that the feedback alone
/// rejects it, 40 s: the scheduled resonators move to the deck's
/// frequency and the attitude residual of the last 15 s falls, under both
/// exchanges.
#[test]
fn resonators_that_follow_an_off_design_frequency_reject_it() {
    let w = 2.0 * std::f64::consts::PI * 0.3;
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        let run = |extra: &str| {
            let settings = format!("[controller]\nmode = 0\nfeedforward = 0\n{extra}");
            let mut sc = scenario(3, 0.3, &settings, exchange).unwrap();
            sc.stop_time = 40.0;
            run_direct(&sc).unwrap()
        };
        let fixed = run("");
        let adaptive = run("resonator_range = 2.0");
        let (a_fixed, a_adaptive) = (
            residual_of(&fixed, 25.0).unwrap().attitude,
            residual_of(&adaptive, 25.0).unwrap().attitude,
        );
        let moved = last(&adaptive, "resonator_frequency");
        println!(
            "{exchange:?}: attitude residual fixed {a_fixed:.4e}, adaptive {a_adaptive:.4e} ({:.1}x), resonators at {moved:.5} rad/s (deck {w:.5})",
            a_fixed / a_adaptive
        );
        assert!((moved - w).abs() < 5e-3 * w, "{moved}");
        assert_eq!(
            last(&fixed, "resonator_frequency"),
            0.4 * std::f64::consts::PI
        );
        assert!(a_adaptive * 3.0 < a_fixed, "{a_adaptive} against {a_fixed}");
    }
}

/// One sea run of 120 s with `extra` settings in the controller's table:
/// the residual of the last 60 s, the peak leg force, and where the
/// resonators and the deck frequency estimate end.
fn sea_run(text: &str, extra: &str) -> (Residual, f64, f64, f64) {
    let text = text.replace("[controller]\n", &format!("[controller]\n{extra}\n"));
    let mut sc = Scenario::parse(&text).unwrap();
    sc.stop_time = 120.0;
    // The control law's rejection: with the marine sensors the estimate's
    // own errors (the motion reference unit's, slow and the same in every
    // variant) would be what the loop tracks, not the sea.
    sc.sensors = Sensors::Ideal;
    let rec = run_direct(&sc).unwrap();
    let peak = (1..=6)
        .flat_map(|k| rec.column(&format!("leg_force[{k}]")).unwrap())
        .fold(0.0f64, |m, f| m.max(f.abs()));
    (
        residual_of(&rec, 60.0).unwrap(),
        peak,
        last(&rec, "resonator_frequency"),
        last(&rec, "deck_frequency"),
    )
}

/// The two seas on the generic vessel (Hs 1 m Tp 8 s, Hs 2 m Tp 10 s, 1:25),
/// ideal sensors, 120 s, residual of the last 60 s, with the default feedforward and
/// without it: resonators fixed at the dissertation's sigma_r, fixed at 3
/// rad/s (near the seas' deck frequencies, 3.5 to 4 rad/s), and scheduled
/// over 1.5 to 6 rad/s from sigma_r = 3 following the estimate. With the
/// feedforward the scheduled ones leave the smallest residual in position
/// and attitude on both seas; without it they beat the fixed sigma_r (on
/// Tp 10 s their attitude residual is above the one fixed at 3 rad/s:
/// docs/controller.md). They end at the deck frequency and command forces within the
/// limit.
#[test]
fn on_irregular_seas_scheduled_resonators_leave_the_smallest_residual() {
    for file in ["sea_hs1_tp8_scale25", "sea_hs2_tp10_scale25"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{file}.toml"));
        let text = std::fs::read_to_string(path).unwrap();
        for feedforward in ["", "feedforward = 0"] {
            let variants = [
                ("fixed at sigma_r", ""),
                ("fixed at 3 rad/s", "sigma_r = 3.0"),
                ("scheduled", "sigma_r = 3.0\nresonator_range = 2.0"),
            ];
            let mut residuals = Vec::new();
            for (name, extra) in variants {
                let (r, peak, res, deck) = sea_run(&text, &format!("{feedforward}\n{extra}"));
                println!(
                    "{file} [{feedforward}], {name}: position {:.4e} m, attitude {:.4e}, peak leg force {peak:.1} N, resonators at {res:.4} rad/s, deck {deck:.4} rad/s",
                    r.position, r.attitude
                );
                assert!(peak <= 500.0, "{peak}");
                if name == "scheduled" {
                    assert!((res - deck).abs() < 1e-9 * deck, "{res} against {deck}");
                }
                residuals.push(r);
            }
            let beaten = if feedforward.is_empty() { 2 } else { 1 };
            let s = residuals[2];
            for (other, r) in residuals[..beaten].iter().enumerate() {
                assert!(
                    s.position < r.position && s.attitude < r.attitude,
                    "{file} [{feedforward}]: scheduled {s:?} against {other}: {r:?}"
                );
            }
        }
    }
}
