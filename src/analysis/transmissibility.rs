//! Transmissibility: how much of a deck motion at one frequency,
//! in one degree of freedom, reaches the platform, controlled against
//! uncontrolled. Each point is a co-simulation of the three models
//! in-process (the report's master): the deck moves in one degree of
//! freedom only, a sinusoid at `f`; the figure is the RMS of |position
//! error| and |attitude error| over the steady state, and the attenuation
//! is the uncontrolled figure over the controlled one.

use crate::master::cosim::{run_direct, Recording};
use crate::master::scenario::{Exchange, Scenario};
use seakeeping::rao::RaoTable;
use seakeeping::spectrum::Jonswap;

/// The frequencies of the curve (Hz): 0.02 to 5 Hz, the band the targets are set over.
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

/// The scenario of one point: the deck in `dof` at `f` Hz, with
/// `settings` (TOML tables other than `[deck]`: `[controller]`, `[plant]`),
/// run long enough for 10 s and two periods of steady state after 10 s of
/// transient.
pub fn scenario(
    dof: usize,
    f: f64,
    settings: &str,
    exchange: Exchange,
) -> Result<Scenario, String> {
    Platform::lab().scenario(dof, f, settings, exchange, 1.0)
}

/// The lab's transient (s): the residual is taken after it.
const TRANSIENT: f64 = 10.0;

/// A platform a curve is measured on: its settings (TOML tables) and its
/// Froude scale against the lab's (lengths x `scale`, times and periods x
/// `sqrt(scale)`, angles as they are). The deck's amplitudes, the runs, the
/// step and the transient are the lab's scaled so, and a frequency is one
/// of the platform's own band.
#[derive(Clone, Debug, PartialEq)]
pub struct Platform {
    pub settings: toml::Table,
    pub scale: f64,
}

/// The full-scale platform's scenario: its `[platform]`, `[plant]` and
/// `[controller]` tables are the full-scale curve's.
pub const FULL_SCALE_SCENARIO: &str = "fullscale_hs2p5_tp8";

impl Platform {
    pub fn lab() -> Self {
        Self {
            settings: toml::Table::new(),
            scale: 1.0,
        }
    }

    /// The lab platform x25 of [`FULL_SCALE_SCENARIO`].
    pub fn full_scale() -> Result<Self, String> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{FULL_SCALE_SCENARIO}.toml"));
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let doc: toml::Table = text
            .parse()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let settings = ["platform", "plant", "controller"]
            .into_iter()
            .filter_map(|k| doc.get(k).map(|t| (k.to_string(), t.clone())))
            .collect();
        Ok(Self {
            settings,
            scale: 25.0,
        })
    }

    /// Times and periods against the lab's.
    pub fn time_scale(&self) -> f64 {
        self.scale.sqrt()
    }

    /// The platform's tables with `extra`'s keys set over them.
    fn merged(&self, extra: &str) -> Result<String, String> {
        let extra: toml::Table = extra.parse().map_err(|e| format!("settings: {e}"))?;
        let mut out = self.settings.clone();
        for (name, table) in extra {
            match (out.get_mut(&name), table) {
                (Some(toml::Value::Table(base)), toml::Value::Table(keys)) => base.extend(keys),
                (_, value) => {
                    out.insert(name, value);
                }
            }
        }
        toml::to_string(&out).map_err(|e| e.to_string())
    }

    /// The scenario of one point on this platform: [`scenario`]'s, scaled,
    /// with the deck's amplitude times `gain` (0: a still deck).
    pub fn scenario(
        &self,
        dof: usize,
        f: f64,
        settings: &str,
        exchange: Exchange,
        gain: f64,
    ) -> Result<Scenario, String> {
        let t = self.time_scale();
        let f_lab = f * t;
        let length = if dof < 3 { self.scale } else { 1.0 };
        let amplitude = gain * length * AMPLITUDE[dof] * (0.2 / f_lab).min(1.0);
        let stop = t * (TRANSIENT + 10.0f64.max(2.0 / f_lab));
        let deck = deck_table(dof, f, amplitude);
        let (step, record) = (1e-3 * t, 1e-2 * t);
        let text = format!(
            "name = \"transmissibility\"\nstop_time = {stop}\nstep = {step}\nrecord_interval = {record}\n{deck}{}\n",
            self.merged(settings)?
        );
        let mut sc = Scenario::parse(&text)?;
        sc.exchange = exchange;
        Ok(sc)
    }

    /// The steady-state residual of one of this platform's scenarios.
    pub fn residual(&self, sc: &Scenario) -> Result<Residual, String> {
        residual_after(sc, TRANSIENT * self.time_scale())
    }
}

