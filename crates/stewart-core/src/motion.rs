//! Deck (ship) motion that disturbs the platform: a sum of sinusoids per
//! degree of freedom, evaluated analytically (no finite differences).
//!
//! Degrees of freedom in order: surge x, sway y, heave z (m, world frame) and
//! roll, pitch, yaw (rad, `R = Rz(yaw) Ry(pitch) Rx(roll)`). A sum of
//! components per DOF leaves room for irregular seas (wave spectra).

use crate::math::{quat_from_euler, world_rate_from_euler_rates, Quat};
use crate::params::{check_finite, fail, ParamError};
use nalgebra::Vector3;
use std::f64::consts::{FRAC_PI_2, PI};

/// `amplitude sin(frequency t + phase)`; frequency in rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sinusoid {
    pub amplitude: f64,
    pub frequency: f64,
    pub phase: f64,
}

impl Sinusoid {
    pub const fn new(amplitude: f64, frequency: f64, phase: f64) -> Self {
        Self {
            amplitude,
            frequency,
            phase,
        }
    }
    fn value(&self, t: f64) -> f64 {
        self.amplitude * (self.frequency * t + self.phase).sin()
    }
    fn rate(&self, t: f64) -> f64 {
        self.amplitude * self.frequency * (self.frequency * t + self.phase).cos()
    }
    fn accel(&self, t: f64) -> f64 {
        -self.amplitude * self.frequency * self.frequency * (self.frequency * t + self.phase).sin()
    }
}

/// Deck pose and velocities at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeckState {
    pub p: Vector3<f64>,
    pub rpy: Vector3<f64>,
    pub q: Quat,
    pub v: Vector3<f64>,
    pub rpy_rate: Vector3<f64>,
    /// Angular velocity, world frame.
    pub w: Vector3<f64>,
    pub a: Vector3<f64>,
}

/// Deck motion: components per DOF plus a constant offset per DOF, the
/// components scaled in time by a [`Burst`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DeckMotion {
    pub offset: [f64; 6],
    pub components: [Vec<Sinusoid>; 6],
    pub burst: Burst,
}

/// A stretch of the run in which the motion's amplitude is `factor` times
/// its own (a swell that grows and falls back): the oscillating part is
/// scaled by `g(t)`, 1 before `start`, rising to `factor` over `ramp`
/// seconds by a quintic smoothstep, back to 1 over `ramp` from `end` on.
/// `g` has continuous first and second derivatives, so the deck's velocity
/// and acceleration stay continuous.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Burst {
    pub factor: f64,
    pub start: f64,
    pub end: f64,
    pub ramp: f64,
}

impl Default for Burst {
    /// No burst.
    fn default() -> Self {
        Self {
            factor: 1.0,
            start: 0.0,
            end: 0.0,
            ramp: 1.0,
        }
    }
}

impl Burst {
    /// `g`, `g'`, `g''` at `t`.
    pub fn gain(&self, t: f64) -> (f64, f64, f64) {
        let rise = |tau: f64| -> (f64, f64, f64) {
            // The quintic 10 u^3 - 15 u^4 + 6 u^5 from 0 to 1 over [0, ramp]:
            // its first and second derivatives vanish at both ends.
            if tau <= 0.0 {
                return (0.0, 0.0, 0.0);
            }
            if tau >= self.ramp {
                return (1.0, 0.0, 0.0);
            }
            let (u, r) = (tau / self.ramp, self.ramp);
            (
                u * u * u * (10.0 - 15.0 * u + 6.0 * u * u),
                30.0 * u * u * (1.0 - u) * (1.0 - u) / r,
                60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (r * r),
            )
        };
        let (up, down) = (rise(t - self.start), rise(t - self.end));
        let k = self.factor - 1.0;
        (
            1.0 + k * (up.0 - down.0),
            k * (up.1 - down.1),
            k * (up.2 - down.2),
        )
    }

    /// Errors name BaseMotion's parameters.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.factor.is_finite() && self.factor >= 0.0) {
            return fail(
                "burst_factor",
                format!("must be a finite number of at least 0, got {}", self.factor),
            );
        }
        check_finite("burst_start", self.start)?;
        check_finite("burst_end", self.end)?;
        if !(self.ramp.is_finite() && self.ramp > 0.0) {
            return fail(
                "burst_ramp",
                format!("must be a positive duration, got {}", self.ramp),
            );
        }
        if self.factor != 1.0 && self.end < self.start + self.ramp {
            return fail(
                "burst_end",
                format!(
                    "{} s is before the burst has risen (burst_start {} s + burst_ramp {} s)",
                    self.end, self.start, self.ramp
                ),
            );
        }
        Ok(())
    }

    /// The largest gain over the run.
    fn peak(&self) -> f64 {
        self.factor.max(1.0)
    }
}

