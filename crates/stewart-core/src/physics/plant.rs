//! The plant: top platform as a rigid body on six actuated legs attached to
//! a moving deck, integrated in the inertial frame (docs/dissertation.md, note 14).
//!
//! State `x = [p (3), v (3), q (4), w (3), f_act (6)]`: reference-point
//! position and velocity (world), attitude quaternion, body-frame angular
//! velocity (3.20), and the actuator forces when the force lag is on.

use super::actuator::ActuatorParams;
use super::geometry::{Geometry, JointLayout};
use super::kinematics::{singular_values, Legs, Pose, Twist};
use super::rigid_body::MassProperties;
use crate::math::{
    euler_from_quat, quat_derivative, quat_from_euler, quat_from_rotation_vector, quat_mul,
    rotation, Quat,
};
pub use crate::params::ParamError;
use crate::params::{check_nonnegative, check_positive, fail};
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};
use std::f64::consts::PI;

/// Most substeps one step may take: bounds the work of a doStep (about
/// 0.1 s).
pub const MAX_SUBSTEPS: usize = 20_000;
/// Smallest substep the parameters may ask for: passive dynamics stiffer
/// than this are refused at initialization.
pub const MIN_SUBSTEP: f64 = 1e-7;

/// How the plant's ODE is integrated over a communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Exponential ETD2RK ([`super::exponential`]): exact for the stiff
    /// leg dampers and the force lag, so one 1 ms step of the default plant
    /// is one substep of two stages.
    #[default]
    Exponential,
    /// Classical explicit RK4 on substeps short enough for the stiffest
    /// passive mode: kept to validate the default against.
    Rk4,
}

impl Integrator {
    /// The modelDescription's code: 0 exponential (ETD2RK), 1 RK4.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Exponential),
            1 => Some(Self::Rk4),
            _ => None,
        }
    }

    pub fn code(self) -> i32 {
        match self {
            Self::Exponential => 0,
            Self::Rk4 => 1,
        }
    }
}

/// Length of the plant's state vector.
pub const STATE_LEN: usize = 19;
pub type StateVector = SVector<f64, STATE_LEN>;

/// Raw plant parameters, as a user sets them (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct PlantParams {
    pub r_t: f64,
    pub r_b: f64,
    pub phi_t: f64,
    pub phi_b: f64,
    pub layout: JointLayout,
    pub mass: f64,
    /// Inertia of the platform about its centre of mass, body frame.
    pub inertia: Matrix3<f64>,
    pub payload_mass: f64,
    /// Payload centre of mass, body frame, from the reference point O_T.
    pub payload_offset: Vector3<f64>,
    /// Payload inertia about its own centre of mass, body frame.
    pub payload_inertia: Matrix3<f64>,
    /// Initial pose of the top platform (home stance).
    pub p0: Vector3<f64>,
    pub rpy0: Vector3<f64>,
    /// Gravity acceleration magnitude; gravity points along world -z.
    pub gravity: f64,
    pub actuator: ActuatorParams,
    /// Upper bound on the internal integration step (s).
    pub max_substep: f64,
    pub integrator: Integrator,
}

impl PlantParams {
    /// The reference plant of the physics tests: Tables 1 and 2 of the dissertation in SI
    /// units on the reference actuator. The FMU's own defaults are its
    /// modelDescription's start values, not these.
    pub fn reference() -> Self {
        Self {
            r_t: 0.125,
            r_b: 0.2,
            phi_t: PI / 2.0,
            phi_b: PI / 4.0,
            layout: JointLayout::Symmetric,
            mass: 1.36,
            inertia: Matrix3::from_diagonal(&Vector3::new(1.705e-4, 1.705e-4, 3.408e-4)),
            payload_mass: 0.0,
            payload_offset: Vector3::zeros(),
            payload_inertia: Matrix3::zeros(),
            p0: Vector3::new(0.0, 0.0, 0.18),
            rpy0: Vector3::zeros(),
            gravity: 9.85,
            actuator: ActuatorParams::reference(),
            max_substep: 1e-3,
            integrator: Integrator::Exponential,
        }
    }
}

/// Validated plant data ready for integration.
#[derive(Clone, Debug)]
pub struct PlantConfig {
    pub geometry: Geometry,
    pub mass: MassProperties,
    pub actuator: ActuatorParams,
    pub gravity: Vector3<f64>,
    pub integrator: Integrator,
    /// Internal step away from the end stops: `max_substep`, or smaller
    /// for RK4 to stay stable against leg friction and the force lag.
    pub substep: f64,
    /// Internal step when a leg is at or near an end stop: short enough to
    /// resolve the stop's spring.
    pub substep_contact: f64,
}

