//! The motion reference unit's errors on the deck twist the feedforward
//! acts on: a constant bias, white Gaussian noise drawn once per
//! communication step, and a latency of whole communication steps. The
//! unit sits at the controller's deck inputs (`base_v`, `base_w`), so any
//! deck source (BaseMotion, ShipDeck, a user's ship model) gets the same
//! sensor; with every error at 0 (the default) the inputs pass unchanged.
//! Seeded and exactly reproducible; its state (the delay line and the
//! generator's) is saved with the controller's.

use nalgebra::Vector6;
use std::collections::VecDeque;
use stewart_core::params::{check_finite, check_nonnegative, ParamError};
use stewart_core::physics::kinematics::Twist;
use stewart_core::physics::sensor::{SensorNoise, CHANNELS};

/// The unit's errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MruModel {
    /// RMS of the velocity noise, each world axis (m/s).
    pub noise_v: f64,
    /// RMS of the angular velocity noise, each world axis (rad/s).
    pub noise_w: f64,
    /// Constant offsets of `[v; w]` (m/s, rad/s).
    pub bias: Vector6<f64>,
    /// Latency in communication steps.
    pub latency_steps: usize,
    pub seed: u64,
    /// How far ahead the controller extrapolates the unit's reading (s),
    /// along the slope of its readings over the last step, to take back the
    /// unit's latency; 0: none. A Jacobi master's exchange is taken back by
    /// the measurement's age ([`Self::reading_ahead`]).
    /// The slope is the one between the last two steps' readings, so a
    /// Jacobi master (which reads the outputs before it sets the new
    /// inputs) gets it as well as an ordered one.
    pub lead: f64,
}

impl MruModel {
    /// The ideal unit: the true twist, no latency (a named option; a unit at
    /// sea has noise, bias and latency).
    pub fn ideal() -> Self {
        Self {
            noise_v: 0.0,
            noise_w: 0.0,
            bias: Vector6::zeros(),
            latency_steps: 0,
            seed: 1,
            lead: 0.0,
        }
    }
}

/// The unit's memory: the last `latency_steps` true twists (oldest first)
/// and the noise generator; and, for the lead, the reading at the last
/// step, the slope of the readings over it and its length (0 before the
/// first step).
#[derive(Clone, Debug, PartialEq)]
pub struct MruState {
    pub history: VecDeque<Vector6<f64>>,
    pub noise: SensorNoise,
    pub previous: Vector6<f64>,
    pub slope: Vector6<f64>,
    pub step: f64,
}

/// Longest latency, in communication steps, a unit keeps.
pub const MAX_LATENCY_STEPS: usize = 100_000;

