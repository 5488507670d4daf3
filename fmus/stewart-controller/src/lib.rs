//! StewartController FMU: maps modelDescription/StewartController.xml to
//! [`stewart_control::control::controller`]. The gains are synthesized when the FMU
//! leaves initialization mode, from its tuning parameters (Table 3's, scaled
//! to the platform by [`DesignScale`] unless `design_scaling` is 0).
//!
//! Two input conditions are handled here:
//! - The first leg lengths received (`leg_length`, nonzero) are checked once,
//!   at the first step, against the controller's geometry at the received
//!   pose: a mismatch is an error naming the leg (plant and controller set
//!   up differently).
//! - A zero quaternion `q` is no measurement (what a master that starts
//!   every connection at 0, like fmpy's `simulate_ssp`, sends before its
//!   first exchange): the controller commands the reference stance's
//!   gravity compensation, freezes its integrators and warns, once per
//!   episode. Any other quaternion far from unit norm is an error.

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{Parameters, GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, ControllerModel::default);

mod saved;
mod sensing;

use fmi2_export::saved::{from_bytes, to_bytes};
use fmi2_export::Values;
use fmi2_export::{Model, StepError, VarType};
use model_description::vr;
use saved::SavedController;
use sensing::{deck_twist, read_sensing, Sensing};
use stewart_control::control::controller::{Controller, ControllerState};
use stewart_control::control::design_cache::{self, Source};
use stewart_control::control::design_store;
use stewart_control::control::envelope::Envelope;
use stewart_control::control::frequency::FrequencyEstimation;
use stewart_control::control::friction::{FrictionEstimation, LegSensors};
use stewart_control::control::mru::MruModel;
use stewart_control::control::params::{ControllerParams, Design, Mode};
use stewart_control::control::region::Region;
use stewart_control::control::rotational::L2Params;
use stewart_control::control::sampled::{self, SampledRadius};
use stewart_control::control::scaling::DesignScale;
use stewart_control::control::signals::{base_joint_travel, check_leg_lengths, Measurement};
use stewart_control::control::stroke::StrokeBand;
use stewart_control::control::synthesis::DesignKey;
use stewart_core::math::{euler_from_quat, quat_from_euler};
use stewart_core::physics::geometry::{Geometry, JointLayout};
use stewart_core::physics::kinematics::Pose;

#[derive(Default)]
pub struct ControllerModel {
    ctrl: Option<Controller>,
    /// The leg lengths have been checked against the geometry.
    geometry_checked: bool,
    /// Inside an episode of zero-quaternion input (warned at its start).
    unmeasured: bool,
    /// The deck pose of the previous exchange.
    last_deck: Option<Pose>,
    warnings: Vec<String>,
    /// The outputs are those before the last step: the command for the
    /// advanced state is computed when read (a master that sets new inputs
    /// first never pays for it).
    stale: bool,
    /// Communication steps the sampled loop is certified stable at.
    certified: Vec<f64>,
    /// The legs' force inputs were found unwired while the legs moved (warned).
    forces_unwired: bool,
    /// Time since the master last set the measured pose and twist (s): the
    /// steps taken since ([`Measurement::age`]).
    measurement_age: f64,
    /// What the top platform is measured by.
    sensing: Sensing,
}

/// Step sizes a controller remembers as certified (a master with a variable
/// step certifies again beyond them).
const MAX_CERTIFIED_STEPS: usize = 8;

/// Largest departure of the measured quaternion's norm from 1 that is
/// normalized away; beyond it the input is not an attitude.
const QUATERNION_NORM_TOLERANCE: f64 = 0.5;

/// The design's scale: Table 2 unless `design_scaling` is 0.
fn design_scale(p: &Parameters) -> Result<DesignScale, String> {
    match p.design_scaling {
        0 => Ok(DesignScale::UNIT),
        1 => Ok(DesignScale::of(
            p.r_b,
            p.i_xx.max(p.i_yy).max(p.i_zz).max(0.0),
        )),
        other => Err(format!("parameter 'design_scaling': {other} is not 0 or 1")),
    }
}

