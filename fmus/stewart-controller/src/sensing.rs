//! What the controller measures the top platform by (`measurement`): the
//! inputs p, q, v and w (full-state measurement, as the dissertation's
//! laboratory), or the legs' encoders with forward kinematics on the deck
//! ([`stewart_control::control::encoders`]), as a platform at sea.

use super::saved::SavedLegs;
use super::{vr, Parameters, QUATERNION_NORM_TOLERANCE};
use fmi2_export::Values;
use stewart_control::control::encoders::{EncoderModel, EncoderState};
use stewart_control::control::friction::LegSensors;
use stewart_control::control::signals::Measurement;
use stewart_core::math::quat_from_euler;
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Pose, Twist};

/// The controller's sensors of the top platform.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Sensing {
    /// The inputs p, q, v and w.
    #[default]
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
    match p.measurement {
        0 => Ok(Sensing::TopPose),
        1 => {
            let model = EncoderModel {
                resolution: p.encoder_resolution,
                noise: p.encoder_noise,
                rate_noise: p.encoder_rate_noise,
                seed: p.encoder_seed as u64,
            };
            model.validate().map_err(|e| e.to_string())?;
            Ok(Sensing::Legs(Box::new(LegSensing {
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
        match self {
            Self::TopPose => {
                vr::P.contains(r) || vr::V.contains(r) || vr::Q.contains(r) || vr::W.contains(r)
            }
            Self::Legs(_) => vr::LEG_LENGTH.contains(r) || vr::LEG_RATE.contains(r),
        }
    }

    /// Why there is no measurement, when the inputs hold none.
    pub fn missing(&self) -> &'static str {
        match self {
            Self::TopPose => "input 'q' is the zero quaternion: no measurement yet (a master that starts its connections at 0?)",
            Self::Legs(_) => "inputs 'leg_length' are all 0: no measurement yet (the encoders not wired, or a master that starts its connections at 0?)",
        }
    }

    /// Whether the leg-length inputs are to be checked against the pose
    /// inputs (they are the measurement itself with the encoders).
    pub fn checks_leg_lengths(&self) -> bool {
        matches!(self, Self::TopPose)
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
        match self {
            Self::TopPose => top_pose_measurement(v, age),
            Self::Legs(legs) => {
                let LegSensing { model, state, last } = &**legs;
                let lengths: [f64; 6] = v.array(vr::LEG_LENGTH).into();
                if lengths.iter().all(|l| *l == 0.0) {
                    return Ok(None);
                }
                let (base, base_twist) = (deck_pose(v), deck_twist(v));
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

    /// The step's end, `m` measured at it: the encoders' next noise, and
    /// the pose Newton starts from next.
    pub fn advance(&mut self, m: &Measurement) {
        if let Self::Legs(legs) = self {
            legs.model.advance(&mut legs.state);
            legs.last = Some(Pose { p: m.p, q: m.q });
        }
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
    pub fn saved(&self) -> Option<SavedLegs> {
        match self {
            Self::TopPose => None,
            Self::Legs(legs) => Some(SavedLegs {
                generator: legs.state.noise.state(),
                last: legs.last.map(|p| (p.p.into(), p.q.into())),
            }),
        }
    }

    /// This sensing with the encoders' part of a saved controller; refused
    /// when the state was taken with the other sensing or its last pose is
    /// not one.
    pub fn restored(self, saved: &Option<SavedLegs>) -> Result<Self, String> {
        match (self, saved) {
            (Self::TopPose, None) => Ok(Self::TopPose),
            (Self::Legs(sensing), Some(legs)) => {
                let last = legs.last.map(|(p, q)| Pose {
                    p: p.into(),
                    q: q.into(),
                });
                if let Some(pose) = &last {
                    if (pose.q.norm() - 1.0).abs() > 1e-9 {
                        return Err("controller state: the encoders' last pose has no unit quaternion".into());
                    }
                }
                let LegSensing { model, state, .. } = *sensing;
                let state = EncoderState {
                    noise: state.noise.with_state(legs.generator),
                };
                Ok(Self::Legs(Box::new(LegSensing { model, state, last })))
            }
            _ => Err("parameter 'measurement': the controller state was taken with the other measurement".into()),
        }
    }
}
