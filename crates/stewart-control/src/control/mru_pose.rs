//! The motion reference unit's errors on the deck pose the controller
//! receives (`base_p`, `base_rpy`), per degree of freedom: a gain error on
//! each translation (a heave of 1 m read as 1.05 m: the "5 %" of a marine
//! MRU's heave figure) and a coloured error on each translation and angle
//! of a given RMS and correlation time `T` (the slowly wandering error of
//! an inertial unit's integrated heave and of its attitude filter, not
//! white noise a loop would average away).
//!
//! The error is smooth, as a unit's filtered output is: a first-order
//! Gauss-Markov process (`T`, RMS `sqrt(2)` sigma) passed through a
//! first-order lag of the same `T`, whose output has RMS sigma and a rate
//! of RMS sigma / `T` (5 mm/s for 5 cm over 10 s, within a marine unit's
//! velocity figure). A first-order process alone would jump by `sigma
//! sqrt(2 h / T)` every step `h` (63 um per millisecond for 2 mm over 2
//! s): a rate of several centimetres per second no unit shows, which the
//! loop followed and shook the top's attitude with.
//! With every error at 0 (the default) the inputs pass unchanged. Seeded
//! and exactly reproducible; the errors now and the generator are saved
//! with the controller's state.

use nalgebra::{Vector3, Vector6};
use stewart_core::math::{euler_from_quat, quat_from_euler};
use stewart_core::params::{check_nonnegative, check_positive, fail, ParamError};
use stewart_core::physics::kinematics::Pose;
use stewart_core::physics::sensor::{SensorNoise, CHANNELS};

/// The unit's pose errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MruPoseModel {
    /// RMS of the coloured error of each translation, world x, y, z (m).
    pub position_noise: Vector3<f64>,
    /// Gain error of each translation (1 + gain times the true value).
    pub position_gain_error: Vector3<f64>,
    /// RMS of the coloured error of roll, pitch and yaw (rad).
    pub attitude_noise: Vector3<f64>,
    /// Correlation time of the coloured errors (s).
    pub correlation_time: f64,
    pub seed: u64,
}

/// The unit's memory: the coloured errors now (x, y, z, roll, pitch, yaw),
/// the first-order process each is the lag of, and the generator of their
/// driving noise.
#[derive(Clone, Debug, PartialEq)]
pub struct MruPoseState {
    pub error: Vector6<f64>,
    pub drive: Vector6<f64>,
    pub noise: SensorNoise,
}

impl MruPoseModel {
    /// The ideal unit: the true deck pose (a named option).
    pub fn ideal() -> Self {
        Self {
            position_noise: Vector3::zeros(),
            position_gain_error: Vector3::zeros(),
            attitude_noise: Vector3::zeros(),
            correlation_time: 10.0,
            seed: 1,
        }
    }

    /// Checks the errors; the names are the modelDescription's.
    pub fn validate(&self) -> Result<(), ParamError> {
        for x in self.position_noise.iter() {
            check_nonnegative("mru_position_noise", *x)?;
        }
        for x in self.attitude_noise.iter() {
            check_nonnegative("mru_attitude_noise", *x)?;
        }
        if let Some(g) = self
            .position_gain_error
            .iter()
            .find(|g| g.is_nan() || g.abs() > 0.5)
        {
            return fail(
                "mru_position_gain_error",
                format!("must lie within [-0.5, 0.5], got {g}"),
            );
        }
        check_positive("mru_error_time", self.correlation_time)
    }

    fn rms(&self) -> Vector6<f64> {
        let (p, a) = (self.position_noise, self.attitude_noise);
        Vector6::new(p.x, p.y, p.z, a.x, a.y, a.z)
    }

    /// The errors at the start: drawn from their stationary distribution
    /// (a unit that has been running), so a run has no start-up transient.
    /// In the stationary cascade the error has variance sigma^2, the
    /// process it lags 2 sigma^2, and the two a covariance of sigma^2: the
    /// process is the error plus an independent part of RMS sigma.
    pub fn start(&self) -> MruPoseState {
        let mut noise = SensorNoise::new(0.0, [1.0; CHANNELS], self.seed ^ 0x6d72_755f_706f_7365);
        let draw = noise.sample();
        let rms = self.rms();
        let error = Vector6::from_fn(|i, _| rms[i] * draw[i]);
        MruPoseState {
            error,
            drive: Vector6::from_fn(|i, _| error[i] + rms[i] * draw[6 + i]),
            noise,
        }
    }

    /// What the unit reports of the true deck pose `deck`.
    pub fn reading(&self, s: &MruPoseState, deck: &Pose) -> Pose {
        if *self == Self::ideal() {
            return *deck;
        }
        let gain = Vector3::from_fn(|i, _| 1.0 + self.position_gain_error[i]);
        let p = deck.p.component_mul(&gain) + s.error.fixed_rows::<3>(0);
        let rpy = euler_from_quat(&deck.q) + s.error.fixed_rows::<3>(3);
        Pose {
            p,
            q: quat_from_euler(&rpy),
        }
    }