/// The controller's parameters from the FMU's and the reference stance
/// (an input): modes decoded, the geometry checked, the tuning scaled, the
/// estimates' bounds resolved.
pub fn read_params(p: &Parameters, reference: Pose) -> Result<ControllerParams, String> {
    let mode = Mode::from_code(p.mode)
        .ok_or_else(|| format!("parameter 'mode': {} is not 0, 1 or 2", p.mode))?;
    let design = Design::from_code(p.design)
        .ok_or_else(|| format!("parameter 'design': {} is not 0 or 1", p.design))?;
    let layout =
        JointLayout::from_code(p.joint_layout).ok_or("parameter 'joint_layout' must be 0 or 1")?;
    let geometry =
        Geometry::checked(p.r_t, p.r_b, p.phi_t, p.phi_b, layout).map_err(|e| e.to_string())?;
    let scale = design_scale(p)?;
    let mut params = ControllerParams {
        mode,
        mass: p.m,
        inertia: nalgebra::Vector3::new(p.i_xx, p.i_yy, p.i_zz),
        gravity: p.g,
        geometry,
        design_friction: p.design_friction,
        design,
        envelope: Envelope {
            friction: (p.envelope_friction_min, p.envelope_friction_max),
            payload_mass: p.envelope_payload_m,
            payload_offset_horizontal: p.envelope_payload_rh,
            payload_offset_vertical: p.envelope_payload_rz,
            payload_inertia: p.envelope_payload_i,
            lag: p.envelope_lag,
        },
        harmonics: (1..=p.n_harmonics).map(|k| k as f64 * p.sigma_r).collect(),
        region_translation: scale.region(Region {
            radius: p.trans_radius,
            centre: p.trans_centre,
            xi: p.trans_xi,
        }),
        region_rotation: scale.region(Region {
            radius: p.rot_radius,
            centre: p.rot_centre,
            xi: p.rot_xi,
        }),
        l2: scale.l2(L2Params {
            rho: p.rho,
            a: p.l2_a,
            b1: p.b1,
            b2: p.b2,
            nu: p.nu,
            rho1: p.rho1,
            rho2: p.rho2,
        }),
        kp: p.kp,
        kd: p.kd,
        ki: p.ki,
        p_ref: reference.p,
        q_ref: reference.q,
        force_limit: p.force_limit,
        feedforward_friction: (p.feedforward != 0).then_some(p.feedforward_friction),
        friction_estimation: (p.friction_estimation != 0).then_some(FrictionEstimation {
            memory: p.friction_memory,
            max: p.friction_estimate_limit,
        }),
        mru: mru_model(p)?,
        observer_bandwidth: p.observer_bandwidth,
        frequency_estimation: FrequencyEstimation {
            memory: p.frequency_memory,
        },
        resonator_range: p.resonator_range,
        stroke: StrokeBand {
            min: p.stroke_min,
            max: p.stroke_max,
            margin: p.stroke_margin,
            recovery_rate: p.recovery_rate,
            lookahead: p.stroke_lookahead,
            give_way_rank: [
                p.give_way_surge,
                p.give_way_sway,
                p.give_way_heave,
                p.give_way_roll,
                p.give_way_pitch,
                p.give_way_yaw,
            ],
        },
    };
    // The estimate's bound is a share of its prior.
    let prior = params.friction_prior();
    if let Some(e) = &mut params.friction_estimation {
        e.max *= prior;
    }
    Ok(params)
}

/// The controller's parameters as the modelDescription ships them.
pub fn default_params() -> ControllerParams {
    let reference = reference(&Values::from_start(&INFO));
    read_params(&Parameters::default(), reference).expect("the start values are valid")
}

/// The motion reference unit's errors; its latency in whole communication
/// steps.
fn mru_model(p: &Parameters) -> Result<MruModel, String> {
    let (latency, h) = (p.mru_latency, p.communication_step);
    let steps = (latency / h).round();
    if !(steps.is_finite() && steps >= 0.0) {
        return Err(format!(
            "parameter 'mru_latency': {latency} s is not a number of communication steps of {h} s"
        ));
    }
    let (bias_v, bias_w) = (p.mru_bias_v, p.mru_bias_w);
    Ok(MruModel {
        noise_v: p.mru_noise_v,
        noise_w: p.mru_noise_w,
        bias: nalgebra::Vector6::new(bias_v.x, bias_v.y, bias_v.z, bias_w.x, bias_w.y, bias_w.z),
        latency_steps: steps.min(usize::MAX as f64) as usize,
        seed: p.mru_seed as u64,
        lead: p.feedforward_lead,
    })
}

/// `design_cache_dir`: none when empty, else the directory, which must
/// exist (an FMU parameter does not create directories); an error naming
/// the parameter otherwise.
fn design_directory(text: &str) -> Result<Option<std::path::PathBuf>, String> {
    if text.is_empty() {
        return Ok(None);
    }
    let dir = std::path::PathBuf::from(text);
    if !dir.is_dir() {
        return Err(format!(
            "parameter 'design_cache_dir': {text} is not an existing directory"
        ));
    }
    Ok(Some(dir))
}

/// The stand-in for a missing measurement: the platform at rest at its
/// reference stance on the deck as received.
fn at_reference(c: &Controller, v: &Values, deck: Pose) -> Measurement {
    Measurement {
        p: c.params.p_ref,
        v: nalgebra::Vector3::zeros(),
        q: c.params.q_ref,
        w: nalgebra::Vector3::zeros(),
        base: deck,
        base_twist: deck_twist(v),
        legs: LegSensors::default(),
        age: 0.0,
    }
}

/// Writes the command for the measurement `m`; the reference inputs are
/// read every time, so a driven reference takes effect at once.
fn write_outputs(c: &mut Controller, m: &Measurement, v: &mut Values) -> Result<(), String> {
    let cmd = c.command_remembered(m)?;
    v.set_array(vr::LEG_FORCE, &cmd.leg_force);
    v.set_array(vr::CONTROL_FORCE, &cmd.force);
    v.set_array(vr::CONTROL_TORQUE, &cmd.torque);
    v.set_array(vr::POSITION_ERROR, &cmd.position_error);
    v.set_array(vr::ATTITUDE_ERROR, &cmd.attitude_error);
    let shares = c.state().reference_shares;
    v.set_real(
        vr::REFERENCE_SHARE,
        shares.iter().copied().fold(1.0, f64::min),
    );
    v.set_array(vr::DOF_SHARE, &nalgebra::Vector6::from(shares));
    v.set_real(vr::FRICTION_ESTIMATE, c.feedforward_friction());
    v.set_array(
        vr::DISTURBANCE_FORCE,
        &cmd.disturbance.fixed_rows::<3>(0).into_owned(),
    );
    v.set_array(
        vr::DISTURBANCE_TORQUE,
        &cmd.disturbance.fixed_rows::<3>(3).into_owned(),
    );
    v.set_array(vr::P_EST, &m.p);
    v.set_array(vr::RPY_EST, &euler_from_quat(&m.q));
    v.set_real(vr::DECK_FREQUENCY, c.deck_frequency());
    v.set_real(vr::RESONATOR_FREQUENCY, c.resonator_frequency());
    Ok(())
}

