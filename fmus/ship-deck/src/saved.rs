//! The deck adapter's FMU state by name: the slow-motion filter's memory,
//! how far the start has gone, the disagreement episode, the input flags and
//! the last two communication points. Written and read through
//! [`fmi2_export::saved`]; every part is checked where it is restored.

use serde::{Deserialize, Serialize};

/// What a saved deck adapter holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedDeck {
    /// The slow-motion filter's states [z0, z1, z2] of each channel
    /// [n, e, d, heading], and the last heading input, unwrapped (rad).
    pub filter: [[f64; 3]; 4],
    pub heading: f64,
    pub start: SavedStart,
    /// A disagreement between velocity inputs and the pose is in progress,
    /// and the simulated time since it was last reported (s).
    pub episode_active: bool,
    pub since_report: f64,
    pub velocity_set: bool,
    pub acceleration_set: bool,
    pub pose_unchanged: bool,
    /// The last communication point and the one before it.
    pub last: Option<SavedPoint>,
    pub before: Option<SavedPoint>,
}

/// How far the filter's start has gone.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SavedStart {
    Fresh,
    Pending,
    Settled,
}

/// One communication point: the ship's pose, the velocity derived from
/// the pose, the velocity inputs, the velocity and acceleration used, and
/// the step taken from it (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedPoint {
    pub eta: [f64; 6],
    pub derived: [f64; 6],
    pub given: [f64; 6],
    pub nu: [f64; 6],
    pub nu_dot: [f64; 6],
    pub step: f64,
}
