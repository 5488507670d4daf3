//! The sensor suites a scenario names (`sensors = "..."`), declared once
//! and set on the controller before its own `[controller]` table (which may
//! then change one of them):
//!
//! - `"ideal"` (the default): the controller reads the top platform's true
//!   pose and twist and the deck's exact pose and twist, as in the
//!   dissertation's laboratory. A figure of the control law.
//! - `"marine"`: what a platform at sea has. Leg encoders (1 um counts, rate
//!   noise 1e-4 m/s) with forward kinematics on the deck pose of a motion
//!   reference unit of the Kongsberg MRU 5 class (roll and pitch 0.02 deg,
//!   heave 5 cm or 5 %, docs/controller.md), heading to 0.1 deg, surge and
//!   sway to 5 cm, all coloured with a 10 s correlation time; its velocity
//!   noise 0.01 m/s and 0.02 deg/s with a 5 ms latency, which the
//!   feedforward's lead takes back. Lengths, times and velocities are
//!   Froude-scaled to the ship's scale (angles are kept); the encoders are
//!   the platform's own and keep their figures at every scale.

/// One controller setting of a suite (the scenario turns it into its own
/// value type, so this module depends on no other of the master).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Setting {
    Real(f64),
    Integer(i32),
}

/// A scenario's sensors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Sensors {
    #[default]
    Ideal,
    Marine,
}

impl Sensors {
    pub fn parse(v: Option<&toml::Value>) -> Result<Self, String> {
        match v.map(|v| v.as_str()) {
            None | Some(Some("ideal")) => Ok(Self::Ideal),
            Some(Some("marine")) => Ok(Self::Marine),
            _ => Err(format!(
                "sensors must be \"ideal\" or \"marine\", got {}",
                v.map(|v| v.to_string()).unwrap_or_default()
            )),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Ideal => "ideal",
            Self::Marine => "marine",
        }
    }

    /// The controller's settings of this suite at Froude scale `scale`
    /// (1: full scale) for a communication step `step` (the latency is a
    /// whole number of steps).
    pub fn controller_settings(self, scale: f64, step: f64) -> Vec<(String, Setting)> {
        if self == Self::Ideal {
            return Vec::new();
        }
        let (length, time) = (1.0 / scale, 1.0 / scale.sqrt());
        let velocity = length / time;
        let latency = ((0.005 * time / step).round().max(1.0)) * step;
        let deg = std::f64::consts::PI / 180.0;
        let real = |n: &str, x: f64| (n.to_string(), Setting::Real(x));
        let mut out = vec![
            ("measurement".to_string(), Setting::Integer(1)),
            real("encoder_resolution", 1e-6),
            real("encoder_rate_noise", 1e-4),
            real("mru_error_time", 10.0 * time),
            real("mru_position_gain_error[3]", 0.05),
            real("mru_attitude_noise[1]", 0.02 * deg),
            real("mru_attitude_noise[2]", 0.02 * deg),
            real("mru_attitude_noise[3]", 0.1 * deg),
            real("mru_noise_v", 0.01 * velocity),
            real("mru_noise_w", 0.02 * deg / time),
            real("mru_latency", latency),
            real("feedforward_lead", latency),
        ];
        for k in 1..=3 {
            out.push(real(&format!("mru_position_noise[{k}]"), 0.05 * length));
        }
        out
    }

    /// The sensing floor this suite predicts for a top platform `height`
    /// above the deck's origin, at Froude scale `scale`: with the deck still
    /// and the loop holding its estimate at the reference, the top is off
    /// by the motion reference unit's pose error, which is slow (its
    /// correlation time) against the loop. RMS position (m): the unit's
    /// position errors and its roll and pitch errors over the lever
    /// `height`, `sqrt(sum s_p^2 + height^2 (s_roll^2 + s_pitch^2))`; RMS
    /// attitude (rad): `sqrt(s_roll^2 + s_pitch^2 + s_yaw^2)`. The
    /// encoders' counts and noise (a micrometre) and the twist's noise are
    /// left out. None for ideal sensors.
    pub fn predicted_floor(self, scale: f64, step: f64, height: f64) -> Option<(f64, f64)> {
        if self == Self::Ideal {
            return None;
        }
        let settings = self.controller_settings(scale, step);
        let real = |name: String| match settings.iter().find(|(n, _)| *n == name) {
            Some((_, Setting::Real(x))) => *x,
            _ => 0.0,
        };
        let sum = |base: &str, axes: &[usize]| -> f64 {
            axes.iter()
                .map(|k| real(format!("{base}[{k}]")).powi(2))
                .sum()
        };
        let tilt = sum("mru_attitude_noise", &[1, 2]);
        let position = sum("mru_position_noise", &[1, 2, 3]) + height * height * tilt;
        let attitude = tilt + sum("mru_attitude_noise", &[3]);
        Some((position.sqrt(), attitude.sqrt()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(settings: &[(String, Setting)], name: &str) -> f64 {
        match settings.iter().find(|(n, _)| n == name) {
            Some((_, Setting::Real(x))) => *x,
            other => panic!("{name}: {other:?}"),
        }
    }

    #[test]
    fn the_marine_suite_scales_as_froude_does_and_every_name_is_the_controllers() {
        let full = Sensors::Marine.controller_settings(1.0, 0.005);
        let lab = Sensors::Marine.controller_settings(25.0, 0.001);
        assert_eq!(real(&full, "mru_position_noise[3]"), 0.05);
        assert!((real(&lab, "mru_position_noise[3]") - 0.002).abs() < 1e-15);
        assert!((real(&lab, "mru_error_time") - 2.0).abs() < 1e-12);
        assert!((real(&lab, "mru_noise_v") - 0.002).abs() < 1e-15);
        assert_eq!(
            real(&lab, "mru_attitude_noise[1]"),
            real(&full, "mru_attitude_noise[1]")
        );
        assert!((real(&lab, "mru_noise_w") / real(&full, "mru_noise_w") - 5.0).abs() < 1e-12);
        assert!((real(&lab, "mru_latency") - 0.001).abs() < 1e-15);
        assert!((real(&full, "mru_latency") - 0.005).abs() < 1e-15);
        for (name, _) in &full {
            let var = crate::stewart_controller::INFO.named(name);
            assert!(var.is_some(), "{name} is no controller variable");
        }
        assert!(Sensors::Ideal.controller_settings(25.0, 0.001).is_empty());
        assert!(Sensors::parse(Some(&toml::Value::String("perfect".into()))).is_err());
    }
}