/// The reference stance the inputs hold.
fn reference(v: &Values) -> Pose {
    Pose {
        p: v.vec3(vr::P_REF),
        q: quat_from_euler(&v.vec3(vr::RPY_REF)),
    }
}

fn read_reference(c: &mut Controller, v: &Values) {
    let Pose { p, q } = reference(v);
    (c.params.p_ref, c.params.q_ref) = (p, q);
}

impl ControllerModel {
    fn configure(
        v: &mut Values,
        params: ControllerParams,
    ) -> Result<(Controller, Option<String>), String> {
        let dir = design_directory(v.text(vr::DESIGN_CACHE_DIR))?;
        let h = v.real(vr::COMMUNICATION_STEP);
        let (c, source) = Self::certified_controller(params, dir.as_deref(), h)?;
        v.set_integer(vr::DESIGN_SOURCE, source.as_ref().map_or(-1, |s| s.code()));
        let replaced = match source {
            Some(Source::Replaced(why)) => Some(format!(
                "design_cache_dir: the stored design could not be used ({why}); solved again and replaced"
            )),
            _ => None,
        };
        let (mu, slowest, time) = c
            .gains
            .as_ref()
            .map(|g| (g.mu, g.slowest_pole, g.solve_time))
            .unwrap_or((0.0, 0.0, 0.0));
        v.set_real(vr::MU, mu);
        v.set_real(vr::SLOWEST_POLE, slowest);
        v.set_real(vr::SOLVE_TIME, time);
        let radius = match &c.gains {
            Some(g) => sampled::certify_step(&c.params, g, v.real(vr::COMMUNICATION_STEP))
                .map_err(|e| format!("parameter 'communication_step': {e}"))?,
            None => SampledRadius {
                ordered: 0.0,
                jacobi: 0.0,
            },
        };
        v.set_real(vr::SAMPLED_RADIUS_ORDERED, radius.ordered);
        v.set_real(vr::SAMPLED_RADIUS_JACOBI, radius.jacobi);
        Ok((c, replaced))
    }

    /// The controller of `params`; a design from the design directory
    /// whose loop is not certified at the step `h` (a file written by
    /// another build, or altered with its checksum) is solved again and
    /// replaced, never used and never fatal.
    fn certified_controller(
        params: ControllerParams,
        dir: Option<&std::path::Path>,
        h: f64,
    ) -> Result<(Controller, Option<Source>), String> {
        let (gains, source) = design_cache::design(&params, dir)?.unzip();
        let c = Controller::new(params, gains)?;
        let (Some(g), Some(Source::Disk)) = (&c.gains, &source) else {
            return Ok((c, source));
        };
        let Err(why) = sampled::certify_step(&c.params, g, h) else {
            return Ok((c, source));
        };
        let (gains, source) = design_cache::solve_again(&c.params, dir, &why)?;
        Ok((c.with_design(gains), Some(source)))
    }

    /// Writes the command for the current inputs and state.
    fn write_current(&mut self, v: &mut Values) -> Result<(), String> {
        self.stale = false;
        let (m, _) = self.measured(v, false)?;
        let c = self
            .ctrl
            .as_mut()
            .ok_or("the controller is not initialized")?;
        write_outputs(c, &m, v)
    }

    /// Refuses a step of `h` the design is not certified for (certifying a
    /// new size when it first comes).
    fn check_step(&mut self, h: f64) -> Result<(), String> {
        let Some(c) = self.ctrl.as_ref() else {
            return Ok(());
        };
        let Some(g) = c.gains.as_ref() else {
            return Ok(());
        };
        if self.certified.iter().any(|s| (s - h).abs() <= 1e-9 * h) {
            return Ok(());
        }
        sampled::certify_step(&c.params, g, h)
            .map_err(|e| format!("communicationStepSize {h:?} s: {e}"))?;
        if self.certified.len() >= MAX_CERTIFIED_STEPS {
            self.certified.remove(0);
        }
        self.certified.push(h);
        Ok(())
    }