impl MruModel {
    /// Checks the errors; the names are the modelDescription's.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_nonnegative("mru_noise_v", self.noise_v)?;
        check_nonnegative("mru_noise_w", self.noise_w)?;
        check_nonnegative("feedforward_lead", self.lead)?;
        for (k, b) in self.bias.iter().enumerate() {
            check_finite(if k < 3 { "mru_bias_v" } else { "mru_bias_w" }, *b)?;
        }
        if self.latency_steps > MAX_LATENCY_STEPS {
            return stewart_core::params::fail(
                "mru_latency",
                format!(
                    "{} communication steps is beyond the {MAX_LATENCY_STEPS} the unit keeps",
                    self.latency_steps
                ),
            );
        }
        Ok(())
    }

    pub fn start(&self) -> MruState {
        let mut rms = [0.0; CHANNELS];
        rms[..3].fill(self.noise_v);
        rms[3..6].fill(self.noise_w);
        MruState {
            history: VecDeque::new(),
            // Unit power ratio (0 dB): the standard deviations are `rms`.
            noise: SensorNoise::new(0.0, rms, self.seed),
            previous: Vector6::zeros(),
            slope: Vector6::zeros(),
            step: 0.0,
        }
    }

    /// What the unit reports at this step, the deck's true twist being
    /// `now`: the twist `latency_steps` steps ago (the oldest one kept
    /// until that many have passed), plus bias and this step's noise.
    pub fn reading(&self, s: &MruState, now: &Twist) -> Twist {
        self.reading_ahead(s, now, 0.0)
    }

    /// [`Self::reading`] extrapolated `ahead` (s) further than the lead: a
    /// reading that is `ahead` old when the command it feeds starts to act
    /// ([`super::signals::Measurement::age`]).
    pub fn reading_ahead(&self, s: &MruState, now: &Twist, ahead: f64) -> Twist {
        let x = self.raw(s, now) + s.slope * (self.lead + ahead);
        Twist {
            v: x.fixed_rows::<3>(0).into(),
            w: x.fixed_rows::<3>(3).into(),
        }
    }

    /// The unit's own reading, before the controller's lead.
    fn raw(&self, s: &MruState, now: &Twist) -> Vector6<f64> {
        let now = now.as_vector6();
        let delayed = match (self.latency_steps, s.history.front()) {
            (0, _) | (_, None) => now,
            (_, Some(old)) => *old,
        };
        delayed + self.bias + self.noise_of_step(s)
    }

    /// The step's end (a step of `h`): the slope since the last reading
    /// and this reading kept for the lead, `now` into the delay line, the
    /// next noise drawn.
    pub fn advance(&self, s: &mut MruState, now: &Twist, h: f64) {
        let r = self.raw(s, now);
        if s.step > 0.0 {
            s.slope = (r - s.previous) / h;
        }
        s.previous = r;
        s.step = h;
        if self.latency_steps > 0 {
            s.history.push_back(now.as_vector6());
            if s.history.len() > self.latency_steps {
                s.history.pop_front();
            }
        }
        if self.noisy() {
            s.noise.sample();
        }
    }

    /// Whether the unit adds noise at all: a noise-free unit draws nothing
    /// (its generator then stays where it started, and nothing reads it).
    fn noisy(&self) -> bool {
        self.noise_v > 0.0 || self.noise_w > 0.0
    }

    /// This step's noise: the generator's next draw, not yet taken.
    fn noise_of_step(&self, s: &MruState) -> Vector6<f64> {
        if !self.noisy() {
            return Vector6::zeros();
        }
        let noise = s.noise.clone().sample();
        Vector6::from_fn(|i, _| noise[i])
    }

    /// Whether a restored state is one this unit can hold.
    pub fn check(&self, s: &MruState) -> Result<(), String> {
        if s.history.len() > self.latency_steps {
            return Err(format!(
                "the motion reference unit's delay line holds {} twists, its latency is {} steps",
                s.history.len(),
                self.latency_steps
            ));
        }
        if !(s.step.is_finite() && s.step >= 0.0) {
            return Err(format!(
                "the motion reference unit's step {} is not a duration",
                s.step
            ));
        }
        let numbers = s.history.iter().chain([&s.previous, &s.slope]);
        if numbers
            .into_iter()
            .any(|x| x.iter().any(|v| !v.is_finite()))
        {
            return Err("the motion reference unit's delay line has a non-finite number".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn twist(k: usize) -> Twist {
        let x = k as f64;
        Twist {
            v: Vector3::new(x, 2.0 * x, -x),
            w: Vector3::new(0.1 * x, 0.0, 1.0),
        }
    }

    /// The ideal unit passes the twist; a latency of 3 steps reports the
    /// twist of 3 steps before (the first one until then); the bias adds.
    #[test]
    fn latency_and_bias_are_exact() {
        let ideal = MruModel::ideal();
        let s = ideal.start();
        assert_eq!(ideal.reading(&s, &twist(7)), twist(7));
        let unit = MruModel {
            latency_steps: 3,
            bias: Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, -0.01),
            ..MruModel::ideal()
        };
        let mut s = unit.start();
        for k in 0..10 {
            let r = unit.reading(&s, &twist(k));
            let expected = twist(k.saturating_sub(3)).as_vector6() + unit.bias;
            assert_eq!(r.as_vector6(), expected, "step {k}");
            unit.advance(&mut s, &twist(k), 1e-3);
        }
        assert!(unit.check(&s).is_ok());
        let mut long = s.clone();
        long.history.push_back(Vector6::zeros());
        assert!(unit.check(&long).unwrap_err().contains("holds 4"));
    }

    /// The noise has the stated RMS per axis, a reading does not change the
    /// state (the command may be evaluated many times per step), and the
    /// same seed gives the same sequence.
    #[test]
    fn noise_has_its_rms_and_reading_is_pure() {
        let unit = MruModel {
            noise_v: 2e-3,
            noise_w: 1e-3,
            ..MruModel::ideal()
        };
        let mut s = unit.start();
        let still = Twist::default();
        let n = 40_000;
        let mut power = Vector6::zeros();
        for _ in 0..n {
            let r = unit.reading(&s, &still).as_vector6();
            assert_eq!(unit.reading(&s, &still).as_vector6(), r);
            power += r.component_mul(&r) / n as f64;
            unit.advance(&mut s, &still, 1e-3);
        }
        for (k, p) in power.iter().enumerate() {
            let target = if k < 3 { unit.noise_v } else { unit.noise_w };
            assert!(
                (p.sqrt() / target - 1.0).abs() < 0.03,
                "axis {k}: {}",
                p.sqrt()
            );
        }
        let mut again = unit.start();
        for _ in 0..n {
            unit.advance(&mut again, &still, 1e-3);
        }
        assert_eq!(again, s);
    }

    /// The lead takes back a latency exactly for a twist that changes
    /// linearly: 4 steps late, 4 steps of lead.
    #[test]
    fn the_lead_takes_back_a_latency_of_a_ramp() {
        let h = 1e-3;
        let unit = MruModel {
            latency_steps: 4,
            lead: 4.0 * h,
            ..MruModel::ideal()
        };
        let mut s = unit.start();
        for k in 0..20 {
            let r = unit.reading(&s, &twist(k));
            if k >= 6 {
                let e = (r.as_vector6() - twist(k).as_vector6()).norm();
                assert!(e < 1e-9, "step {k}: {e}");
            }
            unit.advance(&mut s, &twist(k), h);
        }
    }

    /// A reading one step old when its command acts (a Jacobi master's)
    /// is extrapolated over that step too: on a ramp read one step late by
    /// an ideal unit, exactly the twist of the step the command acts at.
    #[test]
    fn a_reading_is_extrapolated_over_its_age() {
        let h = 1e-3;
        let unit = MruModel::ideal();
        let mut s = unit.start();
        for k in 1..20 {
            // The reading of step k - 1, advanced by then, acts at step k.
            unit.advance(&mut s, &twist(k - 1), h);
            let r = unit.reading_ahead(&s, &twist(k - 1), h);
            if k >= 2 {
                let e = (r.as_vector6() - twist(k).as_vector6()).norm();
                assert!(e < 1e-9, "step {k}: {e}");
            }
        }
    }

    #[test]
    fn bad_errors_are_named() {
        let unit = MruModel {
            noise_w: -1.0,
            ..MruModel::ideal()
        };
        assert!(unit
            .validate()
            .unwrap_err()
            .to_string()
            .contains("mru_noise_w"));
        let unit = MruModel {
            bias: Vector6::new(0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0),
            ..MruModel::ideal()
        };
        assert!(unit
            .validate()
            .unwrap_err()
            .to_string()
            .contains("mru_bias_v"));
    }
}
