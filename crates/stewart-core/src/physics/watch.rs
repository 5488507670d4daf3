//! Watches the plant's stance for the conditions a user must hear about:
//! a leg beyond its stroke (on its end stop) and a near-singular stance. Each
//! is reported once when it begins (an episode) and re-armed when it ends,
//! so a platform resting on an end stop warns once, not every step.

use super::actuator::ActuatorParams;
use super::plant::PlantOutputs;

/// Condition number of the top Jacobian above which a stance counts as
/// near-singular: 50 times the default platform's 20 at home. The main job's
/// controlled (5.4) and (5.5) rides stay below 25; the runs that lose their
/// stance (the dissertation's design on this plant, IDC Table 4 with the
/// payload, the uncontrolled payload twins) reach 2.8e4 to 7.4e4.
pub const CONDITION_WARNING: f64 = 1e3;

/// An end-stop episode ends when every leg is back inside its stroke by this
/// fraction of the stroke; a near-singular one below half the threshold.
pub const REARM_FRACTION: f64 = 0.05;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct StanceWatch {
    beyond_stroke: bool,
    near_singular: bool,
}

impl StanceWatch {
    /// The watch with its episodes set to what `o` shows, reporting nothing
    /// (after a restored state).
    pub fn armed_at(o: &PlantOutputs, a: &ActuatorParams) -> Self {
        let mut w = Self::default();
        let _ = w.check(o, a);
        w
    }

    /// Messages for the episodes that begin at `o`.
    pub fn check(&mut self, o: &PlantOutputs, a: &ActuatorParams) -> Vec<String> {
        let mut out = Vec::new();
        let beyond = o
            .leg_length
            .iter()
            .position(|l| *l < a.stroke_min || *l > a.stroke_max);
        if let (Some(i), false) = (beyond, self.beyond_stroke) {
            let stop = if a.stop_stiffness > 0.0 {
                "its end stop acts"
            } else {
                "there are no end stops (stop_stiffness = 0)"
            };
            out.push(format!(
                "leg {} is {:.4} m long, beyond its stroke [{}, {}] m: {stop}",
                i + 1,
                o.leg_length[i],
                a.stroke_min,
                a.stroke_max
            ));
        }
        // An episode ends only well inside (hysteresis): a platform bouncing
        // on its stop is one episode, not one per bounce.
        let margin = REARM_FRACTION * (a.stroke_max - a.stroke_min);
        let inside = o
            .leg_length
            .iter()
            .all(|l| *l >= a.stroke_min + margin && *l <= a.stroke_max - margin);
        self.beyond_stroke = beyond.is_some() || (self.beyond_stroke && !inside);
        let near = o.condition.is_nan() || o.condition >= CONDITION_WARNING;
        if near && !self.near_singular {
            out.push(format!(
                "near-singular stance: the top Jacobian's condition number is {:.3e} (warning above {CONDITION_WARNING:e}); leg forces grow with it",
                o.condition
            ));
        }
        let recovered = o.condition < 0.5 * CONDITION_WARNING;
        self.near_singular = near || (self.near_singular && !recovered);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector3, Vector6};

    fn outputs(length: f64, condition: f64) -> PlantOutputs {
        PlantOutputs {
            rpy: Vector3::zeros(),
            leg_length: Vector6::repeat(length),
            leg_rate: Vector6::zeros(),
            leg_force: Vector6::zeros(),
            leg_force_total: Vector6::zeros(),
            sigma_min: 1.0,
            condition,
            deck_force: Vector3::zeros(),
            deck_torque: Vector3::zeros(),
        }
    }

    #[test]
    fn each_episode_warns_once_and_rearms_when_it_ends() {
        let a = ActuatorParams::default();
        let mut w = StanceWatch::default();
        assert!(w.check(&outputs(0.2, 4.0), &a).is_empty());
        let first = w.check(&outputs(0.13, 4.0), &a);
        assert_eq!(first.len(), 1);
        assert!(
            first[0].contains("leg 1") && first[0].contains("end stop"),
            "{first:?}"
        );
        assert!(w.check(&outputs(0.12, 4.0), &a).is_empty());
        // Bouncing just inside the stop does not end the episode.
        assert!(w.check(&outputs(0.141, 4.0), &a).is_empty());
        assert!(w.check(&outputs(0.139, 4.0), &a).is_empty());
        assert!(w.check(&outputs(0.2, 4.0), &a).is_empty());
        assert_eq!(w.check(&outputs(0.28, 4.0), &a).len(), 1);
        let both = w.check(&outputs(0.2, 2e3), &a);
        assert_eq!(both.len(), 1);
        assert!(both[0].contains("near-singular"));
        assert!(w.check(&outputs(0.2, f64::MAX), &a).is_empty());
        assert!(w.check(&outputs(0.2, 800.0), &a).is_empty());
        assert!(w.check(&outputs(0.2, 4.0), &a).is_empty());
        assert_eq!(w.check(&outputs(0.2, 1e4), &a).len(), 1);
        assert!(StanceWatch::armed_at(&outputs(0.1, 1e4), &a)
            .check(&outputs(0.1, 1e4), &a)
            .is_empty());
    }
}
