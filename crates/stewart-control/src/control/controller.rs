//! The discrete controller the StewartController FMU runs: the proposed
//! resonant LMI / L2-gain controller, the inverse dynamics controller
//! (4.84)-(4.88) and plain gravity compensation, coupled to six leg forces
//! through the pseudo-inverse of J^T (4.83). It runs a design it is given
//! ([`super::synthesis`], kept by [`super::design_cache`]).

use super::allocation::{within_limit, Allocation};
use super::coupling::{couple_wrench, wrench_map};
use super::frequency::FrequencyEstimate;
use super::friction::{FrictionEstimate, FrictionEstimation};
use super::internal_model::{axis_feedback, InternalModel};
use super::mru::MruState;
use super::observer::{ObserverModel, ObserverState};
use super::params::{ControllerParams, Mode};
use super::signals::{Command, Measurement};
use super::stroke::{Shares, HELD};
use super::synthesis::Gains;
use nalgebra::{DVector, Matrix3, Vector3, Vector6};
use stewart_core::math::{error_quat, euler_from_quat, quat_vec, Quat};
use stewart_core::physics::kinematics::{Legs, Pose, Twist};

/// The controller's dynamic state: resonant and integral states per axis
/// (translation, rotation) and the IDC integrals.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerState {
    pub trans: [DVector<f64>; 3],
    pub rot: [DVector<f64>; 3],
    pub idc_integral: Vector6<f64>,
    /// The reference governor's shares, per degree of freedom
    /// ([`super::stroke::DEGREES_OF_FREEDOM`]; all 1: the user's reference).
    pub reference_shares: Shares,
    /// The legs' friction as estimated online.
    pub friction: FrictionEstimate,
    /// The motion reference unit's delay line and noise generator.
    pub mru: MruState,
    /// The disturbance observer's state.
    pub observer: ObserverState,
    /// The deck frequency's averages.
    pub frequency: FrequencyEstimate,
}

pub struct Controller {
    pub params: ControllerParams,
    /// The design it runs: the proposed mode's gains, none in the others.
    pub gains: Option<Gains>,
    state: ControllerState,
    /// The disturbance observer's nominal model, fixed at initialization
    /// as the design is (a reference that moves later does not move it).
    observer: Option<ObserverModel>,
    /// The last command and what it was computed from (the measurement and
    /// the reference; the state has not changed since): a step's
    /// anti-windup check reuses the command its outputs were written from.
    remembered: Option<(Measurement, Vector3<f64>, Quat, Command)>,
}

impl Controller {
    /// The loop of `params` running the design `gains` (computed apart,
    /// [`super::design_cache::design`]), at rest: the proposed mode needs
    /// its gains, the other modes run none.
    pub fn new(params: ControllerParams, gains: Option<Gains>) -> Result<Self, String> {
        params.validate().map_err(|e| e.to_string())?;
        let gains = match (params.mode, gains) {
            (Mode::Proposed, None) => {
                return Err("the proposed mode needs its design's gains".into())
            }
            (Mode::Proposed, g) => g,
            _ => None,
        };
        let n = 2 * params.harmonics.len() + 1;
        Ok(Self {
            gains,
            state: ControllerState {
                trans: std::array::from_fn(|_| DVector::zeros(n)),
                rot: std::array::from_fn(|_| DVector::zeros(n)),
                idc_integral: Vector6::zeros(),
                reference_shares: HELD,
                friction: params
                    .friction_estimation
                    .unwrap_or_else(FrictionEstimation::reference)
                    .start(params.friction_prior()),
                mru: params.mru.start(),
                observer: ObserverState::default(),
                frequency: FrequencyEstimate::default(),
            },
            remembered: None,
            observer: params.observer_model(),
            params,
        })
    }

    pub fn state(&self) -> &ControllerState {
        &self.state
    }

    /// The controller with another design in place of its own (a stored
    /// design solved again); the state is the one [`Self::new`] starts.
    pub fn with_design(self, gains: Gains) -> Self {
        Self {
            gains: Some(gains),
            remembered: None,
            ..self
        }
    }

