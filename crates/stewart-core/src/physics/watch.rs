//! Watches the plant's stance for the conditions a user must hear about:
//! a leg beyond its stroke (on its end stop) and a near-singular stance. Each
//! is reported once when it begins (an episode) and re-armed when it ends,
//! so a platform resting on an end stop warns once, not every step.

use super::actuator::ActuatorParams;
use super::plant::{BaseState, PlantOutputs};
use crate::math::rotation;
use nalgebra::Vector3;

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
        let near = !o.condition_below(CONDITION_WARNING);
        if near && !self.near_singular {
            out.push(format!(
                "near-singular stance: the top Jacobian's condition number is {:.3e} (warning above {CONDITION_WARNING:e}); leg forces grow with it",
                o.condition()
            ));
        }
        let recovered = o.condition_below(0.5 * CONDITION_WARNING);
        self.near_singular = near || (self.near_singular && !recovered);
        out
    }
}

/// The deck's twist inputs disagree with the change of its pose inputs when
/// the twist averaged over a step differs from the pose's rate of change by
/// more than this share of the larger, plus [`SPEED_FLOOR`] (m/s) or
/// [`RATE_FLOOR`] (rad/s).
pub const TWIST_TOLERANCE: f64 = 0.02;
pub const SPEED_FLOOR: f64 = 1e-4;
pub const RATE_FLOOR: f64 = 1e-3;

/// Watches that the deck's velocity inputs (base_v, base_w) go with its
/// pose inputs (base_p, base_rpy): a master that wires the pose alone leaves
/// the legs' friction blind to the deck's motion. Warns when an episode
/// begins and again every [`REPEAT_INTERVAL`] while it lasts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DeckTwistWatch {
    /// The deck inputs at the last step and that step's length.
    previous: Option<(BaseState, f64)>,
    episode: Episode,
}

/// A disagreement that persists is warned again after this much simulated
/// time (s): a wiring that is wrong all along seldom shows agreement, so a
/// once-per-episode warning would be said once, at the start, and lost.
pub const REPEAT_INTERVAL: f64 = 60.0;

/// One kind of disagreement watched over time: an episode begins at the
/// first step that disagrees, ends only on evidence of agreement, and while
/// it lasts it is reported again every [`REPEAT_INTERVAL`] of simulated time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Episode {
    /// A disagreement episode is in progress.
    pub active: bool,
    /// Simulated time since the episode was last reported (s).
    pub since_report: f64,
}

impl Episode {
    /// An episode as saved: whether one is in progress, and the simulated
    /// time since its last report (finite, not negative).
    pub fn resumed(active: bool, since_report: f64) -> Result<Self, String> {
        if since_report.is_finite() && since_report >= 0.0 {
            Ok(Self {
                active,
                since_report,
            })
        } else {
            Err(format!(
                "a saved disagreement episode's time since its report must be finite and not negative, got {since_report}"
            ))
        }
    }

    /// Takes one step of length `h`: whether it disagreed, and whether it
    /// was evidence either way (`telling`: a pose that moved enough to
    /// show a matching twist). True when a report is due now.
    pub fn step(&mut self, disagrees: bool, telling: bool, h: f64) -> bool {
        // A relative slack of 1e-9: sums of many steps fall short in the last bits.
        let interval_over = self.since_report + h >= REPEAT_INTERVAL * (1.0 - 1e-9);
        let due = disagrees && (!self.active || interval_over);
        if disagrees || telling {
            self.active = disagrees;
        }
        self.since_report = if due || !self.active {
            0.0
        } else {
            self.since_report + h
        };
        due
    }
}

/// (|moved|, |mean|) when a rate of change of a pose, `moved`, and the
/// velocity averaged over the same step, `mean`, disagree beyond
/// [`TWIST_TOLERANCE`] of the larger plus `floor`.
pub fn twist_gap(moved: Vector3<f64>, mean: Vector3<f64>, floor: f64) -> Option<(f64, f64)> {
    let limit = TWIST_TOLERANCE * moved.norm().max(mean.norm()) + floor;
    ((moved - mean).norm() > limit).then(|| (moved.norm(), mean.norm()))
}

impl DeckTwistWatch {
    /// The deck inputs at the last step and that step's length (none
    /// before the first step), for a saved state.
    pub fn previous(&self) -> Option<(BaseState, f64)> {
        self.previous
    }

