//! What the controller measures the top platform by (`measurement`): the
//! inputs p, q, v and w (full-state measurement, as the dissertation's
//! laboratory), or the legs' encoders with forward kinematics on the deck
//! ([`stewart_control::control::encoders`]), as a platform at sea.

use super::saved::{SavedLegs, SavedMruPose};
use super::{vr, Parameters, QUATERNION_NORM_TOLERANCE};
use fmi2_export::Values;
use stewart_control::control::encoders::{EncoderModel, EncoderState};
use stewart_control::control::friction::LegSensors;
use stewart_control::control::mru_pose::{MruPoseModel, MruPoseState};
use stewart_control::control::signals::Measurement;
use stewart_core::math::quat_from_euler;
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Pose, Twist};

/// The controller's sensors: of the top platform, and the motion reference
/// unit's errors on the deck pose it receives.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensing {
    pub top: TopSensing,
    deck_model: MruPoseModel,
    deck_state: MruPoseState,
}

impl Default for Sensing {
    fn default() -> Self {
        let deck_model = MruPoseModel::ideal();
        Self {
            top: TopSensing::TopPose,
            deck_state: deck_model.start(),
            deck_model,
        }
    }
}

/// What the top platform is measured by.
#[derive(Clone, Debug, PartialEq)]
pub enum TopSensing {
    /// The inputs p, q, v and w.
    TopPose,
    /// The legs' encoders.
    Legs(Box<LegSensing>),
}

/// The legs' encoders, their generator and the last pose they gave (where
/// Newton starts).
#[derive(Clone, Debug, PartialEq)]
pub struct LegSensing {
    model: EncoderModel,
    state: EncoderState,
    last: Option<Pose>,
}

/// The sensing the parameters choose.
pub fn read_sensing(p: &Parameters) -> Result<Sensing, String> {
    let deck_model = MruPoseModel {
        position_noise: p.mru_position_noise,
        position_gain_error: p.mru_position_gain_error,
        attitude_noise: p.mru_attitude_noise,
        correlation_time: p.mru_error_time,
        seed: p.mru_seed as u64,
    };
    deck_model.validate().map_err(|e| e.to_string())?;
    Ok(Sensing {
        top: read_top_sensing(p)?,
        deck_state: deck_model.start(),
        deck_model,
    })
}

fn read_top_sensing(p: &Parameters) -> Result<TopSensing, String> {
    match p.measurement {
        0 => Ok(TopSensing::TopPose),
        1 => {
            let model = EncoderModel {
                resolution: p.encoder_resolution,
                noise: p.encoder_noise,
                rate_noise: p.encoder_rate_noise,
                seed: p.encoder_seed as u64,
            };
            model.validate().map_err(|e| e.to_string())?;
            Ok(TopSensing::Legs(Box::new(LegSensing {
                state: model.start(),
                model,
                last: None,
            })))
        }
        k => Err(format!(
            "parameter 'measurement': {k} is not 0 (the top's pose inputs) or 1 (the leg encoders)"
        )),
    }
}

pub fn deck_twist(v: &Values) -> Twist {
    Twist {
        v: v.vec3(vr::BASE_V),
        w: v.vec3(vr::BASE_W),
    }
}

/// The deck pose inputs as they are (the motion reference unit's errors
/// not added: [`Sensing::deck`]).
pub fn deck_pose(v: &Values) -> Pose {
    Pose {
        p: v.vec3(vr::BASE_P),
        q: quat_from_euler(&v.vec3(vr::BASE_RPY)),
    }
}

fn leg_sensors(v: &Values) -> LegSensors {
    LegSensors {
        length: v.array(vr::LEG_LENGTH),
        rate: v.array(vr::LEG_RATE),
        applied: v.array(vr::LEG_FORCE_APPLIED),
        total: v.array(vr::LEG_FORCE_TOTAL),
    }
}

impl Sensing {
    /// Whether setting the input `r` sets a new measurement.
    pub fn is_measured(&self, r: u32) -> bool {
        match &self.top {
            TopSensing::TopPose => {
                vr::P.contains(r) || vr::V.contains(r) || vr::Q.contains(r) || vr::W.contains(r)
            }
            TopSensing::Legs(_) => vr::LEG_LENGTH.contains(r) || vr::LEG_RATE.contains(r),
        }
    }