    /// The measurement to act on (the reference stance when there is none,
    /// warned once per episode); with `check`, the leg lengths are checked
    /// the first time they arrive. Only steps check: during initialization
    /// a master may read outputs before it has set every input.
    fn measured(&mut self, v: &Values, check: bool) -> Result<(Measurement, bool), String> {
        let c = self
            .ctrl
            .as_mut()
            .ok_or("the controller is not initialized")?;
        read_reference(c, v);
        let reference = Pose {
            p: c.params.p_ref,
            q: c.params.q_ref,
        };
        let measured =
            self.sensing
                .measurement(v, self.measurement_age, &c.params.geometry, &reference)?;
        match measured {
            Some(m) => {
                self.unmeasured = false;
                let learning = c.params.friction_estimation.is_some();
                if learning
                    && !self.forces_unwired
                    && m.legs.forces_unwired()
                    && m.legs.rate.norm() > 0.0
                {
                    self.forces_unwired = true;
                    self.warnings.push(format!("inputs 'leg_force_applied' and 'leg_force_total' are all 0 while 'leg_rate' is not: not wired? The friction estimate holds at {} N s/m until they arrive", c.feedforward_friction()));
                }
                if check && !self.geometry_checked && self.sensing.checks_leg_lengths() {
                    let slack = self.last_deck.map_or(0.0, |before| {
                        base_joint_travel(&c.params.geometry, &before, &m.base)
                    });
                    let lengths = v.array(vr::LEG_LENGTH).into();
                    self.geometry_checked =
                        check_leg_lengths(&c.params.geometry, &m, &lengths, slack)?;
                }
                Ok((m, true))
            }
            None => {
                if !self.unmeasured {
                    self.unmeasured = true;
                    self.warnings.push(format!("{}; commanding the gravity compensation of the reference stance with the integrators frozen until a measurement arrives", self.sensing.missing()));
                }
                Ok((at_reference(c, v, self.sensing.deck(v)), false))
            }
        }
    }
}

impl Model for ControllerModel {
    fn initialize(&mut self, _t: f64, v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let params = read_params(&p, reference(v))?;
        self.sensing = read_sensing(&p)?;
        let (c, replaced) = Self::configure(v, params)?;
        self.ctrl = Some(c);
        self.warnings.extend(replaced);
        self.certified = vec![v.real(vr::COMMUNICATION_STEP)];
        self.geometry_checked = false;
        self.unmeasured = false;
        self.forces_unwired = false;
        self.measurement_age = 0.0;
        self.last_deck = Some(self.sensing.deck(v));
        self.write_current(v)
    }

    fn update_outputs(&mut self, _t: f64, v: &mut Values) {
        // A singular stance or a bad input keeps the last command; doStep reports it.
        let _ = self.write_current(v);
    }

    fn values_set(&mut self, ty: VarType, vrs: &[u32]) {
        if ty == VarType::Real && vrs.iter().copied().any(|r| self.sensing.is_measured(r)) {
            self.measurement_age = 0.0;
        }
    }