    /// Replaces the dynamic state (a restored FMU state).
    pub fn set_state(&mut self, state: ControllerState) {
        self.state = state;
        self.remembered = None;
    }

    /// [`Self::command`], remembered until the state, the measurement or the
    /// reference changes.
    pub fn command_remembered(&mut self, m: &Measurement) -> Result<Command, String> {
        if let Some(c) = self.remembered_for(m) {
            return Ok(c.clone());
        }
        let c = self.command(m)?;
        self.remembered = Some((*m, self.params.p_ref, self.params.q_ref, c.clone()));
        Ok(c)
    }

    fn remembered_for(&self, m: &Measurement) -> Option<&Command> {
        match &self.remembered {
            Some((at, p_ref, q_ref, c))
                if at == m && *p_ref == self.params.p_ref && *q_ref == self.params.q_ref =>
            {
                Some(c)
            }
            _ => None,
        }
    }

    /// The reference the loop acts on: the user's, or while the deck moves
    /// beyond what the stroke compensates, the governed one (a share of the
    /// way from riding with the deck). Only the feedback modes govern it.
    pub fn reference(&self, base: &Pose) -> Pose {
        let user = Pose {
            p: self.params.p_ref,
            q: self.params.q_ref,
        };
        match self.params.mode {
            Mode::GravityOnly => user,
            _ => self
                .params
                .stroke
                .reference(&user, base, &self.state.reference_shares),
        }
    }

    /// Errors the internal models integrate: `e = r - y` per axis, from
    /// `reference`.
    fn errors_from(&self, m: &Measurement, reference: &Pose) -> (Vector3<f64>, Vector3<f64>, Quat) {
        let mut qe = error_quat(&reference.q, &m.q);
        if qe[0] < 0.0 {
            qe = -qe; // the same attitude; the L2 law is designed around eta = +1
        }
        (m.p - reference.p, quat_vec(&qe), qe)
    }

    /// The command from the current measurement and state (no state change).
    pub fn command(&self, m: &Measurement) -> Result<Command, String> {
        let governed = self.reference(&m.base);
        let (_, eps, _) = self.errors_from(m, &governed);
        let p = &self.params;
        let (fb_force, fb_torque) = self.feedback(m, &governed)?;
        let lift = Vector3::new(0.0, 0.0, p.mass * p.gravity);
        let feedback = stacked(&(fb_force - lift), &fb_torque);
        let disturbance = match &self.observer {
            Some(o) => o.estimate(&self.state.observer, &velocities(m)),
            None => Vector6::zeros(),
        };
        let force = fb_force - disturbance.fixed_rows::<3>(0);
        let torque = fb_torque - disturbance.fixed_rows::<3>(3);
        let (legs, jt, mut w) = wrench_map(&p.geometry, m, &force, &torque)?;
        if p.mode != Mode::GravityOnly {
            w += jt * self.feedforward(&legs, &m.base_twist, m.age);
        }
        let exact = couple_wrench(&jt, &w)?;
        let (leg_force, allocation) = within_limit(&jt, &w, exact, p.force_limit);
        Ok(Command {
            leg_force,
            force,
            torque,
            position_error: m.p - p.p_ref,
            attitude_error: if self.state.reference_shares == HELD {
                eps
            } else {
                self.errors_from(
                    m,
                    &Pose {
                        p: p.p_ref,
                        q: p.q_ref,
                    },
                )
                .1
            },
            allocation,
            feedback,
            disturbance,
        })
    }

