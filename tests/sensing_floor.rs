//! The sensing floor: with the deck still and the marine sensors on, the
//! residual is the motion reference unit's pose error carried to the top,
//! as [`Sensors::predicted_floor`] propagates it from the suite's figures.
//! The unit's errors are slow (a 2 s correlation time `tau` at 1:25, an
//! autocorrelation `(1 + t / tau) exp(-t / tau)`), so a residual's RMS over
//! `T` seconds scatters by about `sqrt(2 tau / T)` of itself per axis:
//! 2000 s make that 4.5 % for the attitude (mostly yaw, one axis) and less
//! for the position (three axes of equal size), against the 10 % asked.
//! Measured: the position 1.3 % and the attitude 3.8 % below the
//! prediction.

use stewart::analysis::{Errors, Summary};
use stewart::master::cosim::run_direct;
use stewart::master::scenario::Scenario;
use stewart::master::sensors::Sensors;

#[test]
fn on_a_still_sea_the_residual_is_the_motion_reference_units_error_carried_to_the_top() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let sea = Scenario::load(&root.join("scenarios/sea_hs1_tp8_scale25.toml")).unwrap();
    assert_eq!(sea.sensors, Sensors::Marine);
    let mut still = sea.still_twin().unwrap();
    still.stop_time = 2000.0;
    let rec = run_direct(&still).unwrap();
    let summary = Summary::of(&Errors::of(&rec, still.reference()).unwrap());
    let scale = still.ship.as_ref().unwrap().froude_scale();
    let height = still.reference().0[2];
    let (p, a) = Sensors::Marine
        .predicted_floor(scale, still.step, height)
        .unwrap();
    println!(
        "still sea, 2000 s at 1:{scale}: residual {:.4} mm, {:.4} deg; predicted {:.4} mm, {:.4} deg",
        summary.position_rms * 1e3,
        summary.attitude_rms.to_degrees(),
        p * 1e3,
        a.to_degrees()
    );
    for (what, measured, predicted) in [
        ("position", summary.position_rms, p),
        ("attitude", summary.attitude_rms, a),
    ] {
        let off = measured / predicted - 1.0;
        assert!(
            off.abs() < 0.1,
            "{what}: residual {measured:e} against the predicted floor {predicted:e} ({:+.1} %)",
            100.0 * off
        );
    }
}
