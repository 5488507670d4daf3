//! The controller's FMU state: every dynamic state of the loop by name,
//! the measurement's age, and the design the loop runs (so that a restore,
//! in this process or another, solves nothing). Written and read through
//! [`fmi2_export::saved`]; what a state holds is checked where it is
//! restored, each number against its own bounds.

use nalgebra::{DVector, Vector6};
use serde::{Deserialize, Serialize};
use stewart_control::control::controller::ControllerState;
use stewart_control::control::frequency::FrequencyEstimate;
use stewart_control::control::friction::FrictionEstimate;
use stewart_control::control::mru::{MruModel, MruState};
use stewart_control::control::observer::ObserverState;

/// What a saved controller holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedController {
    /// Resonant pairs and the integral of each translational axis (x, y, z).
    pub translation: [Vec<f64>; 3],
    /// The same for each rotational body axis.
    pub rotation: [Vec<f64>; 3],
    /// The inverse dynamics controller's integrals.
    pub idc_integral: [f64; 6],
    /// The reference governor's shares per degree of freedom (surge, sway,
    /// heave, roll, pitch, yaw), each in [0, 1].
    pub reference_shares: [f64; 6],
    pub friction: SavedFriction,
    pub observer: SavedObserver,
    pub frequency: SavedFrequency,
    pub mru: SavedMru,
    /// Time since the master last set the measured pose and twist (s).
    pub measurement_age: f64,
    /// The design's sealed words (its key's checksum included,
    /// `design_store::to_sealed_words`); empty for a mode without a design.
    pub design: Vec<u64>,
    /// The leg encoders (measurement = 1).
    pub legs: Option<SavedLegs>,
    /// The motion reference unit's errors on the deck pose.
    pub mru_pose: SavedMruPose,
}

/// The motion reference unit's pose errors now (x, y, z, roll, pitch, yaw)
/// and their generator's word.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedMruPose {
    pub generator: u64,
    pub error: [f64; 6],
    /// The first-order processes the errors lag.
    pub drive: [f64; 6],
}

/// The leg encoders' noise generator and the last pose they gave (where
/// Newton starts), position and quaternion (w, x, y, z).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedLegs {
    pub generator: u64,
    pub last: Option<([f64; 3], [f64; 4])>,
}

/// The online friction estimate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedFriction {
    pub value: f64,
    pub information: f64,
}

/// The disturbance observer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedObserver {
    pub z: [f64; 6],
    pub step: f64,
}

/// The deck frequency's averages.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedFrequency {
    pub mean: [f64; 6],
    pub m0: f64,
    pub m2: f64,
    pub time: f64,
}

/// The motion reference unit: its noise generator's word, its last
/// reading and slope and their step, and its delay line, oldest first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedMru {
    pub generator: u64,
    pub previous: [f64; 6],
    pub slope: [f64; 6],
    pub step: f64,
    pub history: Vec<[f64; 6]>,
}

fn six(x: &Vector6<f64>) -> [f64; 6] {
    (*x).into()
}

impl SavedController {
    /// The state `s` of a loop, `age`, the design's sealed words and the
    /// sensors' states.
    pub fn of(
        s: &ControllerState,
        age: f64,
        design: Vec<u64>,
        sensors: (Option<SavedLegs>, SavedMruPose),
    ) -> Self {
        let axes = |a: &[DVector<f64>; 3]| a.clone().map(|x| x.as_slice().to_vec());
        Self {
            translation: axes(&s.trans),
            rotation: axes(&s.rot),
            idc_integral: six(&s.idc_integral),
            reference_shares: s.reference_shares,
            friction: SavedFriction {
                value: s.friction.value,
                information: s.friction.information,
            },
            observer: SavedObserver {
                z: six(&s.observer.z),
                step: s.observer.step,
            },
            frequency: SavedFrequency {
                mean: six(&s.frequency.mean),
                m0: s.frequency.m0,
                m2: s.frequency.m2,
                time: s.frequency.time,
            },
            mru: SavedMru {
                generator: s.mru.noise.state(),
                previous: six(&s.mru.previous),
                slope: six(&s.mru.slope),
                step: s.mru.step,
                history: s.mru.history.iter().map(six).collect(),
            },
            measurement_age: age,
            design,
            legs: sensors.0,
            mru_pose: sensors.1,
        }
    }

    /// The loop's state, its unit's generator started as `mru` starts it
    /// and set to the saved word; nothing is checked here.
    pub fn loop_state(&self, mru: &MruModel) -> ControllerState {
        let axes = |a: &[Vec<f64>; 3]| a.clone().map(DVector::from_vec);
        ControllerState {
            trans: axes(&self.translation),
            rot: axes(&self.rotation),
            idc_integral: self.idc_integral.into(),
            reference_shares: self.reference_shares,
            friction: FrictionEstimate {
                value: self.friction.value,
                information: self.friction.information,
            },
            mru: MruState {
                history: self.mru.history.iter().map(|x| (*x).into()).collect(),
                noise: mru.start().noise.with_state(self.mru.generator),
                previous: self.mru.previous.into(),
                slope: self.mru.slope.into(),
                step: self.mru.step,
            },
            observer: ObserverState {
                z: self.observer.z.into(),
                step: self.observer.step,
            },
            frequency: FrequencyEstimate {
                mean: self.frequency.mean.into(),
                m0: self.frequency.m0,
                m2: self.frequency.m2,
                time: self.frequency.time,
            },
        }
    }
}