    /// The feedback's force (world frame, gravity compensation included)
    /// and torque (body frame) toward `governed`, before the disturbance
    /// estimate and the feedforward.
    fn feedback(
        &self,
        m: &Measurement,
        governed: &Pose,
    ) -> Result<(Vector3<f64>, Vector3<f64>), String> {
        let (ep, eps, qe) = self.errors_from(m, governed);
        let p = &self.params;
        let lift = Vector3::new(0.0, 0.0, p.mass * p.gravity);
        let i_m = Matrix3::from_diagonal(&p.inertia);
        Ok(match p.mode {
            Mode::GravityOnly => (lift, Vector3::zeros()),
            Mode::Proposed => {
                let g = self.gains.as_ref().ok_or("gains not synthesized")?;
                let s = self.resonator_scale();
                let u_f = Vector3::from_fn(|k, _| {
                    axis_feedback(&g.translation[k], s, ep[k], m.v[k], &self.state.trans[k])
                });
                let u_t2 = Vector3::from_fn(|k, _| {
                    axis_feedback(&g.rotation[k], s, eps[k], m.w[k], &self.state.rot[k])
                });
                (u_f + lift, p.l2.torque(&qe, &m.w) + u_t2)
            }
            Mode::InverseDynamics => {
                // (4.86)-(4.87) with X_ref constant: u = M (Kp e + Kd (0 - X') + Ki int e) + h.
                let e_rot = euler_from_quat(&governed.q) - euler_from_quat(&m.q);
                let int = &self.state.idc_integral;
                let acc = -ep * p.kp - m.v * p.kd + int.fixed_rows::<3>(0) * p.ki;
                let alpha = e_rot * p.kp - m.w * p.kd + int.fixed_rows::<3>(3) * p.ki;
                (acc * p.mass + lift, i_m * alpha + m.w.cross(&(i_m * m.w)))
            }
        })
    }

    /// Advances the resonant and integral states over `h` with the errors at
    /// the start of the step held (exact ZOH for the resonators, forward
    /// Euler for the integrators, which is exact for a held input).
    ///
    /// Anti-windup: while the command of this step (from `m` and the state
    /// before it) needs the force limit, the resonant and integral states
    /// hold (conditional integration), so none of them winds up while the
    /// legs cannot follow.
    pub fn advance(&mut self, m: &Measurement, h: f64) {
        // This step's command: how it was bounded and its feedback.
        let commanded = match self.remembered_for(m) {
            Some(c) => Ok((c.allocation, c.feedback)),
            None => self.command(m).map(|c| (c.allocation, c.feedback)),
        };
        let limited = matches!(commanded, Ok((a, _)) if a != Allocation::Exact);
        let reference = self.reference(&m.base);
        // The resonators' frequencies of this step's command, from the
        // estimate before this step updates it.
        let scale = self.resonator_scale();
        self.govern(m, h);
        self.estimate_friction(m, h);
        self.estimate_frequency(m, h);
        self.params
            .mru
            .advance(&mut self.state.mru, &m.base_twist, h);
        self.remembered = None;
        if limited {
            return;
        }
        if let (Some(o), Ok((_, u_fb))) = (self.observer, commanded) {
            o.advance(&mut self.state.observer, &u_fb, &velocities(m), h);
        }
        let (ep, eps, _) = self.errors_from(m, &reference);
        let model = InternalModel {
            harmonics: &self.params.harmonics,
            scale,
            rotation_form: self.params.scheduled_resonators(),
        };
        let advance_axis = |x: &mut DVector<f64>, e: f64| model.advance(x, e, h);
        for k in 0..3 {
            advance_axis(&mut self.state.trans[k], -ep[k]);
            advance_axis(&mut self.state.rot[k], -eps[k]);
        }
        let e_rot = euler_from_quat(&reference.q) - euler_from_quat(&m.q);
        for k in 0..3 {
            self.state.idc_integral[k] += -ep[k] * h;
            self.state.idc_integral[3 + k] += e_rot[k] * h;
        }
    }
}