    /// The step's end (a step of `h`), with `a = exp(-h / T)`: each error
    /// lags its process over the step, `e <- a e + (1 - a) d` (the process
    /// held over the step), and the process moves on, `d <- a d + sqrt(1 -
    /// a^2) sqrt(2) sigma n`, which keeps its RMS at `sqrt(2)` sigma.
    pub fn advance(&self, s: &mut MruPoseState, h: f64) {
        let rms = self.rms();
        if rms.iter().all(|x| *x == 0.0) {
            return;
        }
        let a = (-h / self.correlation_time).exp();
        let drive = (1.0 - a * a).sqrt() * std::f64::consts::SQRT_2;
        let n = s.noise.sample();
        for i in 0..6 {
            s.error[i] = a * s.error[i] + (1.0 - a) * s.drive[i];
            s.drive[i] = a * s.drive[i] + drive * rms[i] * n[i];
        }
    }

    /// Whether a restored state is one this unit can hold: finite errors,
    /// none beyond ten of its RMS (a Gauss-Markov error that far out has
    /// a probability below 1e-22).
    pub fn check(&self, s: &MruPoseState) -> Result<(), String> {
        let rms = self.rms();
        for i in 0..6 {
            for (what, e, sigma) in [
                ("pose error", s.error[i], rms[i]),
                (
                    "pose error's driving process",
                    s.drive[i],
                    std::f64::consts::SQRT_2 * rms[i],
                ),
            ] {
                if !e.is_finite() || e.abs() > 10.0 * sigma + f64::MIN_POSITIVE {
                    return Err(format!(
                        "the motion reference unit's {what} {i} is {e}, beyond ten times its RMS {sigma}"
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use stewart_core::math::quat_identity;

    fn unit() -> MruPoseModel {
        MruPoseModel {
            position_noise: Vector3::new(0.0, 0.001, 0.002),
            position_gain_error: Vector3::new(0.0, 0.0, 0.05),
            attitude_noise: Vector3::new(3.5e-4, 3.5e-4, 1.7e-3),
            correlation_time: 2.0,
            seed: 3,
        }
    }

    #[test]
    fn the_coloured_errors_have_their_rms_and_correlation_time() {
        let m = unit();
        let mut s = m.start();
        let h = 0.01;
        let n = 400_000;
        let mut heave = Vec::with_capacity(n);
        for _ in 0..n {
            heave.push(s.error[2]);
            m.advance(&mut s, h);
        }
        let mean = heave.iter().sum::<f64>() / n as f64;
        let var = heave.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // 4000 s over a 2 s correlation time: about 1000 independent
        // samples, so the RMS is good to a few percent.
        assert!((var.sqrt() / 0.002 - 1.0).abs() < 0.08, "{}", var.sqrt());
        // The lag of a first-order process through a first-order lag of
        // the same T: autocorrelation (1 + tau / T) exp(-tau / T), 2 / e at
        // tau = T.
        let lag = (2.0 / h) as usize;
        let c: f64 = heave[..n - lag]
            .iter()
            .zip(&heave[lag..])
            .map(|(a, b)| (a - mean) * (b - mean))
            .sum::<f64>()
            / (n - lag) as f64;
        assert!(
            (c / var - 2.0 * (-1.0f64).exp()).abs() < 0.08,
            "{}",
            c / var
        );
        // Smooth: its rate has RMS sigma / T (1 mm/s), and a step moves it
        // by about that times the step, not by sigma sqrt(2 h / T).
        let rate: Vec<f64> = heave.windows(2).map(|w| (w[1] - w[0]) / h).collect();
        let rate_rms = (rate.iter().map(|r| r * r).sum::<f64>() / rate.len() as f64).sqrt();
        assert!((rate_rms / (0.002 / 2.0) - 1.0).abs() < 0.08, "{rate_rms}");
    }

    #[test]
    fn the_reading_carries_the_gain_and_the_errors_and_an_ideal_unit_none() {
        let m = unit();
        let s = m.start();
        let deck = Pose {
            p: Vector3::new(0.1, 0.2, 1.0),
            q: quat_identity(),
        };
        let r = m.reading(&s, &deck);
        assert!((r.p.z - (1.05 + s.error[2])).abs() < 1e-15);
        assert!((r.p.x - 0.1).abs() < 1e-15, "no error on x");
        let rpy = euler_from_quat(&r.q);
        assert!((rpy - s.error.fixed_rows::<3>(3)).norm() < 1e-12);
        let ideal = MruPoseModel::ideal();
        assert_eq!(ideal.reading(&ideal.start(), &deck), deck);
        let mut wild = s.clone();
        wild.error[5] = 1.0;
        assert!(m.check(&wild).is_err() && m.check(&s).is_ok());
        let bad = MruPoseModel {
            position_gain_error: Vector3::new(0.0, 0.0, 0.7),
            ..m
        };
        assert!(bad.validate().is_err());
    }
}