/// Deck state at the start of a communication step: pose and world twist.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseState {
    pub pose: Pose,
    pub twist: Twist,
}

impl BaseState {
    pub fn at_rest() -> Self {
        Self {
            pose: Pose {
                p: Vector3::zeros(),
                q: crate::math::quat_identity(),
            },
            twist: Twist::default(),
        }
    }

    /// The deck state a [`crate::motion::DeckMotion`] sample describes.
    pub fn from_deck(d: &crate::motion::DeckState) -> Self {
        Self {
            pose: Pose { p: d.p, q: d.q },
            twist: Twist { v: d.v, w: d.w },
        }
    }

    /// The deck moved on with constant twist for `s` seconds (first-order
    /// hold of the base inputs inside a communication step).
    pub fn extrapolate(&self, s: f64) -> Pose {
        Pose {
            p: self.pose.p + self.twist.v * s,
            q: quat_mul(
                &quat_from_rotation_vector(&(self.twist.w * s)),
                &self.pose.q,
            ),
        }
    }
}

/// Inputs held over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantInputs {
    /// Commanded actuator forces (N, positive extends).
    pub leg_force: Vector6<f64>,
    pub base: BaseState,
    /// External force on the top platform at O_T, world frame (N).
    pub force_ext: Vector3<f64>,
    /// External torque on the top platform about O_T, body frame (N m).
    pub torque_ext: Vector3<f64>,
}

impl PlantInputs {
    pub fn zero() -> Self {
        Self {
            leg_force: Vector6::zeros(),
            base: BaseState::at_rest(),
            force_ext: Vector3::zeros(),
            torque_ext: Vector3::zeros(),
        }
    }
}

/// The plant's continuous state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState {
    pub p: Vector3<f64>,
    pub v: Vector3<f64>,
    pub q: Quat,
    /// Body-frame angular velocity.
    pub w: Vector3<f64>,
    /// Actuator forces (used when the force lag is on).
    pub f_act: Vector6<f64>,
}

impl PlantState {
    pub fn to_vector(&self) -> StateVector {
        let mut x = StateVector::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&self.p);
        x.fixed_rows_mut::<3>(3).copy_from(&self.v);
        x.fixed_rows_mut::<4>(6).copy_from(&self.q);
        x.fixed_rows_mut::<3>(10).copy_from(&self.w);
        x.fixed_rows_mut::<6>(13).copy_from(&self.f_act);
        x
    }

    pub fn from_vector(x: &StateVector) -> Self {
        Self {
            p: x.fixed_rows::<3>(0).into(),
            v: x.fixed_rows::<3>(3).into(),
            q: x.fixed_rows::<4>(6).into(),
            w: x.fixed_rows::<3>(10).into(),
            f_act: x.fixed_rows::<6>(13).into(),
        }
    }

    pub fn pose(&self) -> Pose {
        Pose {
            p: self.p,
            q: self.q,
        }
    }

    /// World-frame twist of the reference point.
    pub fn twist(&self) -> Twist {
        Twist {
            v: self.v,
            w: rotation(&self.q) * self.w,
        }
    }

    pub fn is_finite(&self) -> bool {
        self.to_vector().iter().all(|x| x.is_finite())
    }
}

/// Everything an observer wants at one instant besides the state.
#[derive(Clone, Debug)]
pub struct PlantOutputs {
    pub rpy: Vector3<f64>,
    pub leg_length: Vector6<f64>,
    pub leg_rate: Vector6<f64>,
    /// Actuator forces after saturation and lag.
    pub leg_force: Vector6<f64>,
    /// Actuator plus passive (friction and end-stop) forces.
    pub leg_force_total: Vector6<f64>,
    /// The top Jacobian at this instant; its singular values are computed
    /// when first asked for ([`Self::sigma_min`], [`Self::condition`]).
    pub jacobian: Matrix6<f64>,
    pub(crate) singular: std::cell::OnceCell<Vector6<f64>>,
    /// Force (world) and torque (world, about the base reference point)
    /// the legs exert on the deck, total leg forces included.
    pub deck_force: Vector3<f64>,
    pub deck_torque: Vector3<f64>,
}

impl PlantOutputs {
    /// Singular values of the top Jacobian, smallest first (computed once).
    pub fn singular_values(&self) -> Vector6<f64> {
        *self
            .singular
            .get_or_init(|| singular_values(&self.jacobian))
    }

    /// Smallest singular value of the top Jacobian.
    pub fn sigma_min(&self) -> f64 {
        self.singular_values()[0]
    }