impl Controller {
    /// The reference governor's step: the share the deck at `m` leaves
    /// reachable, dropped to at once, recovered toward at its rate.
    fn govern(&mut self, m: &Measurement, h: f64) {
        if self.params.mode == Mode::GravityOnly {
            return;
        }
        let user = Pose {
            p: self.params.p_ref,
            q: self.params.q_ref,
        };
        let (band, geometry) = (&self.params.stroke, &self.params.geometry);
        // The deck's twist as the motion reference unit reads it.
        let twist = self.params.mru.reading(&self.state.mru, &m.base_twist);
        let target = band.feasible_shares(geometry, &user, &m.base, &twist);
        self.state.reference_shares = band.next_shares(
            geometry,
            &user,
            &m.base,
            &twist,
            &self.state.reference_shares,
            &target,
            h,
        );
    }
}

impl Controller {
    /// Deck-motion feedforward: per leg, the friction force the deck's
    /// motion alone drives through it, `c l_dot_deck` with `l_dot_deck = J_B
    /// [v_B; w_B]` (3.12, the top held still), to be added to the leg's
    /// command. The plant's leg force is `u - c l_dot` with `l_dot = J_T
    /// nu_T + J_B nu_B`: with the feedforward the deck's part cancels and
    /// the legs' friction acts only on the platform's own motion, which the
    /// design model has. It depends on no state of the loop, so it leaves
    /// the loop's poles (and their certificate) as they are. The twist is
    /// the motion reference unit's reading of `deck` (bias, noise, latency),
    /// extrapolated over the measurement's `age` besides the lead.
    fn feedforward(&self, legs: &Legs, deck: &Twist, age: f64) -> Vector6<f64> {
        match self.params.feedforward_friction {
            Some(_) => {
                let sensed = self.params.mru.reading_ahead(&self.state.mru, deck, age);
                legs.jacobian_base() * sensed.as_vector6() * self.feedforward_friction()
            }
            None => Vector6::zeros(),
        }
    }

    /// The friction the feedforward cancels: the online estimate, or
    /// without one `feedforward_friction`.
    pub fn feedforward_friction(&self) -> f64 {
        match self.params.friction_estimation {
            Some(_) => self.state.friction.value,
            None => self.params.friction_prior(),
        }
    }

    /// The deck frequency's step: the legs' motion the deck at `m` gives
    /// them with the platform held at the user's reference.
    fn estimate_frequency(&mut self, m: &Measurement, h: f64) {
        let p = &self.params;
        let held = Pose {
            p: p.p_ref,
            q: p.q_ref,
        };
        let legs = Legs::new(&p.geometry, &held, &m.base);
        let rates = legs.jacobian_base() * m.base_twist.as_vector6();
        let lengths = Vector6::from(legs.length);
        p.frequency_estimation
            .update(&mut self.state.frequency, &lengths, &rates, h);
    }

    /// The deck motion's dominant frequency (rad/s), 0 before it moved.
    pub fn deck_frequency(&self) -> f64 {
        self.params
            .frequency_estimation
            .frequency(&self.state.frequency)
    }

    /// Where scheduled resonators are: the deck frequency over the first
    /// resonant frequency, within `[1 / resonator_range, resonator_range]`;
    /// 1 for fixed resonators and before the deck moved.
    pub fn resonator_scale(&self) -> f64 {
        let range = self.params.resonator_range;
        let (Some(nominal), true) = (
            self.params.harmonics.first(),
            self.params.scheduled_resonators(),
        ) else {
            return 1.0;
        };
        match self.deck_frequency() {
            f if f > 0.0 => (f / nominal).clamp(1.0 / range, range),
            _ => 1.0,
        }
    }

    /// The first resonant frequency in use (rad/s): `sigma_r` times
    /// [`Self::resonator_scale`].
    pub fn resonator_frequency(&self) -> f64 {
        self.params
            .harmonics
            .first()
            .map_or(0.0, |w| w * self.resonator_scale())
    }

    /// The friction estimate's step from the legs' sensors at `m`.
    fn estimate_friction(&mut self, m: &Measurement, h: f64) {
        if let Some(e) = &self.params.friction_estimation {
            let stroke = (self.params.stroke.min, self.params.stroke.max);
            e.update(&mut self.state.friction, &m.legs, stroke, h);
        }
    }
}

