//! The envelope of plants the robust design holds for: the leg friction's
//! spread, the payload the platform may carry and the actuators' lag
//! (docs/controller.md, "The robust design"). A design input, checked here;
//! the design that holds over it is [`super::robust`].

use stewart_core::params::{check_nonnegative, fail, ParamError};

/// The plants the robust design holds for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Envelope {
    /// Lowest and highest leg friction, as shares of the design friction.
    pub friction: (f64, f64),
    /// Heaviest payload (kg).
    pub payload_mass: f64,
    /// Farthest the payload's centre of mass may be from the platform's
    /// z axis (m).
    pub payload_offset_horizontal: f64,
    /// Farthest it may be above or below the platform's centre (m).
    pub payload_offset_vertical: f64,
    /// Largest principal inertia of the payload about its own centre (kg m^2).
    pub payload_inertia: f64,
    /// Longest actuator force lag (s).
    pub lag: f64,
}

impl Envelope {
    /// The reference envelope on the lab platform: 10 to 150 N s/m at the
    /// design friction of 50, up to 4 kg at the offsets of 5.3.2 (20 mm off
    /// the axis, 30 mm up), lag up to 20 ms.
    pub fn reference() -> Self {
        Self {
            friction: (0.2, 3.0),
            payload_mass: 4.0,
            payload_offset_horizontal: 0.02,
            payload_offset_vertical: 0.03,
            payload_inertia: 3e-4,
            lag: 0.02,
        }
    }
}

impl Envelope {
    /// Checks the envelope's own numbers, named as the modelDescription does.
    pub fn validate(&self) -> Result<(), ParamError> {
        let (lo, hi) = self.friction;
        if !(lo.is_finite() && lo > 0.0 && lo <= 1.0) {
            return fail(
                "envelope_friction_min",
                format!("must be in (0, 1] (a share of design_friction), got {lo}"),
            );
        }
        if !(hi.is_finite() && hi >= 1.0) {
            return fail(
                "envelope_friction_max",
                format!("must be at least 1 (a share of design_friction), got {hi}"),
            );
        }
        check_nonnegative("envelope_payload_m", self.payload_mass)?;
        check_nonnegative("envelope_payload_rh", self.payload_offset_horizontal)?;
        check_nonnegative("envelope_payload_rz", self.payload_offset_vertical)?;
        check_nonnegative("envelope_payload_I", self.payload_inertia)?;
        check_nonnegative("envelope_lag", self.lag)
    }

    /// The largest inertia the payload adds about the platform's body axes
    /// through its centre (parallel axes, `m d^2 + I_p`, `d` the distance
    /// from the axis): `m (r_h^2 + r_z^2) + I_p` about x and y, `m r_h^2 +
    /// I_p` about z.
    pub fn added_inertia(&self) -> [f64; 3] {
        let (h, v) = (
            self.payload_offset_horizontal.powi(2),
            self.payload_offset_vertical.powi(2),
        );
        let m = self.payload_mass;
        [m * (h + v), m * (h + v), m * h].map(|i| i + self.payload_inertia)
    }
}