/// BaseMotion's table for the deck in `dof` alone at `f` Hz.
fn deck_table(dof: usize, f: f64, amplitude: f64) -> String {
    let mut deck = String::from("[deck]\npreset = 0\n");
    for (k, name) in DOFS.iter().enumerate() {
        let a = if k == dof { amplitude } else { 0.0 };
        let w = 2.0 * std::f64::consts::PI * f;
        let (amp, freq) = (name.to_string(), name.replace("amplitude", "frequency"));
        deck += &format!("\"{amp}\" = {a:e}\n\"{freq}\" = {w:e}\n");
    }
    deck
}

/// The steady-state residual of a lab scenario (from 10 s on).
pub fn residual(sc: &Scenario) -> Result<Residual, String> {
    residual_after(sc, TRANSIENT)
}

/// The RMS residual of `sc` from `from` seconds on.
fn residual_after(sc: &Scenario, from: f64) -> Result<Residual, String> {
    residual_of(&run_direct(sc)?, from)
}

/// The RMS norm of the position and attitude errors a run recorded, from
/// `from` seconds on.
pub fn residual_of(rec: &Recording, from: f64) -> Result<Residual, String> {
    let t = rec.column("time")?;
    let rms = |base: &str| -> Result<f64, String> {
        let rows: Vec<[f64; 3]> = rec.array(base)?;
        let tail: Vec<f64> = rows
            .iter()
            .zip(&t)
            .filter(|(_, t)| **t >= from)
            .map(|(r, _)| r.iter().map(|x| x * x).sum::<f64>())
            .collect();
        Ok((tail.iter().sum::<f64>() / tail.len() as f64).sqrt())
    };
    Ok(Residual {
        position: rms("position_error")?,
        attitude: rms("attitude_error")?,
    })
}

/// The sensor floor of `settings`: the controlled residual of
/// [`scenario`] with the deck still, what the sensors' noise alone leaves.
pub fn sensor_floor(
    dof: usize,
    f: f64,
    settings: &str,
    exchange: Exchange,
) -> Result<Residual, String> {
    residual(&Platform::lab().scenario(dof, f, settings, exchange, 0.0)?)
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

/// The point of `dof` at `f` for `settings` ([`scenario`]), with its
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

/// [`point`] for many settings that share an uncontrolled twin when they
/// share a plant: each uncontrolled run is made once per plant.
#[derive(Default)]
pub struct Points {
    uncontrolled: Vec<(Scenario, Residual)>,
}

impl Points {
    pub fn point(
        &mut self,
        dof: usize,
        f: f64,
        settings: &str,
        exchange: Exchange,
    ) -> Result<Point, String> {
        self.point_on(&Platform::lab(), dof, f, settings, exchange)
    }

    /// [`Self::point`] on `platform`, `f` in its own band.
    pub fn point_on(
        &mut self,
        platform: &Platform,
        dof: usize,
        f: f64,
        settings: &str,
        exchange: Exchange,
    ) -> Result<Point, String> {
        let sc = platform.scenario(dof, f, settings, exchange, 1.0)?;
        let twin = sc.uncontrolled();
        let uncontrolled = match self.uncontrolled.iter().find(|(s, _)| *s == twin) {
            Some((_, r)) => *r,
            None => {
                let r = platform.residual(&twin)?;
                self.uncontrolled.push((twin, r));
                r
            }
        };
        Ok(Point {
            dof,
            frequency: f,
            uncontrolled,
            controlled: platform.residual(&sc)?,
        })
    }
}

/// A sea state seen by the lab platform: the ship's motion spectrum at its
/// centre of gravity (the generic vessel's RAOs times a JONSWAP spectrum),
/// with Froude-scaled frequencies (`f_lab = f_full sqrt(scale)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sea {
    pub hs: f64,
    pub tp: f64,
    pub gamma: f64,
    /// Wave heading (deg): ShipMotion's `wave_heading`, the direction the
    /// waves travel toward relative to the bow (180: head seas).
    pub heading: f64,
    pub froude_scale: f64,
}

