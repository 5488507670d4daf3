//! Transmissibility (issue 13): how much of a deck motion at one frequency,
//! in one degree of freedom, reaches the platform, controlled against
//! uncontrolled. Each point is a co-simulation of the three models
//! in-process (the report's master): the deck moves in one degree of
//! freedom only, a sinusoid at `f`; the figure is the RMS of |position
//! error| and |attitude error| over the steady state, and the attenuation
//! is the uncontrolled figure over the controlled one.

use crate::cosim::run_direct;
use crate::scenario::{Exchange, Scenario};

/// The frequencies of the curve (Hz): issue 13's 0.02 to 5 Hz.
pub const FREQUENCIES: [f64; 12] = [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0];

/// The degrees of freedom of the deck, as BaseMotion names their amplitudes.
pub use stewart_core::motion::AMPLITUDE_NAMES as DOFS;

/// Short names of [`DOFS`].
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// (5.5)'s amplitudes (m, rad), used up to 0.2 Hz; above it the amplitude
/// falls as 1/f (the deck's velocity amplitude stays that of 0.2 Hz), so a
/// 5 Hz heave does not throw the deck at 15 g. The plant is nearly linear
/// at these amplitudes, and the attenuation is a ratio of two runs at the
/// same amplitude.
const AMPLITUDE: [f64; 6] = [
    0.006,
    0.003,
    0.015,
    2.0 * std::f64::consts::PI / 45.0,
    3.0 * std::f64::consts::PI / 45.0,
    std::f64::consts::PI / 180.0,
];

/// RMS of |position error| (m) and |attitude error| (the error
/// quaternion's vector part) over the steady state of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Residual {
    pub position: f64,
    pub attitude: f64,
}

/// The scenario of one point: the deck in `dof` at `f` Hz, the
/// controller's `settings` (TOML lines of `[controller]`), run long enough
/// for 10 s and two periods of steady state after 10 s of transient.
pub fn scenario(
    dof: usize,
    f: f64,
    controller: &str,
    exchange: Exchange,
) -> Result<Scenario, String> {
    let amplitude = AMPLITUDE[dof] * (0.2 / f).min(1.0);
    let stop = 10.0 + (10.0f64).max(2.0 / f);
    let mut deck = String::from("[deck]\npreset = 0\n");
    for (k, name) in DOFS.iter().enumerate() {
        let a = if k == dof { amplitude } else { 0.0 };
        let w = 2.0 * std::f64::consts::PI * f;
        let (amp, freq) = (name.to_string(), name.replace("amplitude", "frequency"));
        deck += &format!("\"{amp}\" = {a:e}\n\"{freq}\" = {w:e}\n");
    }
    let text = format!(
        "name = \"transmissibility\"\nstop_time = {stop}\nrecord_interval = 0.01\n{deck}[controller]\n{controller}\n"
    );
    let mut sc = Scenario::parse(&text)?;
    sc.exchange = exchange;
    Ok(sc)
}

/// The steady-state residual of a scenario (from 10 s on).
pub fn residual(sc: &Scenario) -> Result<Residual, String> {
    let rec = run_direct(sc)?;
    let t = rec.column("time")?;
    let rms = |base: &str| -> Result<f64, String> {
        let rows: Vec<[f64; 3]> = rec.array(base)?;
        let tail: Vec<f64> = rows
            .iter()
            .zip(&t)
            .filter(|(_, t)| **t >= 10.0)
            .map(|(r, _)| r.iter().map(|x| x * x).sum::<f64>())
            .collect();
        Ok((tail.iter().sum::<f64>() / tail.len() as f64).sqrt())
    };
    Ok(Residual {
        position: rms("position_error")?,
        attitude: rms("attitude_error")?,
    })
}

/// One point of a curve: the attenuation of position and attitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub dof: usize,
    pub frequency: f64,
    pub uncontrolled: Residual,
    pub controlled: Residual,
}

/// Below these the uncontrolled deck motion does not drive the quantity
/// (yaw about the platform's axis moves no position): 1 um and 1e-6 (eps,
/// 1e-4 deg). Its attenuation is then no figure of the loop's.
pub const UNDRIVEN: Residual = Residual {
    position: 1e-6,
    attitude: 1e-6,
};

impl Point {
    /// Uncontrolled over controlled: position, attitude; NaN for a
    /// quantity the deck motion does not drive ([`UNDRIVEN`]).
    pub fn attenuation(&self) -> (f64, f64) {
        let ratio = |u: f64, c: f64, floor: f64| if u < floor { f64::NAN } else { u / c };
        (
            ratio(
                self.uncontrolled.position,
                self.controlled.position,
                UNDRIVEN.position,
            ),
            ratio(
                self.uncontrolled.attitude,
                self.controlled.attitude,
                UNDRIVEN.attitude,
            ),
        )
    }
}

/// The point of `dof` at `f` for the controller `settings`, with its
/// uncontrolled twin.
pub fn point(dof: usize, f: f64, settings: &str, exchange: Exchange) -> Result<Point, String> {
    let sc = scenario(dof, f, settings, exchange)?;
    Ok(Point {
        dof,
        frequency: f,
        uncontrolled: residual(&sc.uncontrolled())?,
        controlled: residual(&sc)?,
    })
}