    /// Condition number of the top Jacobian (`f64::MAX` when singular or
    /// not finite).
    pub fn condition(&self) -> f64 {
        let s = self.singular_values();
        if s[0] > 0.0 {
            s[5] / s[0]
        } else {
            f64::MAX
        }
    }

    /// Is the condition number below `bound`? Certified without the
    /// singular values when `|J|_F |J^-1|_F`, an upper bound of the 2-norm
    /// condition number, is below it (about 1 us saved on each step of a
    /// well-conditioned stance); otherwise decided exactly.
    pub fn condition_below(&self, bound: f64) -> bool {
        if let Some(inverse) = self.jacobian.try_inverse() {
            if self.jacobian.norm() * inverse.norm() < bound {
                return true;
            }
        }
        self.condition() < bound
    }
}

/// Symmetric positive (semi-)definite inertia satisfying the triangle inequality.
fn check_inertia(name: &'static str, i: &Matrix3<f64>, allow_zero: bool) -> Result<(), ParamError> {
    if (i - i.transpose()).norm() > 1e-12 * i.norm().max(1e-300) {
        return fail(name, "inertia tensor is not symmetric");
    }
    let mut e = i.symmetric_eigenvalues();
    e.as_mut_slice().sort_by(|a, b| a.total_cmp(b));
    let tol = 1e-12 * e[2].abs();
    if allow_zero && e.iter().all(|x| x.abs() <= tol) {
        return Ok(());
    }
    if e[0] <= 0.0 && !(allow_zero && e[0] >= -tol) {
        return fail(
            name,
            format!(
                "inertia tensor is not positive definite (smallest principal moment {:.3e} kg m^2)",
                e[0]
            ),
        );
    }
    if e[0] + e[1] < e[2] * (1.0 - 1e-9) {
        return fail(name, "principal moments violate the triangle inequality I1 + I2 >= I3; no rigid body has them");
    }
    Ok(())
}

impl PlantParams {
    /// Validates the parameters and builds the integration data (section 3.2.1 checks).
    pub fn build(&self) -> Result<PlantConfig, ParamError> {
        let geometry = Geometry::checked(self.r_t, self.r_b, self.phi_t, self.phi_b, self.layout)?;
        check_positive("m", self.mass)?;
        check_inertia("I_xx..I_yz", &self.inertia, false)?;
        check_nonnegative("payload_m", self.payload_mass)?;
        check_inertia("payload_I", &self.payload_inertia, true)?;
        if !self.payload_offset.iter().all(|x| x.is_finite()) {
            return fail("payload_r", "offset must be finite");
        }
        if !self.gravity.is_finite() {
            return fail("g", "gravity must be finite");
        }
        check_positive("max_substep", self.max_substep)?;
        self.check_actuator()?;
        let mass = MassProperties::platform(self.mass, self.inertia).with_payload(
            self.payload_mass,
            self.payload_offset,
            self.payload_inertia,
        );
        let home = Legs::new(&geometry, &self.home_pose(), &BaseState::at_rest().pose);
        self.check_home(&home)?;
        let lambda = stiffness_scale(&home, &mass);
        let a = &self.actuator;
        let free = self.stable_substep(lambda, a.friction, 0.0);
        let contact = self.stable_substep(lambda, a.friction + a.stop_damping, a.stop_stiffness);
        self.check_substep(lambda)?;
        Ok(PlantConfig {
            geometry,
            mass,
            actuator: self.actuator.clone(),
            gravity: Vector3::new(0.0, 0.0, -self.gravity),
            integrator: self.integrator,
            substep: free,
            substep_contact: contact.min(free),
        })
    }

    /// Initial pose of the top platform.
    pub fn home_pose(&self) -> Pose {
        Pose {
            p: self.p0,
            q: quat_from_euler(&self.rpy0),
        }
    }

    fn check_actuator(&self) -> Result<(), ParamError> {
        let a = &self.actuator;
        check_nonnegative("actuator_lag", a.lag)?;
        check_nonnegative("leg_friction", a.friction)?;
        check_nonnegative("stop_stiffness", a.stop_stiffness)?;
        check_nonnegative("stop_damping", a.stop_damping)?;
        check_positive("force_limit", a.force_limit)?;
        check_positive("stroke_min", a.stroke_min)?;
        if !(a.stroke_max.is_finite() && a.stroke_max > a.stroke_min) {
            return fail(
                "stroke_max",
                format!(
                    "must exceed stroke_min = {} m, got {}",
                    a.stroke_min, a.stroke_max
                ),
            );
        }
        Ok(())
    }

