//! Linear actuator model: commanded force with saturation and an optional
//! first-order lag, viscous friction on the extension rate, and end stops.
//!
//! The dissertation treats actuator dynamics as a perturbation (footnote 4 of
//! section 3.3.1). Here they are part of the plant: leg friction is the path by
//! which deck motion reaches a force-controlled platform.

/// Actuator parameters shared by the six legs.
#[derive(Clone, Debug, PartialEq)]
pub struct ActuatorParams {
    /// Time constant of the force lag (s); 0 means the force follows the command.
    pub lag: f64,
    /// Viscous friction on the leg extension rate (N s/m).
    pub friction: f64,
    /// Shortest and longest leg length (m): the end stops.
    pub stroke_min: f64,
    pub stroke_max: f64,
    /// End-stop spring (N/m) and damper (N s/m), active outside the stroke.
    pub stop_stiffness: f64,
    pub stop_damping: f64,
    /// Largest force magnitude an actuator can produce (N).
    pub force_limit: f64,
}

impl ActuatorParams {
    /// The reference actuator: 50 N s/m of friction, no lag, the stroke of
    /// 0.14 to 0.27 m with stiff end stops, 500 N.
    pub fn reference() -> Self {
        Self {
            lag: 0.0,
            friction: 50.0,
            stroke_min: 0.14,
            stroke_max: 0.27,
            stop_stiffness: 1.0e5,
            stop_damping: 200.0,
            force_limit: 500.0,
        }
    }
}

impl ActuatorParams {
    /// Ideal force actuators: no friction and no end stops ("passive forces off").
    pub fn ideal() -> Self {
        Self {
            friction: 0.0,
            stop_stiffness: 0.0,
            stop_damping: 0.0,
            ..Self::reference()
        }
    }

    /// Command after the force limit.
    pub fn saturate(&self, command: f64) -> f64 {
        command.clamp(-self.force_limit, self.force_limit)
    }

    /// Force lag derivative `f' = (sat(u) - f) / lag`; only meaningful for `lag > 0`.
    pub fn lag_rate(&self, force: f64, command: f64) -> f64 {
        (self.saturate(command) - force) / self.lag
    }

    /// Passive force along the leg (positive extends): friction plus end stop.
    pub fn passive_force(&self, length: f64, rate: f64) -> f64 {
        let friction = -self.friction * rate;
        let stop = if length < self.stroke_min {
            self.stop_stiffness * (self.stroke_min - length) - self.stop_damping * rate.min(0.0)
        } else if length > self.stroke_max {
            -self.stop_stiffness * (length - self.stroke_max) - self.stop_damping * rate.max(0.0)
        } else {
            0.0
        };
        friction + stop
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_opposes_motion_and_stops_push_back() {
        let a = ActuatorParams::reference();
        assert!(a.passive_force(0.2, 0.1) < 0.0);
        assert!(a.passive_force(0.2, -0.1) > 0.0);
        assert!(a.passive_force(a.stroke_min - 0.001, 0.0) > 0.0);
        assert!(a.passive_force(a.stroke_max + 0.001, 0.0) < 0.0);
        assert_eq!(a.passive_force(0.2, 0.0), 0.0);
        assert_eq!(a.saturate(1e6), a.force_limit);
        assert_eq!(a.saturate(-1e6), -a.force_limit);
    }
}
