//! The legs' encoders and the top platform's pose and twist a platform at
//! sea measures with them: each leg's length read by a linear encoder of a
//! given resolution (the reading rounded to whole counts) with white
//! Gaussian noise, and its extension rate with white noise of its own (a
//! rate from the actuator's own motor encoder, not a difference of counts);
//! noise drawn once per communication step, seeded and exactly
//! reproducible. The top's pose follows from the readings by forward
//! kinematics on the deck's pose as the controller receives it, and its
//! twist from the rates on the deck's twist (`stewart_core::physics::forward`).

use nalgebra::Vector3;
use stewart_core::math::rotation;
use stewart_core::params::{check_nonnegative, ParamError};
use stewart_core::physics::forward::{pose_from_lengths, twist_from_rates};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Pose, Twist};
use stewart_core::physics::sensor::{SensorNoise, CHANNELS};

/// The encoders' errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EncoderModel {
    /// One count of the length reading (m); 0: a continuous reading.
    pub resolution: f64,
    /// RMS of the length reading's noise (m).
    pub noise: f64,
    /// RMS of the rate reading's noise (m/s).
    pub rate_noise: f64,
    pub seed: u64,
}

/// The encoders' memory: the noise generator.
#[derive(Clone, Debug, PartialEq)]
pub struct EncoderState {
    pub noise: SensorNoise,
}

/// What the legs tell: the top's pose and world twist, and the readings
/// they came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegEstimate {
    pub pose: Pose,
    pub twist: Twist,
    pub lengths: [f64; 6],
    pub rates: [f64; 6],
}

impl EncoderModel {
    /// Ideal encoders: the true lengths and rates (a named option).
    pub fn ideal() -> Self {
        Self {
            resolution: 0.0,
            noise: 0.0,
            rate_noise: 0.0,
            seed: 1,
        }
    }

    /// Checks the errors; the names are the modelDescription's.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_nonnegative("encoder_resolution", self.resolution)?;
        check_nonnegative("encoder_noise", self.noise)?;
        check_nonnegative("encoder_rate_noise", self.rate_noise)
    }

    pub fn start(&self) -> EncoderState {
        let mut rms = [0.0; CHANNELS];
        rms[..6].fill(self.noise);
        rms[6..12].fill(self.rate_noise);
        EncoderState {
            // Unit power ratio (0 dB): the standard deviations are `rms`.
            noise: SensorNoise::new(0.0, rms, self.seed),
        }
    }

    fn noisy(&self) -> bool {
        self.noise > 0.0 || self.rate_noise > 0.0
    }

    /// The readings of the true `lengths` and `rates` at this step: this
    /// step's noise (the generator's next draw, not yet taken), the length
    /// rounded to whole counts.
    pub fn reading(
        &self,
        s: &EncoderState,
        lengths: &[f64; 6],
        rates: &[f64; 6],
    ) -> ([f64; 6], [f64; 6]) {
        let noise = if self.noisy() {
            s.noise.clone().sample()
        } else {
            [0.0; CHANNELS]
        };
        let count = |l: f64| {
            if self.resolution > 0.0 {
                (l / self.resolution).round() * self.resolution
            } else {
                l
            }
        };
        (
            std::array::from_fn(|i| count(lengths[i] + noise[i])),
            std::array::from_fn(|i| rates[i] + noise[6 + i]),
        )
    }

    /// The step's end: the next noise drawn.
    pub fn advance(&self, s: &mut EncoderState) {
        if self.noisy() {
            s.noise.sample();
        }
    }

    /// The top's pose and twist from this step's readings of the true
    /// `lengths` and `rates`, on the deck at `base` moving with
    /// `base_twist`; Newton starts from `guess`. An error names the inputs.
    #[allow(clippy::too_many_arguments)]
    pub fn estimate(
        &self,
        s: &EncoderState,
        geometry: &Geometry,
        base: &Pose,
        base_twist: &Twist,
        lengths: &[f64; 6],
        rates: &[f64; 6],
        guess: &Pose,
    ) -> Result<LegEstimate, String> {
        let (lengths, rates) = self.reading(s, lengths, rates);
        let named = |e: stewart_core::physics::forward::ForwardError| {
            format!("inputs 'leg_length' with 'base_p'/'base_rpy': {e}")
        };
        // Near a singular stance six readings rounded to counts may fit no
        // pose closer than about a count: Newton's best fit is taken there.
        let pose = pose_from_lengths(geometry, base, &lengths, guess, self.resolution)
            .map_err(named)?
            .pose;
        let twist = twist_from_rates(geometry, &pose, base, base_twist, &rates).map_err(named)?;
        Ok(LegEstimate {
            pose,
            twist,
            lengths,
            rates,
        })
    }
}