/// The report's sea: `scenarios/sea_hs1_tp8_scale25.toml`'s.
pub const SEA: Sea = Sea {
    hs: 1.0,
    tp: 8.0,
    gamma: 3.3,
    heading: 150.0,
    froude_scale: 25.0,
};

/// A motion spectrum on a frequency grid: (lab frequency in Hz, density
/// over its peak) for the translations and for the rotations.
#[derive(Clone, Debug, PartialEq)]
pub struct SeaSpectrum {
    pub position: Vec<(f64, f64)>,
    pub attitude: Vec<(f64, f64)>,
}

impl Sea {
    /// The ship's translation (surge + sway + heave) and rotation (roll +
    /// pitch + yaw) spectra `sum |RAO_j|^2 S(w)` at `n` frequencies of the
    /// scaled platform (log-spaced over `band`, Hz), each over its own peak.
    pub fn spectrum(&self, n: usize, band: (f64, f64)) -> Result<SeaSpectrum, String> {
        let waves = Jonswap::new(self.hs, self.tp, self.gamma).map_err(|e| e.to_string())?;
        let rao = RaoTable::generic_vessel();
        let time_scale = self.froude_scale.sqrt();
        let (lo, hi) = (band.0.log10(), band.1.log10());
        let mut position = Vec::with_capacity(n);
        let mut attitude = Vec::with_capacity(n);
        for k in 0..n {
            let f_lab = 10f64.powf(lo + (hi - lo) * k as f64 / (n - 1) as f64);
            let w_full = 2.0 * std::f64::consts::PI * f_lab / time_scale;
            let r = rao.at(w_full, self.heading);
            let s = waves.density(w_full);
            let sum = |j: std::ops::Range<usize>| j.map(|j| r[j].norm_sqr()).sum::<f64>() * s;
            position.push((f_lab, sum(0..3)));
            attitude.push((f_lab, sum(3..6)));
        }
        let normalized = |mut v: Vec<(f64, f64)>| {
            let peak = v.iter().map(|p| p.1).fold(0.0, f64::max);
            for p in &mut v {
                p.1 /= peak;
            }
            v
        };
        Ok(SeaSpectrum {
            position: normalized(position),
            attitude: normalized(attitude),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sea's energy lands where Froude's law puts it: the wave
    /// spectrum peaks at `sqrt(25) / 8 s = 0.625 Hz` at the lab's scale,
    /// and the ship's motion (RAOs passing long waves, filtering short
    /// ones) peaks within a factor 1.5 of it and has fallen 100-fold by
    /// 5 Hz.
    #[test]
    fn the_sea_falls_where_froude_scaling_puts_it() {
        let spectrum = SEA.spectrum(200, (0.02, 5.0)).unwrap();
        let waves = Jonswap::new(SEA.hs, SEA.tp, SEA.gamma).unwrap();
        let fp_lab = waves.peak_frequency() / (2.0 * std::f64::consts::PI) * 5.0;
        assert!((fp_lab - 0.625).abs() < 1e-12);
        for (what, s) in [
            ("position", &spectrum.position),
            ("attitude", &spectrum.attitude),
        ] {
            let peak = s
                .iter()
                .copied()
                .fold((0.0, 0.0), |a, p| if p.1 > a.1 { p } else { a });
            println!(
                "{what}: peak at {:.3} Hz, {:.2e} of it at 5 Hz",
                peak.0,
                s.last().unwrap().1
            );
            assert_eq!(peak.1, 1.0);
            assert!(
                peak.0 > fp_lab / 1.5 && peak.0 < fp_lab * 1.5,
                "{what}: {peak:?}"
            );
            assert!(s.last().unwrap().1 < 1e-2, "{what}");
        }
    }
}