    fn before_read(&mut self, _vrs: &[u32], v: &mut Values) -> Result<(), String> {
        if self.stale {
            self.write_current(v)?;
        }
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        // A step the design is not certified for, a bad input or a geometry
        // mismatch: refused before anything changed.
        self.check_step(h).map_err(StepError::Refused)?;
        let (m, live) = self.measured(v, true).map_err(StepError::Refused)?;
        self.last_deck = Some(m.base);
        let c = self
            .ctrl
            .as_mut()
            .ok_or("the controller is not initialized")?;
        // A stance the command cannot serve fails the step, as before any
        // state changes (remembered from the outputs the master read).
        c.command_remembered(&m)?;
        if live {
            c.advance(&m, h);
            self.sensing.advance(&m, h);
        }
        self.measurement_age += h;
        // The command for the advanced state waits for a read; the master's
        // next inputs usually replace it first.
        self.stale = true;
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save_state(&self) -> Vec<u8> {
        let Some(c) = &self.ctrl else {
            return Vec::new();
        };
        // The design travels with the state (its numbers' bits), so a
        // restore, in this process or another, solves nothing.
        let key = DesignKey::of(&c.params);
        let design = c
            .gains
            .iter()
            .flat_map(|g| design_store::to_sealed_words(&key, g))
            .collect();
        let sensors = (self.sensing.saved_legs(), self.sensing.saved_deck());
        to_bytes(&SavedController::of(
            c.state(),
            self.measurement_age,
            design,
            sensors,
        ))
    }

    fn restore_state(&mut self, _t: f64, saved: &[u8], v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let params = read_params(&p, reference(v))?;
        let saved: SavedController = from_bytes(saved, "the controller state")?;
        let state = checked_state(&saved, &params)?;
        let carried = !saved.design.is_empty() && {
            let n = 2 * params.harmonics.len() + 1;
            let gains =
                design_store::from_sealed_words(&DesignKey::of(&params), &saved.design, n + 2)
                    .map_err(|e| format!("the design in the controller state: {e}"))?;
            design_cache::offer(&params, gains)
        };
        let (mut c, replaced) = Self::configure(v, params)?;
        self.warnings.extend(replaced);
        if carried {
            v.set_integer(vr::DESIGN_SOURCE, Source::State.code());
        }
        c.set_state(state);
        self.ctrl = Some(c);
        self.measurement_age = saved.measurement_age;
        self.sensing = read_sensing(&p)?.restored(&saved.legs, &saved.mru_pose)?;
        self.certified = vec![v.real(vr::COMMUNICATION_STEP)];
        // The values restored with the state hold its outputs; a read
        // recomputes them from it and the current inputs all the same.
        self.stale = true;
        Ok(())
    }
}

/// The loop's state of a saved controller, every part checked against the
/// parameters it is restored with and its own bounds; else the first that
/// does not hold, by name. (Its numbers are finite: JSON has no other.)
fn checked_state(
    saved: &SavedController,
    params: &ControllerParams,
) -> Result<ControllerState, String> {
    let n = 2 * params.harmonics.len() + 1;
    let axes = saved.translation.iter().chain(&saved.rotation);
    if let Some(x) = axes.into_iter().find(|x| x.len() != n) {
        return Err(format!(
            "controller state: an axis has {} resonant and integral states, the {} harmonics need {n}",
            x.len(),
            params.harmonics.len()
        ));
    }
    if !saved.design.is_empty() && params.mode != Mode::Proposed {
        return Err("controller state carries a design, but the mode runs none".into());
    }
    let dof = stewart_control::control::stroke::DEGREES_OF_FREEDOM;
    for (share, name) in saved.reference_shares.iter().zip(dof) {
        if !(0.0..=1.0).contains(share) {
            return Err(format!(
                "controller state: the reference governor's {name} share {share} is outside [0, 1]"
            ));
        }
    }
    let age = saved.measurement_age;
    if age < 0.0 {
        return Err(format!(
            "controller state: the measurement's age {age} s is negative"
        ));
    }
    let delayed = saved.mru.history.len();
    if delayed > params.mru.latency_steps {
        return Err(format!(
            "controller state: the motion reference unit's delay line of {delayed} twists does not fit its latency of {} steps",
            params.mru.latency_steps
        ));
    }
    let state = saved.loop_state(&params.mru);
    let named = |e: String| format!("controller state: {e}");
    if let Some(o) = params.observer_model() {
        o.check(&state.observer).map_err(named)?;
    }
    params
        .frequency_estimation
        .check(&state.frequency)
        .map_err(named)?;
    params.mru.check(&state.mru).map_err(named)?;
    params
        .friction_estimation
        .unwrap_or_else(FrictionEstimation::reference)
        .check(&state.friction)
        .map_err(named)?;
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `saved` with `change` made to what it holds.
    fn altered(saved: &[u8], change: impl FnOnce(&mut SavedController)) -> Vec<u8> {
        let mut s: SavedController = from_bytes(saved, "the controller state").unwrap();
        change(&mut s);
        to_bytes(&s)
    }

    #[test]
    fn refused_parameters_are_named_before_any_synthesis() {
        for (var, x, name) in [
            (vr::M, -1.0, "m"),
            (vr::KP, -5.0, "Kp"),
            (vr::R_T, 0.0, "r_T"),
        ] {
            let mut v = Values::from_start(&INFO);
            v.set_real(var, x);
            let e = ControllerModel::default()
                .initialize(0.0, &mut v)
                .unwrap_err();
            assert!(e.starts_with(&format!("parameter '{name}': ")), "{e}");
        }
    }
    /// A zero quaternion (a master that starts connections at 0) is no
    /// measurement: one warning, the reference stance's command, frozen
    /// integrators; the next real measurement acts as usual. A quaternion
    /// of norm 3 is an error naming q.
    #[test]
    fn a_zero_quaternion_is_no_measurement_and_a_long_one_an_error() {
        let mut v = Values::from_start(&INFO);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        let hold = v.array(vr::LEG_FORCE);
        v.set_array(vr::Q, &nalgebra::Vector4::zeros());
        v.set_array(vr::P, &nalgebra::Vector3::zeros());
        model.do_step(0.0, 1e-3, &mut v).unwrap();
        model.do_step(1e-3, 1e-3, &mut v).unwrap();
        let warned = model.take_warnings();
        assert_eq!(warned.len(), 1, "{warned:?}");
        assert!(warned[0].contains("zero quaternion"));
        assert_eq!(v.array(vr::LEG_FORCE), hold);
        // The controller's resonant, integral and IDC states stay at zero.
        let s: SavedController = from_bytes(&model.save_state(), "state").unwrap();
        let states = s
            .translation
            .concat()
            .into_iter()
            .chain(s.rotation.concat());
        assert!(states.chain(s.idc_integral).all(|x| x == 0.0));
        v.set_array(vr::Q, &nalgebra::Vector4::new(3.0, 0.0, 0.0, 0.0));
        let err = model.do_step(2e-3, 1e-3, &mut v).unwrap_err();
        let StepError::Refused(msg) = err else {
            panic!("{err:?}")
        };
        assert!(msg.starts_with("input 'q' has norm 3.0000"), "{msg}");
    }

    /// The friction estimate learns from the legs' inputs, is the
    /// `friction_estimate` output, travels with a saved state, and a state
    /// whose estimate is out of its bounds is refused naming it. Leg rates
    /// with the forces unwired teach nothing and warn once.
    #[test]
    fn the_friction_estimate_learns_travels_with_the_state_and_is_checked() {
        use stewart_core::physics::kinematics::Legs;
        let mut v = Values::from_start(&INFO);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        let m = sensing::top_pose_measurement(&v, 0.0).unwrap().unwrap();
        let legs = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        v.set_array(vr::LEG_LENGTH, &nalgebra::Vector6::from(legs.length));
        let h = 1e-3;
        let drive =
            |model: &mut ControllerModel, v: &mut Values, c: f64, forces: bool, k0: usize| {
                for k in k0..k0 + 500 {
                    let rate = nalgebra::Vector6::from_fn(|i, _| {
                        0.01 * ((k as f64) * 0.02 + i as f64).sin()
                    });
                    v.set_array(vr::LEG_RATE, &rate);
                    let applied = nalgebra::Vector6::repeat(if forces { 3.0 } else { 0.0 });
                    v.set_array(vr::LEG_FORCE_APPLIED, &applied);
                    let total = if forces { applied - rate * c } else { applied };
                    v.set_array(vr::LEG_FORCE_TOTAL, &total);
                    model.do_step(k as f64 * h, h, v).unwrap();
                }
                model.write_current(v).unwrap();
                v.real(vr::FRICTION_ESTIMATE)
            };
        assert_eq!(drive(&mut model, &mut v, 80.0, false, 0), 50.0);
        let warned = model.take_warnings();
        assert_eq!(warned.len(), 1, "{warned:?}");
        assert!(warned[0].contains("'leg_force_applied'"), "{}", warned[0]);
        let learned = drive(&mut model, &mut v, 80.0, true, 500);
        assert!((learned - 80.0).abs() < 0.05, "{learned}");
        assert!(model.take_warnings().is_empty());

        let saved = model.save_state();
        let mut fresh = ControllerModel::default();
        let mut w = Values::from_start(&INFO);
        fresh.initialize(0.0, &mut w).unwrap();
        fresh.restore_state(0.5, &saved, &mut w).unwrap();
        fresh.write_current(&mut w).unwrap();
        assert_eq!(w.real(vr::FRICTION_ESTIMATE), learned);

        let bad = altered(&saved, |s| s.friction.value = 600.0);
        let e = fresh.restore_state(0.5, &bad, &mut w).unwrap_err();
        assert!(e.contains("friction estimate 600"), "{e}");
        let bad = altered(&saved, |s| s.friction.information = -1.0);
        let e = fresh.restore_state(0.5, &bad, &mut w).unwrap_err();
        assert!(e.contains("information"), "{e}");
    }

    /// Measured by noisy leg encoders, the controller's generator and the
    /// pose Newton starts from travel with its state: a fresh instance
    /// restored from it steps on to the same bits; a controller that
    /// measures by the pose inputs refuses the state, and so does a last
    /// pose that is not one.
    #[test]
    fn the_leg_encoders_travel_with_the_state() {
        use stewart_core::physics::kinematics::Legs;
        let setup = |v: &mut Values| {
            v.integer[vr::MEASUREMENT.0 as usize] = 1;
            v.set_real(vr::ENCODER_NOISE, 2e-6);
        };
        let mut v = Values::from_start(&INFO);
        setup(&mut v);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        let home = Pose {
            p: nalgebra::Vector3::new(0.0, 0.0, 0.181),
            q: quat_from_euler(&nalgebra::Vector3::new(0.002, 0.0, 0.0)),
        };
        let legs = Legs::new(&Geometry::table2(), &home, &sensing::deck_pose(&v));
        v.set_array(vr::LEG_LENGTH, &nalgebra::Vector6::from(legs.length));
        let step = |m: &mut ControllerModel, v: &mut Values, k0: usize| {
            for k in k0..k0 + 20 {
                m.values_set(VarType::Real, &[vr::LEG_LENGTH.0]);
                m.do_step(k as f64 * 1e-3, 1e-3, v).unwrap();
            }
            m.write_current(v).unwrap();
        };
        step(&mut model, &mut v, 0);
        let estimate = v.vec3(vr::P_EST);
        assert!((estimate - home.p).norm() < 2e-5, "{estimate:?}");
        let saved = model.save_state();
        let mut w = v.clone();
        let mut fresh = ControllerModel::default();
        fresh.restore_state(0.02, &saved, &mut w).unwrap();
        step(&mut model, &mut v, 20);
        step(&mut fresh, &mut w, 20);
        let bits = |x: &[f64]| x.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&v.real), bits(&w.real));

