//! A ship model wired with its pose alone moves the platform as one wired
//! with its pose, velocities and accelerations: ShipDeck derives what is
//! not set (velocity_source auto), under ordered and Jacobi exchange. The
//! uncontrolled twin shows it (the controller's feedforward would cancel a
//! wrong twist that the plant and the controller were both given).

use stewart::analysis::metrics::rms;
use stewart::master::cosim::run_direct;
use stewart::master::scenario::{Exchange, Scenario};

/// RMS of |position_error| (m) over the run's second half.
fn residual(sc: &Scenario) -> f64 {
    let rows: Vec<[f64; 3]> = run_direct(sc).unwrap().array("position_error").unwrap();
    rms(&rows[rows.len() / 2..])
}

#[test]
fn a_pose_only_ship_moves_the_uncontrolled_platform_as_a_fully_wired_one_under_both_exchanges() {
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/sea_hs1_tp8_scale25.toml");
    let mut sc = Scenario::load(&file).unwrap().uncontrolled();
    sc.stop_time = 20.0;
    for exchange in [Exchange::Ordered, Exchange::Jacobi] {
        let run = |pose_only: bool| {
            let mut sc = Scenario {
                exchange,
                ..sc.clone()
            };
            sc.ship.as_mut().unwrap().pose_only = pose_only;
            residual(&sc)
        };
        let (full, pose) = (run(false), run(true));
        println!("{exchange:?}: uncontrolled residual {full:.4e} m wired fully, {pose:.4e} m with the pose alone");
        assert!(
            full > 1e-3,
            "the sea moves the uncontrolled platform: {full}"
        );
        assert!(
            (pose / full - 1.0).abs() < 0.02,
            "{exchange:?}: {pose} against {full}"
        );
    }
    sc.ship = None;
    assert!(Scenario::parse("ship_wiring = \"pose\"").is_err());
    let bad = format!(
        "ship_wiring = \"velocity\"\n{}",
        std::fs::read_to_string(&file).unwrap()
    );
    let e = Scenario::parse(&bad).unwrap_err();
    assert!(e.starts_with("ship_wiring must be"), "{e}");
}