    /// Why there is no measurement, when the inputs hold none.
    pub fn missing(&self) -> &'static str {
        match &self.top {
            TopSensing::TopPose => "input 'q' is the zero quaternion: no measurement yet (a master that starts its connections at 0?)",
            TopSensing::Legs(_) => "inputs 'leg_length' are all 0: no measurement yet (the encoders not wired, or a master that starts its connections at 0?)",
        }
    }

    /// Whether the leg-length inputs are to be checked against the pose
    /// inputs (they are the measurement itself with the encoders).
    pub fn checks_leg_lengths(&self) -> bool {
        matches!(self.top, TopSensing::TopPose)
    }

    /// The deck pose the controller acts on: the inputs `base_p` and
    /// `base_rpy` as the motion reference unit reads them.
    pub fn deck(&self, v: &Values) -> Pose {
        self.deck_model.reading(&self.deck_state, &deck_pose(v))
    }

    /// The measurement the inputs hold, taken `age` before the command's
    /// instant: `None` when they hold none yet (a zero quaternion, or zero
    /// leg lengths), an error for a quaternion that is not a unit one or leg
    /// lengths that give no stance. Newton starts from the last pose, or
    /// from `reference` before there is one.
    pub fn measurement(
        &self,
        v: &Values,
        age: f64,
        geometry: &Geometry,
        reference: &Pose,
    ) -> Result<Option<Measurement>, String> {
        let base = self.deck(v);
        match &self.top {
            TopSensing::TopPose => {
                Ok(top_pose_measurement(v, age)?.map(|m| Measurement { base, ..m }))
            }
            TopSensing::Legs(legs) => {
                let LegSensing { model, state, last } = &**legs;
                let lengths: [f64; 6] = v.array(vr::LEG_LENGTH).into();
                if lengths.iter().all(|l| *l == 0.0) {
                    return Ok(None);
                }
                let base_twist = deck_twist(v);
                let rates: [f64; 6] = v.array(vr::LEG_RATE).into();
                let guess = last.unwrap_or(*reference);
                let e = model.estimate(
                    state,
                    geometry,
                    &base,
                    &base_twist,
                    &lengths,
                    &rates,
                    &guess,
                )?;
                let mut sensors = leg_sensors(v);
                (sensors.length, sensors.rate) = (e.lengths.into(), e.rates.into());
                Ok(Some(Measurement {
                    p: e.pose.p,
                    v: e.twist.v,
                    q: e.pose.q,
                    w: e.body_rate(),
                    base,
                    base_twist,
                    legs: sensors,
                    age,
                }))
            }
        }
    }

    /// The step's end (a step of `h`), `m` measured at it: the encoders'
    /// next noise and the pose Newton starts from next, the unit's errors
    /// moved on.
    pub fn advance(&mut self, m: &Measurement, h: f64) {
        if let TopSensing::Legs(legs) = &mut self.top {
            legs.model.advance(&mut legs.state);
            legs.last = Some(Pose { p: m.p, q: m.q });
        }
        self.deck_model.advance(&mut self.deck_state, h);
    }
}

/// The measurement of the inputs p, q, v and w.
pub fn top_pose_measurement(v: &Values, age: f64) -> Result<Option<Measurement>, String> {
    let q = v.array(vr::Q);
    if q.iter().all(|x| *x == 0.0) {
        return Ok(None);
    }
    let norm = q.norm();
    let unit = (norm - 1.0).abs() <= QUATERNION_NORM_TOLERANCE;
    if !unit {
        return Err(format!(
            "input 'q' has norm {norm:.4}: not an attitude quaternion (norm 1 within {QUATERNION_NORM_TOLERANCE})"
        ));
    }
    Ok(Some(Measurement {
        p: v.vec3(vr::P),
        v: v.vec3(vr::V),
        q: q / norm,
        w: v.vec3(vr::W),
        base: deck_pose(v),
        base_twist: deck_twist(v),
        legs: leg_sensors(v),
        age,
    }))
}

impl Sensing {
    /// The encoders' part of a saved controller (none without encoders).
    pub fn saved_legs(&self) -> Option<SavedLegs> {
        match &self.top {
            TopSensing::TopPose => None,
            TopSensing::Legs(legs) => Some(SavedLegs {
                generator: legs.state.noise.state(),
                last: legs.last.map(|p| (p.p.into(), p.q.into())),
            }),
        }
    }

    /// This sensing with the encoders' part of a saved controller; refused
    /// when the state was taken with the other sensing or its last pose is
    /// not one.
    pub fn saved_deck(&self) -> SavedMruPose {
        SavedMruPose {
            generator: self.deck_state.noise.state(),
            error: self.deck_state.error.into(),
            drive: self.deck_state.drive.into(),
        }
    }

    /// This sensing with the state of a saved controller's sensors;
    /// refused when it is not one these sensors can hold.
    pub fn restored(self, legs: &Option<SavedLegs>, deck: &SavedMruPose) -> Result<Self, String> {
        let deck_state = MruPoseState {
            error: deck.error.into(),
            drive: deck.drive.into(),
            noise: self.deck_state.noise.clone().with_state(deck.generator),
        };
        self.deck_model
            .check(&deck_state)
            .map_err(|e| format!("controller state: {e}"))?;
        Ok(Self {
            top: restored_top(self.top, legs)?,
            deck_state,
            deck_model: self.deck_model,
        })
    }
}

/// The top's sensing with the encoders' part of a saved controller;
/// refused when the state was taken with the other sensing or its last
/// pose is not one.
fn restored_top(top: TopSensing, saved: &Option<SavedLegs>) -> Result<TopSensing, String> {
    match (top, saved) {
        (TopSensing::TopPose, None) => Ok(TopSensing::TopPose),
        (TopSensing::Legs(sensing), Some(legs)) => {
            let last = legs.last.map(|(p, q)| Pose {
                p: p.into(),
                q: q.into(),
            });
            if let Some(pose) = &last {
                if (pose.q.norm() - 1.0).abs() > 1e-9 {
                    return Err(
                        "controller state: the encoders' last pose has no unit quaternion".into(),
                    );
                }
            }
            let LegSensing { model, state, .. } = *sensing;
            let state = EncoderState {
                noise: state.noise.with_state(legs.generator),
            };
            Ok(TopSensing::Legs(Box::new(LegSensing {
                model,
                state,
                last,
            })))
        }
        _ => Err(
            "parameter 'measurement': the controller state was taken with the other measurement"
                .into(),
        ),
    }
}
