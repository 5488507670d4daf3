//! The plant's FMU state by name: the top platform's motion, the actuator
//! forces, the sensor noise held and its generator, the deck-twist watch's
//! memory and the stance the exponential integrator's damping operator was
//! frozen at (so that a restore rebuilds it and continues bit for bit).
//! Written and read through [`fmi2_export::saved`]; every part is checked
//! where it is restored.

use nalgebra::{Vector3, Vector4, Vector6};
use serde::{Deserialize, Serialize};
use stewart_core::physics::kinematics::{Pose, Twist};
use stewart_core::physics::plant::{BaseState, PlantState};
use stewart_core::physics::sensor::CHANNELS;
use stewart_core::physics::watch::{DeckTwistWatch, Episode};

/// What a saved plant holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedPlant {
    pub top: SavedBody,
    /// The actuator forces the force lag holds (N).
    pub actuator_force: [f64; 6],
    /// The sensor model's generator word and the noise it holds now, when
    /// `sensor_noise` = 1.
    pub sensor: Option<SavedSensor>,
    pub twist_watch: SavedTwistWatch,
    /// The stance (top, deck) the integrator's damping operator was frozen
    /// at; none when nothing is frozen.
    pub integrator_stance: Option<[SavedPose; 2]>,
}

/// The top platform's world position, velocity, attitude quaternion
/// (w, x, y, z) and body angular velocity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedBody {
    pub p: [f64; 3],
    pub v: [f64; 3],
    pub q: [f64; 4],
    pub w: [f64; 3],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedSensor {
    pub generator: u64,
    pub noise: [f64; CHANNELS],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedPose {
    pub p: [f64; 3],
    pub q: [f64; 4],
}

/// The deck inputs at the last step and its length, and the disagreement
/// episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedTwistWatch {
    pub last_step: Option<SavedDeckStep>,
    pub episode_active: bool,
    pub since_report: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedDeckStep {
    pub pose: SavedPose,
    pub v: [f64; 3],
    pub w: [f64; 3],
    pub step: f64,
}

fn three(x: &Vector3<f64>) -> [f64; 3] {
    (*x).into()
}

fn four(x: &Vector4<f64>) -> [f64; 4] {
    (*x).into()
}

impl SavedPose {
    pub fn of(p: &Pose) -> Self {
        Self {
            p: three(&p.p),
            q: four(&p.q),
        }
    }

    pub fn pose(&self) -> Pose {
        Pose {
            p: self.p.into(),
            q: self.q.into(),
        }
    }
}

impl SavedBody {
    pub fn of(s: &PlantState) -> Self {
        Self {
            p: three(&s.p),
            v: three(&s.v),
            q: four(&s.q),
            w: three(&s.w),
        }
    }
}

impl SavedPlant {
    /// The plant state a saved plant holds, refused when a number is not
    /// finite or the attitude is not a unit quaternion.
    pub fn plant_state(&self) -> Result<PlantState, String> {
        let b = &self.top;
        let s = PlantState {
            p: b.p.into(),
            v: b.v.into(),
            q: b.q.into(),
            w: b.w.into(),
            f_act: Vector6::from(self.actuator_force),
        };
        if !s.is_finite() {
            return Err("the saved plant state has a non-finite number".into());
        }
        if (s.q.norm() - 1.0).abs() > 1e-6 {
            return Err(format!(
                "the saved plant's attitude quaternion has norm {}, not 1",
                s.q.norm()
            ));
        }
        Ok(s)
    }

    /// The deck-twist watch a saved plant holds.
    pub fn twist_watch(&self) -> Result<DeckTwistWatch, String> {
        let w = &self.twist_watch;
        let last = w.last_step.as_ref().map(|d| {
            let base = BaseState {
                pose: d.pose.pose(),
                twist: Twist {
                    v: d.v.into(),
                    w: d.w.into(),
                },
            };
            (base, d.step)
        });
        DeckTwistWatch::resumed(last, Episode::resumed(w.episode_active, w.since_report)?)
    }
}

impl SavedTwistWatch {
    pub fn of(watch: &DeckTwistWatch) -> Self {
        let e = watch.episode();
        Self {
            last_step: watch.previous().map(|(b, h)| SavedDeckStep {
                pose: SavedPose::of(&b.pose),
                v: three(&b.twist.v),
                w: three(&b.twist.w),
                step: h,
            }),
            episode_active: e.active,
            since_report: e.since_report,
        }
    }
}