    /// The disagreement episode, for a saved state.
    pub fn episode(&self) -> Episode {
        self.episode
    }

    /// The watch [`Self::previous`] and [`Self::episode`] describe; an
    /// error when the last step is not a finite deck state (a unit
    /// quaternion) with a positive length.
    pub fn resumed(previous: Option<(BaseState, f64)>, episode: Episode) -> Result<Self, String> {
        if let Some((b, h)) = &previous {
            let finite = b
                .pose
                .p
                .iter()
                .chain(b.pose.q.iter())
                .all(|x| x.is_finite())
                && b.twist
                    .v
                    .iter()
                    .chain(b.twist.w.iter())
                    .all(|x| x.is_finite());
            if !finite || (b.pose.q.norm() - 1.0).abs() > 1e-9 || !(*h > 0.0 && h.is_finite()) {
                return Err(
                    "the deck-twist watch's saved last step is not a finite deck state with a unit quaternion and a positive step".into(),
                );
            }
        }
        Ok(Self { previous, episode })
    }

    /// Called at each step from the deck inputs `base` with the step `h`
    /// about to be taken; a message when a disagreement begins, and again
    /// every [`REPEAT_INTERVAL`] while it lasts.
    pub fn check(&mut self, base: &BaseState, h: f64) -> Option<String> {
        let previous = self.previous.replace((*base, h));
        let (before, h0) = previous?;
        let moved = (base.pose.p - before.pose.p) / h0;
        let mean_v = (base.twist.v + before.twist.v) / 2.0;
        // World-frame rotation rate from R(t) R(t - h)^T = exp(h S(w)).
        let dr = rotation(&base.pose.q) * rotation(&before.pose.q).transpose();
        let s = (dr - dr.transpose()) / 2.0;
        let turned = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]) / h0;
        let mean_w = (base.twist.w + before.twist.w) / 2.0;
        let message = match (
            twist_gap(moved, mean_v, SPEED_FLOOR),
            twist_gap(turned, mean_w, RATE_FLOOR),
        ) {
            (Some((a, b)), _) => Some(format!(
                "base_p moved at {a:.4} m/s over the last step but base_v gives {b:.4} m/s ({:.3} of the pose's rate)",
                b / a.max(f64::MIN_POSITIVE)
            )),
            (None, Some((a, b))) => Some(format!(
                "base_rpy turned at {a:.4} rad/s over the last step but base_w gives {b:.4} rad/s ({:.3} of the pose's rate)",
                b / a.max(f64::MIN_POSITIVE)
            )),
            (None, None) => None,
        };
        // An episode ends only on evidence of agreement: a deck that moves
        // (ten times the floors) with matching twist; a deck at a turning
        // point of its motion proves nothing either way.
        let moving = moved.norm() > 10.0 * SPEED_FLOOR || turned.norm() > 10.0 * RATE_FLOOR;
        let due = self.episode.step(message.is_some(), moving, h0);
        message.filter(|_| due).map(|m| {
            format!("the deck's velocity inputs disagree with its pose inputs: {m}; the legs' friction sees base_v and base_w, so wire them with the pose (world frame), or let ShipDeck derive them (velocity_source = 1)")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix6, Vector3, Vector6};

    /// Outputs whose Jacobian has singular values 1 (five) and 1/condition.
    fn outputs(length: f64, condition: f64) -> PlantOutputs {
        let jacobian =
            Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0 / condition));
        PlantOutputs {
            rpy: Vector3::zeros(),
            leg_length: Vector6::repeat(length),
            leg_rate: Vector6::zeros(),
            leg_force: Vector6::zeros(),
            leg_force_total: Vector6::zeros(),
            jacobian,
            singular: Default::default(),
            deck_force: Vector3::zeros(),
            deck_torque: Vector3::zeros(),
        }
    }

    #[test]
    fn a_lasting_disagreement_is_reported_again_at_the_interval_and_agreement_ends_it() {
        let h = 0.01;
        let mut e = Episode::default();
        let mut reports = Vec::new();
        for k in 0..30_000 {
            let t = k as f64 * h;
            // Disagreeing for 150 s, quiet (at rest) for 10 s, agreeing
            // (moving) for 10 s, disagreeing again.
            let (disagrees, telling) = match t {
                t if t < 150.0 => (true, true),
                t if t < 160.0 => (false, false),
                t if t < 170.0 => (false, true),
                _ => (true, true),
            };
            if e.step(disagrees, telling, h) {
                reports.push(t);
            }
        }
        let near = |a: f64, b: f64| (a - b).abs() < 1.5 * h;
        assert_eq!(reports.len(), 6, "{reports:?}");
        for (got, want) in reports.iter().zip([0.0, 60.0, 120.0, 170.0, 230.0, 290.0]) {
            assert!(near(*got, want), "{reports:?}");
        }
        assert_eq!(Episode::resumed(e.active, e.since_report), Ok(e));
        assert!(Episode::resumed(true, -1.0).is_err());
        assert!(Episode::resumed(false, f64::NAN).is_err());
    }

    #[test]
    fn each_episode_warns_once_and_rearms_when_it_ends() {
        let a = ActuatorParams::reference();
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

    #[test]
    fn a_deck_pose_without_its_velocity_warns_once_and_a_consistent_one_never() {
        use crate::math::quat_from_euler;
        use crate::physics::kinematics::{Pose, Twist};
        let w = 2.0 * std::f64::consts::PI * 0.2;
        let deck = |t: f64, with_twist: bool| {
            let rpy = Vector3::new(0.1 * (w * t).sin(), 0.0, 0.0);
            BaseState {
                pose: Pose {
                    p: Vector3::new(0.0, 0.0, 0.015 * (w * t).sin()),
                    q: quat_from_euler(&rpy),
                },
                twist: if with_twist {
                    Twist {
                        v: Vector3::new(0.0, 0.0, 0.015 * w * (w * t).cos()),
                        w: Vector3::new(0.1 * w * (w * t).cos(), 0.0, 0.0),
                    }
                } else {
                    Twist {
                        v: Vector3::zeros(),
                        w: Vector3::zeros(),
                    }
                },
            }
        };
        for (with_twist, expected) in [(true, 0), (false, 1)] {
            let mut watch = DeckTwistWatch::default();
            let n = (0..5000)
                .filter_map(|k| watch.check(&deck(k as f64 * 1e-3, with_twist), 1e-3))
                .count();
            assert_eq!(n, expected, "with twist {with_twist}");
        }
        // A wiring wrong all along is said again each minute, with the ratio.
        let mut watch = DeckTwistWatch::default();
        let said: Vec<String> = (0..13_000)
            .filter_map(|k| watch.check(&deck(k as f64 * 1e-2, false), 1e-2))
            .collect();
        assert_eq!(said.len(), 3, "{said:?}");
        assert!(said[0].contains("(0.000 of the pose's rate)"), "{said:?}");
        // Saved mid-episode and restored: the episode goes on, unwarned,
        // and the memory round-trips exactly; corrupt memories are refused.
        let mut watch = DeckTwistWatch::default();
        let warned = (0..2000)
            .filter_map(|k| watch.check(&deck(k as f64 * 1e-3, false), 1e-3))
            .count();
        assert_eq!(warned, 1);
        let mut restored = DeckTwistWatch::resumed(watch.previous(), watch.episode()).unwrap();
        assert_eq!(restored, watch);
        let again = (2000..5000)
            .filter_map(|k| restored.check(&deck(k as f64 * 1e-3, false), 1e-3))
            .count();
        assert_eq!(again, 0, "the restored episode is not warned again");
        let (last, step) = watch.previous().unwrap();
        let mut unnormal = last;
        unnormal.pose.q *= 1.5;
        let mut not_finite = last;
        not_finite.twist.w[1] = f64::NAN;
        for (b, h) in [
            (last, -1e-3),
            (last, 0.0),
            (unnormal, step),
            (not_finite, step),
        ] {
            let bad = DeckTwistWatch::resumed(Some((b, h)), watch.episode());
            assert!(bad.is_err(), "{b:?} {h}");
        }
        // Only the rotation unwired: named as such.
        let mut watch = DeckTwistWatch::default();
        let mut said = Vec::new();
        for k in 0..100 {
            let mut b = deck(k as f64 * 1e-3, true);
            b.twist.w = Vector3::zeros();
            said.extend(watch.check(&b, 1e-3));
        }
        assert!(
            said.len() == 1 && said[0].contains("base_w gives 0.0000 rad/s"),
            "{said:?}"
        );
    }
}