    fn check_home(&self, legs: &Legs) -> Result<(), ParamError> {
        let s = singular_values(&legs.jacobian_top());
        if s[0] < 1e-6 * s[5] {
            return fail(
                "r_T",
                format!(
                    "singular geometry: the Jacobian loses rank at the home pose (sigma_min/sigma_max = {:.2e}); \
                     r_T = r_B with phi_T = phi_B makes all legs parallel (section 3.2.1)",
                    s[0] / s[5]
                ),
            );
        }
        let a = &self.actuator;
        for (i, l) in legs.length.iter().enumerate() {
            if *l < a.stroke_min || *l > a.stroke_max {
                return fail(
                    "p0",
                    format!(
                        "leg {} is {:.4} m long at the home pose (deck at rest), outside the stroke [{}, {}] m",
                        i + 1,
                        l,
                        a.stroke_min,
                        a.stroke_max
                    ),
                );
            }
        }
        Ok(())
    }

    /// Refuses parameters whose passive dynamics need a substep below
    /// [`MIN_SUBSTEP`], naming the one that sets it.
    fn check_substep(&self, lambda: f64) -> Result<(), ParamError> {
        let a = &self.actuator;
        let explicit = self.integrator == Integrator::Rk4;
        let limits = [
            ("max_substep", self.max_substep),
            (
                "leg_friction",
                if explicit {
                    1.5 / ((a.friction + a.stop_damping) * lambda)
                } else {
                    f64::INFINITY
                },
            ),
            ("stop_stiffness", 0.5 / (a.stop_stiffness * lambda).sqrt()),
            (
                "actuator_lag",
                if a.lag > 0.0 {
                    1.5 * a.lag
                } else {
                    f64::INFINITY
                },
            ),
        ];
        let (name, h) = limits
            .into_iter()
            .map(|(n, h)| (n, if h.is_nan() { 0.0 } else { h }))
            .fold(("max_substep", f64::INFINITY), |m, l| {
                if l.1 < m.1 {
                    l
                } else {
                    m
                }
            });
        if h < MIN_SUBSTEP {
            return fail(name, format!(
                "with the mass, inertia and geometry given, the passive dynamics need an integration substep of {h:.3e} s, below the smallest allowed {MIN_SUBSTEP:e} s (leg damping {} N s/m, stop stiffness {} N/m, lag {} s, stiffness scale {lambda:.3e} 1/kg)",
                a.friction + a.stop_damping, a.stop_stiffness, a.lag
            ));
        }
        Ok(())
    }

    /// Largest substep for the stiffest passive mode: a leg spring `k`
    /// (frequency `sqrt(k lambda)`) is resolved by both integrators; RK4
    /// must also keep leg damping `c` (decay rate `c lambda`) and the force
    /// lag inside its stability region (`h lambda_max <= 1.5`, about 2.8 on
    /// the real axis), which ETD2RK solves exactly.
    fn stable_substep(&self, lambda: f64, damping: f64, stiffness: f64) -> f64 {
        let mut h = self.max_substep;
        if stiffness > 0.0 {
            h = h.min(0.5 / (stiffness * lambda).sqrt());
        }
        if self.integrator == Integrator::Exponential {
            return h;
        }
        if damping > 0.0 {
            h = h.min(1.5 / (damping * lambda));
        }
        if self.actuator.lag > 0.0 {
            h = h.min(1.5 * self.actuator.lag);
        }
        h
    }
}

/// Largest eigenvalue of `J^T J` against the mass matrix at home: a leg
/// damper `c` then decays at most at the rate `c lambda`.
fn stiffness_scale(home: &Legs, mass: &MassProperties) -> f64 {
    let jtj = home.jacobian_top().transpose() * home.jacobian_top();
    generalized_max_eigenvalue(&jtj, &mass.mass_matrix(&Matrix3::identity()))
}

/// Largest `lambda` with `A x = lambda M x` for symmetric `A` and SPD `M`.
fn generalized_max_eigenvalue(a: &Matrix6<f64>, m: &Matrix6<f64>) -> f64 {
    let Some(chol) = m.cholesky() else {
        return f64::INFINITY;
    };
    let l_inv = chol.l().try_inverse().unwrap_or_else(Matrix6::zeros);
    let s = l_inv * a * l_inv.transpose();
    let s = (s + s.transpose()) * 0.5;
    s.symmetric_eigenvalues().max()
}

/// One evaluation of the plant at a state and deck pose.
struct Evaluation {
    legs: Legs,
    rates: Vector6<f64>,
    actuator_force: Vector6<f64>,
    total_force: Vector6<f64>,
}