impl LegEstimate {
    /// The body-frame angular velocity of the estimate.
    pub fn body_rate(&self) -> Vector3<f64> {
        rotation(&self.pose.q).transpose() * self.twist.w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use stewart_core::math::{quat_from_euler, quat_identity};
    use stewart_core::physics::geometry::JointLayout;
    use stewart_core::physics::kinematics::Legs;

    fn geometry() -> Geometry {
        use std::f64::consts::PI;
        Geometry::new(0.125, 0.2, PI / 2.0, PI / 4.0, JointLayout::Symmetric)
    }

    fn moments(x: &[f64]) -> (f64, f64) {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, var.sqrt())
    }

    #[test]
    fn the_readings_have_the_stated_noise_and_counts() {
        let m = EncoderModel {
            resolution: 0.0,
            noise: 2e-5,
            rate_noise: 1e-3,
            seed: 7,
        };
        let mut s = m.start();
        let (l, r) = ([0.2; 6], [0.01; 6]);
        let mut dl = Vec::new();
        let mut dr = Vec::new();
        for _ in 0..20_000 {
            let (a, b) = m.reading(&s, &l, &r);
            // A read does not draw: the same step reads the same.
            assert_eq!(m.reading(&s, &l, &r), (a, b));
            dl.push(a[2] - 0.2);
            dr.push(b[4] - 0.01);
            m.advance(&mut s);
        }
        let ((ml, sl), (mr, sr)) = (moments(&dl), moments(&dr));
        assert!(ml.abs() < 4.0 * 2e-5 / (20_000f64).sqrt(), "{ml}");
        assert!((sl / 2e-5 - 1.0).abs() < 0.03, "{sl}");
        assert!(mr.abs() < 4.0 * 1e-3 / (20_000f64).sqrt(), "{mr}");
        assert!((sr / 1e-3 - 1.0).abs() < 0.03, "{sr}");
        // Counts: a reading is a whole number of them, within half a count.
        let counted = EncoderModel {
            resolution: 1e-5,
            ..EncoderModel::ideal()
        };
        let (a, _) = counted.reading(&counted.start(), &[0.123_456_78; 6], &[0.0; 6]);
        assert!((a[0] / 1e-5 - (a[0] / 1e-5).round()).abs() < 1e-6);
        assert!((a[0] - 0.123_456_78).abs() <= 0.5e-5);
        assert!(EncoderModel {
            noise: -1.0,
            ..EncoderModel::ideal()
        }
        .validate()
        .is_err());
    }

    #[test]
    fn ideal_encoders_give_the_true_pose_and_twist_back() {
        let g = geometry();
        let base = Pose {
            p: Vector3::new(0.01, 0.0, -0.02),
            q: quat_from_euler(&Vector3::new(0.05, -0.03, 0.2)),
        };
        let top = Pose {
            p: base.p + rotation(&base.q) * Vector3::new(0.002, -0.001, 0.183),
            q: stewart_core::math::quat_mul(
                &base.q,
                &quat_from_euler(&Vector3::new(-0.01, 0.02, 0.0)),
            ),
        };
        let (t_top, t_base) = (
            Twist {
                v: Vector3::new(0.01, -0.02, 0.03),
                w: Vector3::new(0.1, 0.0, -0.05),
            },
            Twist {
                v: Vector3::new(0.0, 0.1, -0.05),
                w: Vector3::new(-0.02, 0.04, 0.01),
            },
        );
        let legs = Legs::new(&g, &top, &base);
        let rates: [f64; 6] = legs.rates(&t_top, &t_base).into();
        let m = EncoderModel::ideal();
        let guess = Pose {
            p: base.p + rotation(&base.q) * Vector3::new(0.0, 0.0, 0.18),
            q: quat_identity(),
        };
        let e = m
            .estimate(&m.start(), &g, &base, &t_base, &legs.length, &rates, &guess)
            .unwrap();
        assert!((e.pose.p - top.p).norm() < 1e-12);
        assert!((e.twist.v - t_top.v).norm() < 1e-12 && (e.twist.w - t_top.w).norm() < 1e-12);
        let broken = m.estimate(&m.start(), &g, &base, &t_base, &[0.0; 6], &rates, &guess);
        assert!(broken.unwrap_err().starts_with("inputs 'leg_length'"));
    }
}