/// The presets of the `preset` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// The user's amplitude, frequency and phase parameters.
    Custom,
    /// Eq. (5.4), section 5.3.1.
    Eq54,
    /// Eq. (5.5), Remark 5.1: every DOF at the resonant frequency 0.2 Hz.
    Eq55,
}

impl Preset {
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Custom),
            1 => Some(Self::Eq54),
            2 => Some(Self::Eq55),
            _ => None,
        }
    }
}

const MM: f64 = 1e-3;

/// BaseMotion's amplitude parameter of each degree of freedom (surge, sway,
/// heave, roll, pitch, yaw).
pub const AMPLITUDE_NAMES: [&str; 6] = [
    "amplitude_p[1]",
    "amplitude_p[2]",
    "amplitude_p[3]",
    "amplitude_rpy[1]",
    "amplitude_rpy[2]",
    "amplitude_rpy[3]",
];

impl DeckMotion {
    /// One sinusoid per DOF.
    pub fn single(s: [Sinusoid; 6]) -> Self {
        Self {
            offset: [0.0; 6],
            components: s.map(|c| vec![c]),
            burst: Burst::default(),
        }
    }

    /// (5.4): mm and rad in the text, SI here.
    /// Checks the motion against what the deck can be: finite components
    /// (amplitude, frequency, phase) and offsets, and a pitch that never
    /// reaches 90 degrees, the gimbal lock of (2.13). Errors name the
    /// parameter as the BaseMotion modelDescription does.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.burst.validate()?;
        const OFFSET: [&str; 6] = [
            "offset_p[1]",
            "offset_p[2]",
            "offset_p[3]",
            "offset_rpy[1]",
            "offset_rpy[2]",
            "offset_rpy[3]",
        ];
        for k in 0..6 {
            check_finite(OFFSET[k], self.offset[k])?;
            for c in &self.components[k] {
                let finite = [c.amplitude, c.frequency, c.phase]
                    .iter()
                    .all(|x| x.is_finite());
                if !finite {
                    return fail(
                        AMPLITUDE_NAMES[k],
                        format!("amplitude, frequency and phase must be finite, got {c:?}"),
                    );
                }
            }
        }
        let pitch_bound = self.offset[4].abs()
            + self.burst.peak()
                * self.components[4]
                    .iter()
                    .map(|c| c.amplitude.abs())
                    .sum::<f64>();
        if pitch_bound >= FRAC_PI_2 {
            let name = if self.offset[4] != 0.0 {
                OFFSET[4]
            } else {
                AMPLITUDE_NAMES[4]
            };
            return fail(name, format!("offset and amplitudes of the pitch together reach {pitch_bound:.4} rad: 90 degrees or more is the gimbal-lock attitude of (2.13)"));
        }
        Ok(())
    }

    pub fn eq_5_4() -> Self {
        Self::single([
            Sinusoid::new(6.0 * MM, 0.2 * PI, PI / 1.1),
            Sinusoid::new(3.0 * MM, 0.02 * PI, PI / 3.0),
            Sinusoid::new(15.0 * MM, 0.2 * PI, -PI / 4.0),
            Sinusoid::new(2.0 * PI / 45.0, 0.24 * PI, -PI / 8.0),
            Sinusoid::new(3.0 * PI / 45.0, 0.4 * PI, -PI / 5.0),
            Sinusoid::new(PI / 180.0, 0.12 * PI, 0.0),
        ])
    }

    /// (5.5): every DOF at 0.4 pi rad/s (0.2 Hz), zero phase.
    pub fn eq_5_5() -> Self {
        let w = 0.4 * PI;
        Self::single([
            Sinusoid::new(6.0 * MM, w, 0.0),
            Sinusoid::new(3.0 * MM, w, 0.0),
            Sinusoid::new(15.0 * MM, w, 0.0),
            Sinusoid::new(2.0 * PI / 45.0, w, 0.0),
            Sinusoid::new(3.0 * PI / 45.0, w, 0.0),
            Sinusoid::new(PI / 180.0, w, 0.0),
        ])
    }

    fn dof(&self, k: usize, f: impl Fn(&Sinusoid) -> f64) -> f64 {
        self.components[k].iter().map(f).sum()
    }

    /// Pose, velocities and linear acceleration at time `t` (the burst's
    /// gain by the product rule: `(g s)' = g s' + g' s`).
    pub fn sample(&self, t: f64) -> DeckState {
        let (g, g1, g2) = self.burst.gain(t);
        let value = |k: usize| self.offset[k] + g * self.dof(k, |s| s.value(t));
        let rate = |k: usize| g * self.dof(k, |s| s.rate(t)) + g1 * self.dof(k, |s| s.value(t));
        let accel = |k: usize| {
            g * self.dof(k, |s| s.accel(t))
                + 2.0 * g1 * self.dof(k, |s| s.rate(t))
                + g2 * self.dof(k, |s| s.value(t))
        };
        let p = Vector3::new(value(0), value(1), value(2));
        let rpy = Vector3::new(value(3), value(4), value(5));
        let rpy_rate = Vector3::new(rate(3), rate(4), rate(5));
        DeckState {
            p,
            rpy,
            q: quat_from_euler(&rpy),
            v: Vector3::new(rate(0), rate(1), rate(2)),
            rpy_rate,
            w: world_rate_from_euler_rates(&rpy, &rpy_rate),
            a: Vector3::from_fn(|k, _| accel(k)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation_from_euler;

    #[test]
    fn eq_5_4_starts_tilted_as_notes_item_18_says() {
        let s = DeckMotion::eq_5_4().sample(0.0);
        assert!(
            (s.rpy.y.to_degrees() - (-7.05)).abs() < 0.05,
            "pitch {}",
            s.rpy.y.to_degrees()
        );
        assert!(
            (s.rpy.x.to_degrees() - (-3.06)).abs() < 0.05,
            "roll {}",
            s.rpy.x.to_degrees()
        );
    }

    #[test]
    fn velocities_match_finite_differences() {
        let mut m = DeckMotion::eq_5_4();
        let h = 1e-6;
        for i in 0..20 {
            let t = 0.73 * i as f64;
            check_rates(&m, t, h);
        }
        // With a burst, through its ramps (t from 2 to 12.2 s; off the
        // ramps' ends, where the jerk jumps and a central difference of
        // the velocity is first order).
        m.burst = Burst {
            factor: 4.0,
            start: 3.0,
            end: 9.0,
            ramp: 2.0,
        };
        for i in 0..30 {
            check_rates(&m, 2.01 + 0.35 * i as f64, h);
        }
    }

    /// The burst's gain: 1 before it, `factor` within it, 1 after it,
    /// continuous with its rate.
    #[test]
    fn the_burst_rises_holds_and_falls_back() {
        let b = Burst {
            factor: 4.0,
            start: 10.0,
            end: 30.0,
            ramp: 2.0,
        };
        assert_eq!(b.gain(9.0), (1.0, 0.0, 0.0));
        assert_eq!(b.gain(20.0), (4.0, 0.0, 0.0));
        assert_eq!(b.gain(33.0), (1.0, 0.0, 0.0));
        assert!((b.gain(11.0).0 - 2.5).abs() < 1e-12);
        assert!((b.gain(31.0).0 - 2.5).abs() < 1e-12);
        let e = 1e-9;
        for t in [10.0, 12.0, 30.0, 32.0] {
            let (l, r) = (b.gain(t - e), b.gain(t + e));
            assert!((l.0 - r.0).abs() < 1e-8 && (l.1 - r.1).abs() < 1e-7);
            assert!((l.2 - r.2).abs() < 1e-6);
        }
        let late = Burst { end: 11.0, ..b };
        assert!(late
            .validate()
            .unwrap_err()
            .to_string()
            .contains("burst_end"));
    }

    /// Central differences of the pose and velocity against the rates.
    fn check_rates(m: &DeckMotion, t: f64, h: f64) {
        let (a, b, c) = (m.sample(t - h), m.sample(t), m.sample(t + h));
        assert!(((c.p - a.p) / (2.0 * h) - b.v).norm() < 1e-8, "t = {t}");
        assert!(((c.v - a.v) / (2.0 * h) - b.a).norm() < 1e-8, "t = {t}");
        let rdot = (rotation_from_euler(&c.rpy) - rotation_from_euler(&a.rpy)) / (2.0 * h);
        let s = rdot * rotation_from_euler(&b.rpy).transpose();
        let w = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]);
        assert!((w - b.w).norm() < 1e-8, "t = {t}");
    }

    #[test]
    fn eq_5_5_is_at_the_resonant_frequency() {
        let m = DeckMotion::eq_5_5();
        let period = 1.0 / 0.2;
        let (a, b) = (m.sample(1.3), m.sample(1.3 + period));
        assert!((a.p - b.p).norm() < 1e-12 && (a.rpy - b.rpy).norm() < 1e-12);
    }
}