/// `[a; b]`.
fn stacked(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// The axes' velocities: world `v`, body `w`.
fn velocities(m: &Measurement) -> Vector6<f64> {
    stacked(&m.v, &m.w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The loop of `params` with the design the cache gives it.
    fn designed(params: ControllerParams) -> Controller {
        let gains = super::super::design_cache::design(&params, None)
            .unwrap()
            .map(|(g, _)| g);
        Controller::new(params, gains).unwrap()
    }

    /// Anti-windup: a measurement whose command needs the force limit (3 N,
    /// just above each leg's share of the weight, about 2.5 N; the platform
    /// 30 mm low and falling) leaves every resonant and integral state where
    /// it was; within the limit they integrate as before.
    #[test]
    fn states_hold_while_the_force_limit_acts() {
        let params = ControllerParams {
            force_limit: 3.0,
            ..ControllerParams::reference()
        };
        let mut c = designed(params);
        let mut m = Measurement::at_rest(0.18);
        m.p.z -= 0.03;
        m.v.z = -0.5;
        let cmd = c.command(&m).unwrap();
        assert_eq!(cmd.allocation, Allocation::Bounded);
        assert!(cmd.leg_force.amax() <= 3.0);
        for _ in 0..100 {
            c.advance(&m, 1e-3);
        }
        let frozen = c.state.clone();
        assert!(frozen
            .trans
            .iter()
            .chain(&frozen.rot)
            .all(|x| x.iter().all(|v| *v == 0.0)));
        m.p.z += 0.0299;
        m.v.z = 0.0;
        assert_eq!(c.command(&m).unwrap().allocation, Allocation::Exact);
        c.advance(&m, 1e-3);
        assert!(
            c.state.trans[2].iter().any(|v| *v != 0.0),
            "integrates again"
        );
    }

    /// The remembered command is the command: for the same measurement and
    /// reference, until the state advances or is replaced.
    #[test]
    fn a_remembered_command_is_forgotten_when_anything_it_rests_on_changes() {
        let mut c = designed(ControllerParams::reference());
        let m = Measurement {
            p: Vector3::new(0.001, -0.002, 0.181),
            ..Measurement::at_rest(0.18)
        };
        let first = c.command_remembered(&m).unwrap();
        assert_eq!(first.leg_force, c.command(&m).unwrap().leg_force);
        c.advance(&m, 1e-3);
        let after = c.command_remembered(&m).unwrap();
        assert_eq!(after.leg_force, c.command(&m).unwrap().leg_force);
        assert_ne!(
            after.leg_force, first.leg_force,
            "the integral moved the command"
        );
        c.params.p_ref.z += 0.001;
        assert_eq!(
            c.command_remembered(&m).unwrap().leg_force,
            c.command(&m).unwrap().leg_force
        );
        let moved = Measurement {
            v: Vector3::new(0.01, 0.0, 0.0),
            ..m
        };
        assert_eq!(
            c.command_remembered(&moved).unwrap().leg_force,
            c.command(&moved).unwrap().leg_force
        );
        let zero = designed(ControllerParams::reference()).state().clone();
        c.set_state(zero);
        assert_eq!(
            c.command_remembered(&m).unwrap().leg_force,
            c.command(&m).unwrap().leg_force
        );
    }

    #[test]
    fn at_the_reference_every_mode_only_holds_the_weight() {
        for mode in [Mode::Proposed, Mode::InverseDynamics, Mode::GravityOnly] {
            let c = designed(ControllerParams {
                mode,
                ..ControllerParams::reference()
            });
            let cmd = c.command(&Measurement::at_rest(0.18)).unwrap();
            assert!(
                (cmd.force - Vector3::new(0.0, 0.0, 1.36 * 9.85)).norm() < 1e-9,
                "{mode:?}"
            );
            assert!(cmd.torque.norm() < 1e-12);
        }
    }
}