        let mut pose_inputs = v.clone();
        pose_inputs.integer[vr::MEASUREMENT.0 as usize] = 0;
        let e = ControllerModel::default()
            .restore_state(0.02, &saved, &mut pose_inputs)
            .unwrap_err();
        assert!(e.starts_with("parameter 'measurement'"), "{e}");
        let bad = altered(&saved, |s| {
            s.legs.as_mut().unwrap().last = Some(([0.0; 3], [2.0, 0.0, 0.0, 0.0]));
        });
        let e = ControllerModel::default()
            .restore_state(0.02, &bad, &mut v.clone())
            .unwrap_err();
        assert!(e.contains("unit quaternion"), "{e}");
    }

    /// The motion reference unit's delay line and noise generator travel
    /// with a saved state: a fresh instance restored from it commands the
    /// same forces; a unit with another latency refuses the state.
    #[test]
    fn the_motion_reference_unit_travels_with_the_state() {
        let setup = |v: &mut Values| {
            v.set_real(vr::MRU_LATENCY, 0.003);
            v.set_real(vr::MRU_NOISE_V, 1e-3);
            v.set_real(vr::MRU_NOISE_W, 1e-3);
        };
        let mut v = Values::from_start(&INFO);
        setup(&mut v);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        for k in 0..10 {
            let deck = nalgebra::Vector3::new(0.01 * k as f64, 0.0, 0.002);
            v.set_array(vr::BASE_V, &deck);
            model.do_step(k as f64 * 1e-3, 1e-3, &mut v).unwrap();
        }
        model.write_current(&mut v).unwrap();
        let forces = v.array(vr::LEG_FORCE);
        let saved = model.save_state();

        let mut w = Values::from_start(&INFO);
        setup(&mut w);
        w.set_array(vr::BASE_V, &v.vec3(vr::BASE_V));
        let mut fresh = ControllerModel::default();
        fresh.initialize(0.0, &mut w).unwrap();
        fresh.restore_state(0.01, &saved, &mut w).unwrap();
        fresh.write_current(&mut w).unwrap();
        assert_eq!(w.array(vr::LEG_FORCE), forces);
        // Another draw of the noise or another delay line: other forces.
        fresh.do_step(0.01, 1e-3, &mut w).unwrap();
        fresh.write_current(&mut w).unwrap();
        assert_ne!(w.array(vr::LEG_FORCE), forces);

        let mut z = Values::from_start(&INFO);
        let mut ideal = ControllerModel::default();
        ideal.initialize(0.0, &mut z).unwrap();
        let e = ideal.restore_state(0.01, &saved, &mut z).unwrap_err();
        assert!(e.contains("delay line of 3 twists"), "{e}");
    }

    /// The disturbance observer's estimate is its outputs and travels with
    /// a saved state: a fresh instance restored from it commands the same
    /// forces and gives the same estimate; a state whose observer step is
    /// not a length of time is refused naming it.
    #[test]
    fn the_disturbance_observer_travels_with_the_state() {
        let setup = |v: &mut Values| {
            v.set_real(vr::OBSERVER_BANDWIDTH, 20.0);
            v.set_real(vr::ENVELOPE_LAG, 0.005);
        };
        let mut v = Values::from_start(&INFO);
        setup(&mut v);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        for k in 0..20 {
            // The platform drifting up: more force than the model explains.
            v.set_array(vr::V, &nalgebra::Vector3::new(0.0, 0.0, 1e-3 * k as f64));
            model.do_step(k as f64 * 1e-3, 1e-3, &mut v).unwrap();
        }
        model.write_current(&mut v).unwrap();
        let (forces, estimate) = (v.array(vr::LEG_FORCE), v.vec3(vr::DISTURBANCE_FORCE));
        assert!(estimate.z > 0.0, "{estimate}");
        let saved = model.save_state();

        let mut w = Values::from_start(&INFO);
        setup(&mut w);
        w.set_array(vr::V, &v.vec3(vr::V));
        let mut fresh = ControllerModel::default();
        fresh.initialize(0.0, &mut w).unwrap();
        fresh.restore_state(0.02, &saved, &mut w).unwrap();
        fresh.write_current(&mut w).unwrap();
        assert_eq!(w.array(vr::LEG_FORCE), forces);
        assert_eq!(w.vec3(vr::DISTURBANCE_FORCE), estimate);

        let bad = altered(&saved, |s| s.observer.step = -1.0);
        let e = fresh.restore_state(0.02, &bad, &mut w).unwrap_err();
        assert!(e.contains("observer's last step -1"), "{e}");
        // The deck frequency's m0 may not be negative.
        let bad = altered(&saved, |s| s.frequency.m0 = -1.0);
        let e = fresh.restore_state(0.02, &bad, &mut w).unwrap_err();
        assert!(e.contains("deck frequency's averages (m0 -1"), "{e}");
    }

    /// A design file that reads well but whose loop is not certified (a
    /// gain row of the wrong sign, written with a matching checksum, as a
    /// file from another build could be) is solved again and replaced, with
    /// a warning: initialization succeeds with the solved design's
    /// commands, and the directory then holds the good design.
    #[test]
    fn a_stored_design_whose_loop_is_not_certified_is_solved_again_with_a_warning() {
        use stewart_control::control::design_store::{load, save, Stored};
        let dir = std::env::temp_dir().join(format!("uncertified-design-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let setup = |v: &mut Values| {
            v.set_real(vr::DESIGN_FRICTION, 42.5);
            v.text[vr::DESIGN_CACHE_DIR.0 as usize] = dir.to_str().unwrap().to_string();
        };
        let mut v = Values::from_start(&INFO);
        setup(&mut v);
        let params = read_params(&Parameters::from_values(&v), reference(&v)).unwrap();
        let good = params.synthesize().unwrap();
        let mut bad = good.clone();
        bad.translation[2].k = -bad.translation[2].k.clone();
        let key = DesignKey::of(&params);
        save(&dir, &key, &bad).unwrap();
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        let warned = model.take_warnings();
        assert!(
            warned.len() == 1
                && warned[0].contains("solved again and replaced")
                && warned[0].contains("not certified"),
            "{warned:?}"
        );
        assert_eq!(v.integer(vr::DESIGN_SOURCE), 0);
        let k = &model
            .ctrl
            .as_ref()
            .unwrap()
            .gains
            .as_ref()
            .unwrap()
            .translation[2]
            .k;
        assert_eq!(k, &good.translation[2].k);
        match load(&dir, &key, 7) {
            Stored::Found(g) => assert_eq!(g.translation[2].k, good.translation[2].k),
            _ => panic!("the directory does not hold the solved design"),
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A saved controller that does not fit what restores it is refused by
    /// name: a field it does not know, one it lacks, an axis of other
    /// harmonics, a design for a mode that runs none.
    #[test]
    fn a_saved_controller_that_does_not_fit_is_refused_by_name() {
        let mut v = Values::from_start(&INFO);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        model.do_step(0.0, 1e-3, &mut v).unwrap();
        let saved = model.save_state();
        let refused = |bytes: &[u8], w: &Values| {
            let mut w = w.clone();
            ControllerModel::default()
                .restore_state(1e-3, bytes, &mut w)
                .unwrap_err()
        };
        let text = String::from_utf8(saved.clone()).unwrap();
        let unknown = text.replacen('{', "{\"extra\":1,", 1);
        let e = refused(unknown.as_bytes(), &v);
        assert!(
            e.contains("controller state") && e.contains("unknown field `extra`"),
            "{e}"
        );
        let lacking = text.replacen("\"reference_shares\":[1.0,1.0,1.0,1.0,1.0,1.0],", "", 1);
        assert_ne!(lacking, text);
        let e = refused(lacking.as_bytes(), &v);
        assert!(e.contains("missing field `reference_shares`"), "{e}");
        let short = altered(&saved, |s| {
            s.translation[1].pop();
        });
        let e = refused(&short, &v);
        assert!(
            e.contains("an axis has 4 resonant and integral states"),
            "{e}"
        );
        let mut idc = v.clone();
        idc.set_integer(vr::MODE, 1);
        let e = refused(&saved, &idc);
        assert!(
            e.contains("carries a design, but the mode runs none"),
            "{e}"
        );
    }

    /// The design an FMU state carries is sealed with a checksum over the
    /// design parameters and the design: a gain altered in the state (its
    /// CRC recomputed, as the fuzzer does), or a state whose design
    /// parameters were changed under its design, is refused by name.
    #[test]
    fn a_carried_design_altered_or_for_other_parameters_is_refused() {
        let mut v = Values::from_start(&INFO);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        model.do_step(0.0, 1e-3, &mut v).unwrap();
        let saved = model.save_state();
        let mut fresh = ControllerModel::default();
        let mut w = v.clone();
        fresh.restore_state(1e-3, &saved, &mut w).unwrap();
        // One bit of the design's first gain.
        let changed = altered(&saved, |s| s.design[0] ^= 1);
        let e = fresh.restore_state(1e-3, &changed, &mut w).unwrap_err();
        assert!(
            e.contains("the design in the controller state") && e.contains("altered"),
            "{e}"
        );
        let mut other = v.clone();
        other.set_real(vr::DESIGN_FRICTION, 49.0);
        let e = fresh.restore_state(1e-3, &saved, &mut other).unwrap_err();
        assert!(e.contains("other design parameters"), "{e}");
    }

    /// How old the measurement is: 0 once the master sets the pose or the
    /// twist, one step more with every step since (setting other inputs
    /// leaves it). A command read on a stale measurement maps its wrench
    /// through the stance moved forward by that age; the age travels with
    /// the state, and a state with a negative one is refused naming it.
    #[test]
    fn the_measurements_age_counts_the_steps_since_the_pose_was_set() {
        let h = 1e-3;
        let mut v = Values::from_start(&INFO);
        let mut model = ControllerModel::default();
        model.initialize(0.0, &mut v).unwrap();
        v.set_array(vr::W, &nalgebra::Vector3::new(0.3, -0.2, 0.1));
        v.set_array(vr::V, &nalgebra::Vector3::new(0.02, 0.01, -0.01));
        model.values_set(VarType::Real, &[vr::V.element(2).0]);
        assert_eq!(model.measurement_age, 0.0);
        model.do_step(0.0, h, &mut v).unwrap();
        model.values_set(VarType::Real, &[vr::LEG_RATE.element(1).0]);
        assert_eq!(model.measurement_age, h);
        model.write_current(&mut v).unwrap();
        let stale = v.array(vr::LEG_FORCE);
        let c = model.ctrl.as_ref().unwrap();
        let command = |age: f64| {
            c.command(&sensing::top_pose_measurement(&v, age).unwrap().unwrap())
                .unwrap()
        };
        assert_eq!(command(h).leg_force, stale);
        let moved = (command(0.0).leg_force - stale).norm();
        assert!(moved > 1e-6 * stale.norm(), "{moved}");

        let saved = model.save_state();
        let mut w = v.clone();
        let mut fresh = ControllerModel::default();
        fresh.initialize(0.0, &mut w).unwrap();
        fresh.restore_state(h, &saved, &mut w).unwrap();
        assert_eq!(fresh.measurement_age, h);
        fresh.write_current(&mut w).unwrap();
        assert_eq!(w.array(vr::LEG_FORCE), stale);
        let bad = altered(&saved, |s| s.measurement_age = -h);
        let e = fresh.restore_state(h, &bad, &mut w).unwrap_err();
        assert!(e.contains("measurement's age -0.001"), "{e}");

        model.values_set(VarType::Real, &[vr::Q.element(4).0]);
        assert_eq!(model.measurement_age, 0.0);
    }
}
