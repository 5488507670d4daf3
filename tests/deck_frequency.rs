//! The deck frequency estimate (`deck_frequency`, what
//! frequency-adaptive resonators follow) on the plant as the FMUs run it: the deck moving in one DOF at one
//! frequency is that frequency; in an irregular sea it lies near the
//! Froude-scaled peak frequency and falls with the peak period.

use stewart::analysis::transmissibility::{scenario, DOF_NAMES};
use stewart::master::cosim::run_direct;
use stewart::master::scenario::{Exchange, Scenario};

fn last_estimate(sc: &Scenario) -> f64 {
    let rec = run_direct(sc).unwrap();
    *rec.column("deck_frequency").unwrap().last().unwrap()
}

/// Every DOF alone at 0.3 Hz (20 s): 2 pi 0.3 rad/s to 0.5 %.
#[test]
fn a_deck_moving_at_one_frequency_is_that_frequency() {
    let f = 0.3;
    let w = 2.0 * std::f64::consts::PI * f;
    for (dof, name) in DOF_NAMES.iter().enumerate() {
        let sc = scenario(dof, f, "[controller]\nmode = 0", Exchange::Ordered).unwrap();
        let got = last_estimate(&sc);
        println!("{name} at {f} Hz: {got:.5} rad/s (expected {w:.5})");
        assert!((got - w).abs() < 5e-3 * w, "{name}: {got}");
    }
}

/// Two seas on the generic vessel at 1:25 (Hs 1 m Tp 8 s, Hs 2 m Tp 10 s,
/// 240 s each): the estimate falls with the peak period (by 0.75 to 0.95
/// from Tp 8 to 10 s) and lies within 25 % of the Froude-scaled peak
/// frequency `2 pi sqrt(25) / Tp`.
#[test]
fn in_a_sea_it_follows_the_peak_period() {
    let mut got = Vec::new();
    for (file, tp) in [("sea_hs1_tp8_scale25", 8.0), ("sea_hs2_tp10_scale25", 10.0)] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{file}.toml"));
        let sc = Scenario::parse(&std::fs::read_to_string(path).unwrap()).unwrap();
        let w = last_estimate(&sc);
        let peak = 2.0 * std::f64::consts::PI * 5.0 / tp;
        println!(
            "{file}: {w:.4} rad/s, peak {peak:.4} rad/s, ratio {:.3}",
            w / peak
        );
        assert!((w / peak - 1.0).abs() < 0.25, "{file}: {w} against {peak}");
        got.push(w);
    }
    // Measured 0.870: 1 / Tp would be 0.8; the vessel's RAOs shape the
    // deck's spectrum.
    let ratio = got[1] / got[0];
    println!("Tp 10 / Tp 8: {ratio:.3} (1 / Tp: 0.8)");
    assert!(ratio > 0.75 && ratio < 0.95, "{ratio}");
}