impl PlantConfig {
    fn evaluate(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        base: &Pose,
        r: &Matrix3<f64>,
    ) -> Evaluation {
        let legs = Legs::with_rotations(&self.geometry, x.p, r, base.p, &rotation(&base.q));
        let top_twist = Twist { v: x.v, w: r * x.w };
        let rates = legs.rates(&top_twist, &u.base.twist);
        let a = &self.actuator;
        let actuator_force = if a.lag > 0.0 {
            x.f_act
        } else {
            u.leg_force.map(|f| a.saturate(f))
        };
        let mut total_force = actuator_force;
        for i in 0..6 {
            total_force[i] += a.passive_force(legs.length[i], rates[i]);
        }
        Evaluation {
            legs,
            rates,
            actuator_force,
            total_force,
        }
    }

    /// State derivative (3.19)-(3.20) with the legs' forces, the deck at `base`.
    pub fn derivative(&self, x: &PlantState, u: &PlantInputs, base: &Pose) -> PlantState {
        self.derivative_and_legs(x, u, base).0
    }

    /// [`Self::derivative`] and the legs it was computed with.
    pub(crate) fn derivative_and_legs(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        base: &Pose,
    ) -> (PlantState, Legs) {
        let r = rotation(&x.q);
        let e = self.evaluate(x, u, base, &r);
        let (f_legs, tau_legs_world) = e.legs.wrench_on_top(&e.total_force);
        let force = f_legs + u.force_ext;
        let torque = r.transpose() * tau_legs_world + u.torque_ext;
        let (a, wdot) = self
            .mass
            .accelerations(&r, &x.w, &force, &torque, &self.gravity);
        let act = &self.actuator;
        let f_act = if act.lag > 0.0 {
            Vector6::from_fn(|i, _| act.lag_rate(x.f_act[i], u.leg_force[i]))
        } else {
            Vector6::zeros()
        };
        let dx = PlantState {
            p: x.v,
            v: a,
            q: quat_derivative(&x.q, &x.w),
            w: wdot,
            f_act,
        };
        (dx, e.legs)
    }

    /// May a leg touch an end stop within the next `h` seconds?
    pub(crate) fn near_stop(&self, x: &PlantState, u: &PlantInputs, h: f64) -> bool {
        let a = &self.actuator;
        if a.stop_stiffness == 0.0 && a.stop_damping == 0.0 {
            return false;
        }
        let r = rotation(&x.q);
        let e = self.evaluate(x, u, &u.base.pose, &r);
        (0..6).any(|i| {
            let reach = 2.0 * e.rates[i].abs() * h + 1e-4;
            e.legs.length[i] < a.stroke_min + reach || e.legs.length[i] > a.stroke_max - reach
        })
    }

    /// The initial state: at rest at `pose`, actuators holding `u`'s command.
    pub fn initial_state(&self, pose: &Pose, u: &PlantInputs) -> PlantState {
        PlantState {
            p: pose.p,
            v: Vector3::zeros(),
            q: pose.q,
            w: Vector3::zeros(),
            f_act: u.leg_force.map(|f| self.actuator.saturate(f)),
        }
    }

    /// Observed quantities at state `x` (deck at the inputs' pose).
    pub fn outputs(&self, x: &PlantState, u: &PlantInputs) -> PlantOutputs {
        let r = rotation(&x.q);
        let e = self.evaluate(x, u, &u.base.pose, &r);
        let (deck_force, deck_torque) = e.legs.wrench_on_base(&e.total_force);
        PlantOutputs {
            deck_force,
            deck_torque,
            rpy: euler_from_quat(&x.q),
            leg_length: Vector6::from_column_slice(&e.legs.length),
            leg_rate: e.rates,
            leg_force: e.actuator_force,
            leg_force_total: e.total_force,
            jacobian: e.legs.jacobian_top(),
            singular: std::cell::OnceCell::new(),
        }
    }

    /// Leg forces that hold the platform's weight through the current
    /// Jacobian (the "uncontrolled" case, docs/dissertation.md, note 19): `J_T^T f = [M g_up; c × M g_up]`.
    pub fn gravity_compensation(&self, x: &PlantState, base: &Pose) -> Option<Vector6<f64>> {
        let r = rotation(&x.q);
        let legs = Legs::with_rotations(&self.geometry, x.p, &r, base.p, &rotation(&base.q));
        let lift = -self.gravity * self.mass.mass;
        let torque = (r * self.mass.com).cross(&lift);
        let w = Vector6::new(lift.x, lift.y, lift.z, torque.x, torque.y, torque.z);
        legs.jacobian_top().transpose().lu().solve(&w)
    }
}
