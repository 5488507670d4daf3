//! The discrete controller the StewartController FMU runs: the proposed
//! resonant LMI / L2-gain controller, the inverse dynamics controller
//! (4.84)-(4.88) and plain gravity compensation, coupled to six leg forces
//! through the pseudo-inverse of J^T (4.83).

use super::allocation::{within_limit, Allocation};
use super::frequency::{FrequencyEstimate, FrequencyEstimation};
use super::friction::{FrictionEstimate, FrictionEstimation, LegSensors};
use super::mru::{MruModel, MruState};
use super::observer::{ObserverModel, ObserverState};
use super::region::Region;
use super::robust::Envelope;
use super::rotational::{synthesize_rotational, L2Params, RotationalSpec};
use super::stroke::StrokeBand;
use super::translational::{
    balancing, reduced_axis, synthesize_axis, synthesize_robust, AxisDesign, AxisSpec, Objective,
};
use nalgebra::{DVector, Matrix3, Matrix6, Vector3, Vector6};
use std::f64::consts::PI;
use stewart_core::math::{
    error_quat, euler_from_quat, quat_from_rotation_vector, quat_mul, quat_vec, rotation, Quat,
};
use stewart_core::params::{check_finite, check_nonnegative, check_positive, fail, ParamError};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose, Twist};

/// What computes the leg forces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Resonant LMI translation (Theorem 4.1) and L2 + resonant LMI rotation (4.82).
    Proposed,
    /// Inverse dynamics controller (4.84)-(4.88).
    InverseDynamics,
    /// Gravity through the current Jacobian only (the uncontrolled case, docs/dissertation.md, note 19).
    GravityOnly,
}

impl Mode {
    pub fn from_code(c: i32) -> Option<Self> {
        [Self::Proposed, Self::InverseDynamics, Self::GravityOnly]
            .get(usize::try_from(c).ok()?)
            .copied()
    }
}

/// Which synthesis a positive design friction selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Design {
    /// One gain per axis for the whole [`Envelope`] ([`super::robust`]).
    Robust,
    /// Reduced models at +-50 % of the design friction (the design before
    /// the robust one).
    FrictionAware,
}

impl Design {
    pub fn from_code(c: i32) -> Option<Self> {
        [Self::Robust, Self::FrictionAware]
            .get(usize::try_from(c).ok()?)
            .copied()
    }
}

/// Controller parameters (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerParams {
    pub mode: Mode,
    pub mass: f64,
    pub inertia: Vector3<f64>,
    pub gravity: f64,
    pub geometry: Geometry,
    /// Nominal leg friction of the design model (N s/m). Positive: the
    /// friction-aware design on reduced models robust to +-50 % of it (the
    /// default, 50, matches the plant's default). 0: the dissertation's exact
    /// design, ideal actuators and Table 3 (Theorems 4.1 and 4.3 as printed).
    pub design_friction: f64,
    /// The synthesis for a positive design friction.
    pub design: Design,
    /// The plants the robust design holds for.
    pub envelope: Envelope,
    /// Resonant frequencies (rad/s), translation and rotation.
    pub harmonics: Vec<f64>,
    pub region_translation: Region,
    pub region_rotation: Region,
    pub l2: L2Params,
    /// IDC gains (Tables 4 and 5), the same for all six degrees of freedom.
    pub kp: f64,
    pub kd: f64,
    pub ki: f64,
    pub p_ref: Vector3<f64>,
    pub q_ref: Quat,
    /// A directory that keeps solved designs for other processes (see
    /// `design_store`); not a design input.
    pub design_cache_dir: Option<std::path::PathBuf>,
    /// Largest leg force commanded, each leg, either sign (N); not a
    /// design input ([`super::allocation`]).
    pub force_limit: f64,
    /// The band the reference governor keeps the legs in; not a design
    /// input ([`super::stroke`]).
    pub stroke: StrokeBand,
    /// Leg friction the deck-motion feedforward cancels (N s/m); `None`:
    /// no feedforward. Not a design input: it acts outside the loop.
    /// With [`Self::friction_estimation`] it is the estimate's prior.
    pub feedforward_friction: Option<f64>,
    /// The online friction estimate the feedforward uses ([`super::friction`]);
    /// `None`: the feedforward uses `feedforward_friction` as given.
    pub friction_estimation: Option<FrictionEstimation>,
    /// The motion reference unit's errors on the deck twist the
    /// feedforward acts on ([`super::mru`]); the default is ideal.
    pub mru: MruModel,
    /// The disturbance observer's bandwidth (rad/s, [`super::observer`]);
    /// 0: no observer. It acts in the proposed mode only and is part of the
    /// loop the sampled certificate checks.
    pub observer_bandwidth: f64,
    /// The deck motion's dominant frequency estimate ([`super::frequency`]).
    pub frequency_estimation: FrequencyEstimation,
    /// Scheduled resonators: above 1 the resonators follow the deck
    /// frequency estimate within `[1 / range, range]` times their nominal
    /// frequencies, with gains from a design certified over that range
    /// ([`super::robust`]); 1: fixed at `harmonics`.
    pub resonator_range: f64,
}

impl Default for ControllerParams {
    fn default() -> Self {
        let sigma = 0.4 * PI;
        Self {
            mode: Mode::Proposed,
            mass: 1.36,
            inertia: Vector3::new(1.705e-4, 1.705e-4, 3.408e-4),
            gravity: 9.85,
            geometry: Geometry::table2(),
            design_friction: 50.0,
            design: Design::Robust,
            envelope: Envelope::default(),
            harmonics: vec![sigma, 2.0 * sigma],
            region_translation: Region::TABLE3_TRANSLATION,
            region_rotation: Region::TABLE3_ROTATION,
            l2: L2Params::TABLE3,
            kp: 250.0,
            kd: 50.0,
            ki: 10.0,
            p_ref: Vector3::new(0.0, 0.0, 0.18),
            q_ref: stewart_core::math::quat_identity(),
            design_cache_dir: None,
            force_limit: 500.0,
            stroke: StrokeBand::default(),
            feedforward_friction: Some(50.0),
            friction_estimation: Some(FrictionEstimation::default()),
            mru: MruModel::default(),
            observer_bandwidth: 0.0,
            frequency_estimation: FrequencyEstimation::default(),
            resonator_range: 1.0,
        }
    }
}

/// The longest a design's synthesis may take (s), over all of its LMI
/// solves: the bound README states for an initialization that solves a
/// design. The slowest design of the declared ranges (four harmonics)
/// takes about a third of it on a 2-core machine.
pub const DESIGN_TIME_LIMIT: f64 = 120.0;

/// Widest [`ControllerParams::resonator_range`]: the resonators may move a
/// decade either way.
pub const MAX_RESONATOR_RANGE: f64 = 10.0;

/// The synthesized gains and what they achieve.
#[derive(Clone, Debug)]
pub struct Gains {
    /// Per axis x, y, z: `u_F,k = K_k [e_p, v, resonant..., integral]`.
    pub translation: [AxisDesign; 3],
    /// Per body axis: `u_tau2,k = K_rt,k [eps, w, resonant..., integral]`.
    pub rotation: [AxisDesign; 3],
    /// Largest mu over the three translational axes.
    pub mu: f64,
    /// Largest real part over all closed-loop poles (the slowest).
    pub slowest_pole: f64,
    pub solve_time: f64,
}

/// Nominal passive damping at home, per axis: the diagonal of `J^T C J`
/// (translation `c sum n_k^2`, rotation `c sum (r x n)_k^2`).
pub fn passive_damping(geometry: &Geometry, home: &Pose, friction: f64) -> Vector6<f64> {
    let base = Pose {
        p: Vector3::zeros(),
        q: stewart_core::math::quat_identity(),
    };
    let j = Legs::new(geometry, home, &base).jacobian_top();
    (j.transpose() * j * friction).diagonal()
}

impl ControllerParams {
    /// Checks every parameter that has a physical or design meaning; the
    /// error names the parameter as the modelDescription does. The geometry
    /// is checked where it is built ([`Geometry::checked`]), the L2 constants
    /// against (4.39) by [`Self::synthesize`].
    pub fn validate(&self) -> Result<(), ParamError> {
        check_positive("m", self.mass)?;
        self.stroke.validate()?;
        for (name, i) in ["I_xx", "I_yy", "I_zz"]
            .into_iter()
            .zip(self.inertia.iter())
        {
            check_positive(name, *i)?;
        }
        check_finite("g", self.gravity)?;
        check_nonnegative("design_friction", self.design_friction)?;
        self.envelope.validate()?;
        if self.harmonics.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
            return fail(
                "sigma_r",
                format!(
                    "resonant frequencies must be positive and finite, got {:?} rad/s",
                    self.harmonics
                ),
            );
        }
        check_positive("force_limit", self.force_limit)?;
        if let Some(c) = self.feedforward_friction {
            check_nonnegative("feedforward_friction", c)?;
        }
        self.mru.validate()?;
        check_nonnegative("observer_bandwidth", self.observer_bandwidth)?;
        check_positive("frequency_memory", self.frequency_estimation.memory)?;
        self.check_resonator_range()?;
        if let Some(e) = &self.friction_estimation {
            check_positive("friction_memory", e.memory)?;
            check_nonnegative("friction_estimate_limit", e.max)?;
            if self.friction_prior() > e.max {
                return fail(
                    "friction_estimate_limit",
                    format!(
                        "{} N s/m is below the estimate's prior {} N s/m (feedforward_friction)",
                        e.max,
                        self.friction_prior()
                    ),
                );
            }
        }
        check_nonnegative("Kp", self.kp)?;
        check_nonnegative("Kd", self.kd)?;
        check_nonnegative("Ki", self.ki)?;
        Ok(())
    }

    /// `resonator_range` is at least 1, at most [`MAX_RESONATOR_RANGE`], and
    /// above 1 only where a design schedules its gains (the robust one).
    fn check_resonator_range(&self) -> Result<(), ParamError> {
        let r = self.resonator_range;
        if !(r.is_finite() && (1.0..=MAX_RESONATOR_RANGE).contains(&r)) {
            return fail(
                "resonator_range",
                format!("must be in [1, {MAX_RESONATOR_RANGE}], got {r}"),
            );
        }
        if r > 1.0 && !self.robust_design() {
            return fail(
                "resonator_range",
                format!("{r}: scheduled resonators need the robust design (mode 0, design 0, design_friction > 0)"),
            );
        }
        Ok(())
    }

    /// Whether the resonators follow the deck frequency (`resonator_range`
    /// above 1), their pairs in the rotation form and the gains scheduled.
    pub fn scheduled_resonators(&self) -> bool {
        self.resonator_range > 1.0
    }

    /// Whether [`Self::synthesize`] solves the robust design.
    fn robust_design(&self) -> bool {
        self.mode == Mode::Proposed && self.design == Design::Robust && self.design_friction > 0.0
    }

    /// The leg friction of the observer's nominal model: the envelope's
    /// lowest for the robust design (below its bandwidth the observer makes
    /// the plant look like the envelope's least damped one, a plant the
    /// LMIs' one `Q` certifies; at the design friction the sampled loop is
    /// unstable under Jacobi exchange from 60 rad/s on, at the lowest not
    /// below 200 rad/s), else the design's.
    pub fn observer_friction(&self) -> f64 {
        match self.design {
            Design::Robust if self.design_friction > 0.0 => {
                self.design_friction * self.envelope.friction.0
            }
            _ => self.design_friction,
        }
    }

    /// The disturbance observer's nominal model (the design's mass and
    /// inertia, the passive damping at home at [`Self::observer_friction`]),
    /// or `None` when it is off or the mode has no feedback it could join.
    pub fn observer_model(&self) -> Option<ObserverModel> {
        if self.observer_bandwidth <= 0.0 || self.mode != Mode::Proposed {
            return None;
        }
        let home = Pose {
            p: self.p_ref,
            q: self.q_ref,
        };
        let m = self.mass;
        Some(ObserverModel {
            bandwidth: self.observer_bandwidth,
            inertia: Vector6::new(m, m, m, self.inertia.x, self.inertia.y, self.inertia.z),
            damping: passive_damping(&self.geometry, &home, self.observer_friction()),
        })
    }

    /// Where the friction estimate starts: the feedforward's friction, or
    /// with the feedforward off the design's.
    pub fn friction_prior(&self) -> f64 {
        self.feedforward_friction.unwrap_or(self.design_friction)
    }

    /// Synthesizes every gain (Theorems 4.1 and 4.3), checking (4.39),
    /// within [`DESIGN_TIME_LIMIT`]; a design that needs longer is refused
    /// naming the limit and what the work grows with.
    pub fn synthesize(&self) -> Result<Gains, String> {
        crate::lmi::with_time_limit(DESIGN_TIME_LIMIT, || self.synthesize_unbounded()).map_err(|e| {
            if e.contains("time limit") {
                format!(
                    "the design did not finish within its time limit of {DESIGN_TIME_LIMIT} s (its work grows with n_harmonics, here {}, and with a scheduled resonator_range, here {}): {e}",
                    self.harmonics.len(),
                    self.resonator_range
                )
            } else {
                e
            }
        })
    }

    fn synthesize_unbounded(&self) -> Result<Gains, String> {
        let i_m = Matrix3::from_diagonal(&self.inertia);
        self.l2.check(&i_m)?;
        let home = Pose {
            p: self.p_ref,
            q: self.q_ref,
        };
        let damping = passive_damping(&self.geometry, &home, self.design_friction);
        let trans = |k: usize| -> Result<AxisDesign, String> {
            synthesize_axis(&AxisSpec {
                mass: self.mass,
                damping: damping[k],
                harmonics: self.harmonics.clone(),
                region: self.region_translation,
                margin: 1e-9,
            })
            .map_err(|e| format!("translational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
        };
        let rot = |k: usize| -> Result<AxisDesign, String> {
            synthesize_rotational(&RotationalSpec {
                l2: self.l2,
                inertia: self.inertia[k],
                damping: damping[3 + k],
                harmonics: self.harmonics.clone(),
                region: self.region_rotation,
                margin: 1e-9,
            })
            .map_err(|e| format!("rotational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
        };
        let robust = |k: usize| -> Result<(AxisDesign, AxisDesign), String> {
            let unit = passive_damping(&self.geometry, &home, 1.0);
            let axis = ["x", "y", "z"][k];
            Ok((
                super::robust::translation(self, &self.envelope, unit[k])
                    .map_err(|e| format!("robust translational synthesis, axis {axis}: {e}"))?,
                super::robust::rotation(self, &self.envelope, unit[3 + k])
                    .map_err(|e| format!("robust rotational synthesis, axis {axis}: {e}"))?,
            ))
        };
        let (translation, rotation) = if self.design_friction > 0.0 && self.design == Design::Robust
        {
            let [(t0, r0), (t1, r1), (t2, r2)] = [robust(0)?, robust(1)?, robust(2)?];
            ([t0, t1, t2], [r0, r1, r2])
        } else if self.design_friction > 0.0 {
            let t = |k| {
                self.reduced_translation(damping[k]).map_err(|e| {
                    format!("translational synthesis, axis {}: {e}", ["x", "y", "z"][k])
                })
            };
            let r = |k| {
                self.reduced_rotation(damping[3 + k])
                    .map_err(|e| format!("rotational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
            };
            ([t(0)?, t(1)?, t(2)?], [r(0)?, r(1)?, r(2)?])
        } else {
            (
                [trans(0)?, trans(1)?, trans(2)?],
                [rot(0)?, rot(1)?, rot(2)?],
            )
        };
        let all = translation.iter().chain(rotation.iter());
        let slowest_pole = all
            .clone()
            .flat_map(|d| d.poles.iter().map(|p| p.re))
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(Gains {
            mu: translation.iter().map(|d| d.mu).fold(0.0, f64::max),
            slowest_pole,
            solve_time: all.map(|d| d.solve_time).sum(),
            translation,
            rotation,
        })
    }
}

/// Relative spread of the leg friction the friction-aware design is robust to.
pub const FRICTION_SPREAD: f64 = 0.5;

impl ControllerParams {
    /// Friction-aware translation: with leg friction the velocity mode is
    /// fast and well damped (about -d/m), so the design uses the reduced
    /// model `p' = u / d` (d the axis damping of `J^T C J`), robust over
    /// `d (1 +- FRICTION_SPREAD)` with one Lyapunov matrix (Theorem 4.1 at
    /// every vertex, one mu), and feeds back no velocity: the plant's own
    /// damping is used instead of cancelled. The input is normalized by d
    /// for conditioning, and the disk is twice Table 3's so that a gain
    /// spread of 3 fits in it.
    fn reduced_translation(&self, d: f64) -> Result<AxisDesign, String> {
        let tn = Region::TABLE3_TRANSLATION.centre / self.region_translation.centre;
        let harmonics: Vec<f64> = self.harmonics.iter().map(|w| w * tn).collect();
        let vertices: Vec<_> = VERTICES
            .iter()
            .map(|f| reduced_axis(1.0 / f, 0.0, &harmonics))
            .collect();
        let region = widened(faster(self.region_translation, tn), harmonics.len());
        let t = balancing(vertices[0].a.nrows(), 1, &harmonics, region.centre);
        let design = synthesize_robust(&vertices, &t, &region, 1e-9, Objective::HInfinity)?;
        let mut design = in_own_time(design, tn);
        design.k *= d;
        design.mu /= d; // from F_ext in N, as w = F / d in the normalized model
        Ok(with_zero_rate_gain(design))
    }

    /// Friction-aware rotation: `eps' = w/2` with the fast rate mode
    /// `w = (u - s eps) / d_r`, `s = 2 (b1 + b2)/rho^2`, `d_r = 2a/rho^2 +`
    /// the axis friction, robust over the friction as above (Theorem 4.3
    /// with the gain-bound objective at every vertex).
    fn reduced_rotation(&self, friction: f64) -> Result<AxisDesign, String> {
        let l = &self.l2;
        let r2 = l.rho * l.rho;
        let d_r = 2.0 * l.a / r2 + friction;
        let s = 2.0 * (l.b1 + l.b2) / r2;
        let tn = Region::TABLE3_ROTATION.centre / self.region_rotation.centre;
        let harmonics: Vec<f64> = self.harmonics.iter().map(|w| w * tn).collect();
        let vertices: Vec<_> = VERTICES
            .iter()
            .map(|f| reduced_axis(1.0 / f, tn * s / (2.0 * d_r), &harmonics))
            .collect();
        let region = widened(faster(self.region_rotation, tn), harmonics.len());
        let t = balancing(vertices[0].a.nrows(), 1, &harmonics, region.centre);
        let design = synthesize_robust(
            &vertices,
            &t,
            &region.shrunk(0.01),
            1e-9,
            Objective::GainBound,
        )?;
        let mut design = in_own_time(design, tn);
        design.k *= 2.0 * d_r;
        Ok(with_zero_rate_gain(design))
    }
}

/// A region for time run `tn` times faster: every bound times `tn`.
fn faster(r: Region, tn: f64) -> Region {
    Region {
        radius: r.radius * tn,
        centre: r.centre * tn,
        xi: r.xi * tn,
    }
}

/// A reduced-model design solved in a time unit `tn` times shorter than the
/// platform's (so that its region is Table 3's and the LMIs are as well
/// conditioned as for the lab platform), in the platform's own time.
/// With `t' = t / tn`, the reduced model `y' = g u` with resonators
/// `x1' = x2, x2' = -w^2 x1 - y` and integrator `z' = -y` is the normalized
/// one for `u~ = tn u`, `x1~ = x1 / tn^2`, `x2~ = x2 / tn`, `z~ = z / tn`,
/// `w~ = tn w`, so `K = K~ diag(1, 1/tn^2, 1/tn, ..., 1/tn) / tn`; the poles
/// divide by `tn`, the disturbance gain mu multiplies by it. `tn = 1` (every
/// platform the size of Table 2's) changes nothing.
fn in_own_time(mut d: AxisDesign, tn: f64) -> AxisDesign {
    if tn == 1.0 {
        return d;
    }
    let n = d.k.len();
    d.k[0] /= tn;
    for i in 1..n - 1 {
        d.k[i] /= if i % 2 == 1 { tn.powi(3) } else { tn * tn };
    }
    d.k[n - 1] /= tn * tn;
    for p in &mut d.poles {
        *p /= tn;
    }
    d.mu *= tn;
    d.region = faster(d.region, 1.0 / tn);
    d
}

/// Friction factors of the robust design's vertices (nominal first).
const VERTICES: [f64; 3] = [1.0, 1.0 - FRICTION_SPREAD, 1.0 + FRICTION_SPREAD];

/// The friction-aware designs' region: Table 3's disk scaled by
/// `max(2, n_harmonics)`. Twice the disk fits the pole spread of a gain that
/// varies by 3 over the friction vertices with two resonators; each further
/// resonator adds a pole pair that must fit at every vertex with one
/// Lyapunov matrix, and with the disk only doubled the problem becomes
/// infeasible (Clarabel stops with a numerical error) from three on.
fn widened(r: Region, harmonics: usize) -> Region {
    let f = (harmonics as f64).max(2.0);
    Region {
        radius: f * r.radius,
        centre: f * r.centre,
        xi: r.xi,
    }
}

/// A reduced-model gain `[k_y, k_c...]` in the controller's layout
/// `[k_y, k_rate = 0, k_c...]`.
fn with_zero_rate_gain(mut d: AxisDesign) -> AxisDesign {
    let k = &d.k;
    d.k = DVector::from_iterator(
        k.len() + 1,
        std::iter::once(k[0])
            .chain(std::iter::once(0.0))
            .chain(k.iter().skip(1).copied()),
    );
    d
}

/// Largest relative disagreement between a received leg length and the
/// length the controller's geometry gives at the received pose: 0.5 %, a
/// millimetre on the lab platform. Measurement noise at 60 dB is a
/// thousandth of that; a base radius off by 1 % is several times it.
pub const LEG_LENGTH_TOLERANCE: f64 = 0.005;

/// How far a base joint moved between two deck poses: a bound on how much
/// any leg length changed with it (a length is 1-Lipschitz in its joints).
pub fn base_joint_travel(geometry: &Geometry, before: &Pose, after: &Pose) -> f64 {
    let (r0, r1) = (rotation(&before.q), rotation(&after.q));
    geometry
        .base
        .iter()
        .map(|b| ((r1 * b + after.p) - (r0 * b + before.p)).norm())
        .fold(0.0, f64::max)
}

/// Checks the plant's leg lengths against the controller's own geometry at
/// the measured pose: `Ok(false)` when none was received (all zero: not
/// connected), `Ok(true)` when all six agree within
/// [`LEG_LENGTH_TOLERANCE`] plus `slack` (m), an error naming the first
/// that does not. `slack` is the base joints' travel over the last
/// exchange: under a Jacobi master the plant's lengths are computed from
/// the deck pose of one exchange before the controller's.
pub fn check_leg_lengths(
    geometry: &Geometry,
    m: &Measurement,
    received: &[f64; 6],
    slack: f64,
) -> Result<bool, String> {
    if received.iter().all(|l| *l == 0.0) {
        return Ok(false);
    }
    let own = Legs::new(geometry, &Pose { p: m.p, q: m.q }, &m.base).length;
    for (k, (got, want)) in received.iter().zip(own.iter()).enumerate() {
        let agrees = (got - want).abs() <= LEG_LENGTH_TOLERANCE * want + slack;
        if !agrees {
            return Err(format!(
                "leg_length[{}] is {got:.6} m, but the controller's geometry (r_T, r_B, phi_T, phi_B, joint_layout) gives {want:.6} m at the received pose and deck pose: the plant and the controller describe different platforms (tolerance {:.1} % plus the deck's {:.2} mm of travel over the last exchange)",
                k + 1,
                LEG_LENGTH_TOLERANCE * 100.0,
                slack * 1e3
            ));
        }
    }
    Ok(true)
}

/// Measured top pose and velocities, and the deck pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    pub p: Vector3<f64>,
    pub v: Vector3<f64>,
    pub q: Quat,
    /// Body-frame angular velocity.
    pub w: Vector3<f64>,
    pub base: Pose,
    /// The deck's velocity and angular velocity, world frame (a motion
    /// reference unit's), for the feedforward.
    pub base_twist: Twist,
    /// The legs' own sensors, for the friction estimate.
    pub legs: LegSensors,
    /// How long before the command's instant the measurement was taken (s):
    /// 0 when the master set it at this communication point; one step when
    /// the master reads the command before it sets the new measurement (a
    /// Jacobi master). The stance the wrench is mapped through is moved
    /// forward by it ([`Measurement::stance`]).
    pub age: f64,
}

impl Measurement {
    /// The top and base poses `age` later, each moved with its measured
    /// twist (top: body-frame rate, `q exp(w age)`; deck: world-frame rate,
    /// `exp(w_B age) q_B`): the stance the legs hold when the command
    /// starts to act. Leg forces computed with the Jacobian of a stance one
    /// exchange old would add, with the forces that hold the weight, a
    /// wrench proportional to the platform's rate (docs/controller.md, "The stance the
    /// forces are computed on").
    pub fn stance(&self) -> (Pose, Pose) {
        if self.age == 0.0 {
            return (
                Pose {
                    p: self.p,
                    q: self.q,
                },
                self.base,
            );
        }
        let a = self.age;
        let top = Pose {
            p: self.p + self.v * a,
            q: quat_mul(&self.q, &quat_from_rotation_vector(&(self.w * a))),
        };
        let base = Pose {
            p: self.base.p + self.base_twist.v * a,
            q: quat_mul(
                &quat_from_rotation_vector(&(self.base_twist.w * a)),
                &self.base.q,
            ),
        };
        (top, base)
    }
}

/// What the controller outputs at one instant.
#[derive(Clone, Debug, Default)]
pub struct Command {
    pub leg_force: Vector6<f64>,
    /// Translational control force, world frame, gravity compensation included.
    pub force: Vector3<f64>,
    /// Rotational control torque, body frame.
    pub torque: Vector3<f64>,
    pub position_error: Vector3<f64>,
    /// Vector part of the error quaternion (2.15).
    pub attitude_error: Vector3<f64>,
    /// How the leg forces were kept within the force limit.
    pub allocation: Allocation,
    /// The feedback's wrench before the disturbance estimate and the
    /// feedforward, gravity compensation excluded (world force, body
    /// torque): what the disturbance observer compares the motion with.
    pub feedback: Vector6<f64>,
    /// The disturbance observer's estimate (world force, body torque)
    /// the command subtracted; 0 without an observer.
    pub disturbance: Vector6<f64>,
}

/// [`resonant_step`] in the rotation form `(w r, r')` scheduled designs use
/// ([`super::translational::rotation_form`]).
fn rotating_resonant_step(x: &mut [f64], w: f64, h: f64, e: f64) {
    let (s, c) = (w * h).sin_cos();
    let (x1, x2) = (x[0], x[1]);
    x[0] = c * x1 + s * x2 + (1.0 - c) / w * e;
    x[1] = -s * x1 + c * x2 + s / w * e;
}

/// One resonant pair advanced exactly over `h` with the error held (ZOH):
/// `x_{k+1} = exp(A_r h) x_k + int_0^h exp(A_r s) B_r ds e_k`, which keeps the
/// discrete poles at `exp(+-j w h)`: the internal model stays exact.
fn resonant_step(x: &mut [f64], w: f64, h: f64, e: f64) {
    let (s, c) = (w * h).sin_cos();
    let (x1, x2) = (x[0], x[1]);
    x[0] = c * x1 + s / w * x2 + (1.0 - c) / (w * w) * e;
    x[1] = -w * s * x1 + c * x2 + s / w * e;
}

/// The controller's dynamic state: resonant and integral states per axis
/// (translation, rotation) and the IDC integrals.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerState {
    pub trans: [DVector<f64>; 3],
    pub rot: [DVector<f64>; 3],
    pub idc_integral: Vector6<f64>,
    /// The reference governor's share (1: the user's reference).
    pub reference_share: f64,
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
    pub gains: Option<Gains>,
    /// Where the gains came from (memory, the design directory, a solve).
    pub design_source: Option<super::design_cache::Source>,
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
    pub fn new(params: ControllerParams) -> Result<Self, String> {
        params.validate().map_err(|e| e.to_string())?;
        let (gains, design_source) = if params.mode == Mode::Proposed {
            let (g, source) = super::design_cache::gains(&params)?;
            (Some(g), Some(source))
        } else {
            (None, None)
        };
        let n = 2 * params.harmonics.len() + 1;
        Ok(Self {
            gains,
            design_source,
            state: ControllerState {
                trans: std::array::from_fn(|_| DVector::zeros(n)),
                rot: std::array::from_fn(|_| DVector::zeros(n)),
                idc_integral: Vector6::zeros(),
                reference_share: 1.0,
                friction: params
                    .friction_estimation
                    .unwrap_or_default()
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
    pub fn with_design(self, gains: Gains, source: super::design_cache::Source) -> Self {
        Self {
            gains: Some(gains),
            design_source: Some(source),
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
                .reference(&user, base, self.state.reference_share),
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
            attitude_error: if self.state.reference_share >= 1.0 {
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
        let harmonics = &self.params.harmonics;
        let step = match self.params.scheduled_resonators() {
            true => rotating_resonant_step,
            false => resonant_step,
        };
        let advance_axis = |x: &mut DVector<f64>, e: f64| {
            for (i, w) in harmonics.iter().enumerate() {
                step(&mut x.as_mut_slice()[2 * i..2 * i + 2], w * scale, h, e);
            }
            let n = x.len();
            x[n - 1] += h * e;
        };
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
        let band = &self.params.stroke;
        let target = band.feasible_share(&self.params.geometry, &user, &m.base);
        self.state.reference_share = band.next_share(self.state.reference_share, target, h);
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

/// `K [y, y', x_c...]` for one axis, with the gain at the resonators'
/// share `scale` of their nominal frequencies ([`AxisDesign::gain_at`]).
fn axis_feedback(d: &AxisDesign, scale: f64, y: f64, ydot: f64, xc: &DVector<f64>) -> f64 {
    let apply = |k: &DVector<f64>| k[0] * y + k[1] * ydot + k.rows(2, xc.len()).dot(xc);
    match &d.k_schedule {
        Some(slope) => apply(&d.k) + (scale - 1.0) * apply(slope),
        None => apply(&d.k),
    }
}

/// Iterations an SVD of a 6 x 6 matrix may take (it needs a few dozen).
const SVD_MAX_ITERATIONS: usize = 1000;

/// (4.83): leg forces `f` with `J_T^T f = [F; R tau]` (body torque rotated to
/// the world frame first, docs/dissertation.md, note 6), by the SVD pseudo-inverse; a stance
/// whose Jacobian has lost rank is an error, never NaN forces.
pub fn couple(
    geometry: &Geometry,
    m: &Measurement,
    force: &Vector3<f64>,
    torque_body: &Vector3<f64>,
) -> Result<Vector6<f64>, String> {
    let (_, jt, w) = wrench_map(geometry, m, force, torque_body)?;
    couple_wrench(&jt, &w)
}

/// The legs of the measured stance, `J^T` and the wrench `[F; R tau]` in
/// the world frame.
fn wrench_map(
    geometry: &Geometry,
    m: &Measurement,
    force: &Vector3<f64>,
    torque_body: &Vector3<f64>,
) -> Result<(Legs, Matrix6<f64>, Vector6<f64>), String> {
    let (top, base) = m.stance();
    let legs = Legs::new(geometry, &top, &base);
    let jt: Matrix6<f64> = legs.jacobian_top().transpose();
    let tw = rotation(&top.q) * torque_body;
    let w = Vector6::new(force.x, force.y, force.z, tw.x, tw.y, tw.z);
    if !jt.iter().all(|x| x.is_finite()) {
        return Err(format!(
            "the Jacobian of the measured stance is not finite (p = {:?}, base p = {:?})",
            m.p.as_slice(),
            m.base.p.as_slice()
        ));
    }
    Ok((legs, jt, w))
}

/// Largest `|J^T|_F |J^-T|_F` (an upper bound of the 2-norm condition
/// number) for which (4.83) is solved by LU: far below the rank threshold
/// of the SVD path (1e9), so LU then gives the pseudo-inverse's solution.
const LU_CONDITION_BOUND: f64 = 1e7;

/// (4.83) for a given `J^T` and wrench: by LU when the stance is certified
/// well conditioned (every stance of a working platform), else by the SVD
/// with its rank check.
fn couple_wrench(jt: &Matrix6<f64>, w: &Vector6<f64>) -> Result<Vector6<f64>, String> {
    let lu = jt.lu();
    if let (Some(inverse), Some(f)) = (lu.try_inverse(), lu.solve(w)) {
        if jt.norm() * inverse.norm() < LU_CONDITION_BOUND && f.iter().all(|x| x.is_finite()) {
            return Ok(f);
        }
    }
    couple_by_svd(jt, w)
}

/// (4.83) by the SVD pseudo-inverse, refusing a stance of rank < 6.
fn couple_by_svd(jt: &Matrix6<f64>, w: &Vector6<f64>) -> Result<Vector6<f64>, String> {
    // Bounded iterations: nalgebra's plain svd() iterates until convergence.
    let svd = jt
        .try_svd(true, true, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or("the SVD of J^T did not converge")?;
    let (smax, smin) = (svd.singular_values.max(), svd.singular_values.min());
    if smin.is_nan() || smin <= 1e-9 * smax {
        return Err(format!(
            "singular stance: J^T has rank < 6 (sigma_min/sigma_max = {:.2e}); no leg forces produce the commanded wrench",
            smin / smax
        ));
    }
    svd.solve(w, 1e-12 * smax)
        .map_err(|e| format!("pseudo-inverse of J^T failed: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at_home() -> Measurement {
        Measurement {
            p: Vector3::new(0.0, 0.0, 0.18),
            v: Vector3::zeros(),
            q: stewart_core::math::quat_identity(),
            w: Vector3::zeros(),
            base: Pose {
                p: Vector3::zeros(),
                q: stewart_core::math::quat_identity(),
            },
            base_twist: Default::default(),
            legs: Default::default(),
            age: 0.0,
        }
    }

    /// Deck-motion feedforward with a known answer: the platform held still
    /// at a tilted, offset stance on a deck moving at a constant twist. The
    /// plant's legs give `u - c l_dot` (`Actuator::passive_force`) with `l_dot`
    /// from `Legs::rates` (3.12): with the feedforward the wrench they put on
    /// the platform is the one commanded without a moving deck, to rounding;
    /// without it the deck's friction wrench is there in full. In every
    /// feedback mode; never in gravity-only (the uncontrolled twin).
    #[test]
    fn the_feedforward_cancels_the_friction_a_moving_deck_drives_through_the_legs() {
        use stewart_core::physics::actuator::ActuatorParams;
        let c_leg = 50.0;
        let actuator = ActuatorParams {
            friction: c_leg,
            ..ActuatorParams::default()
        };
        let mut m = at_home();
        m.p += Vector3::new(0.003, -0.002, 0.004);
        m.q = stewart_core::math::quat_from_euler(&Vector3::new(0.02, -0.01, 0.03));
        m.base.p = Vector3::new(0.001, 0.002, -0.003);
        m.base.q = stewart_core::math::quat_from_euler(&Vector3::new(-0.01, 0.015, 0.0));
        let still = m;
        m.base_twist = Twist {
            v: Vector3::new(0.05, -0.03, 0.08),
            w: Vector3::new(0.2, -0.1, 0.05),
        };
        let legs = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        let rates = legs.rates(&Twist::default(), &m.base_twist);
        let on_platform = |u: &Vector6<f64>| {
            let f =
                Vector6::from_fn(|i, _| u[i] + actuator.passive_force(legs.length[i], rates[i]));
            let (force, torque) = legs.wrench_on_top(&f);
            Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
        };
        let commanded = |u: &Vector6<f64>| {
            let (force, torque) = legs.wrench_on_top(u);
            Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
        };
        for mode in [Mode::Proposed, Mode::InverseDynamics, Mode::GravityOnly] {
            let with = |ff: Option<f64>| {
                Controller::new(ControllerParams {
                    mode,
                    feedforward_friction: ff,
                    ..ControllerParams::default()
                })
                .unwrap()
            };
            let (on, off) = (with(Some(c_leg)), with(None));
            let target = commanded(&off.command(&still).unwrap().leg_force);
            let deck_wrench = (on_platform(&off.command(&m).unwrap().leg_force) - target).norm();
            let left = (on_platform(&on.command(&m).unwrap().leg_force) - target).norm();
            println!("{mode:?}: deck's friction wrench {deck_wrench:.4e}, left with the feedforward {left:.3e}");
            assert!(deck_wrench > 1.0, "{mode:?}: the deck drives {deck_wrench}");
            if mode == Mode::GravityOnly {
                assert!((left - deck_wrench).abs() < 1e-12 * deck_wrench);
            } else {
                assert!(left < 1e-12 * deck_wrench, "{mode:?}: {left:e} left");
            }
        }
    }

    /// The feedforward with the online estimate, a known answer: the
    /// platform held at its reference on a deck moving at a constant twist,
    /// the plant's friction 75 N s/m against the estimate's prior 50. The
    /// leg sensors are the plant's law (`total = applied + passive force`).
    /// The friction left on the platform is `|c_hat - c| / c` of the deck's
    /// friction wrench: a third at the start. The prior is as uncertain as
    /// the information floor, so the first steps of moving legs outweigh
    /// it: within half a memory the share left is below 1e-5.
    #[test]
    fn the_estimated_feedforward_cancels_a_friction_it_was_not_given() {
        use stewart_core::physics::actuator::ActuatorParams;
        let c_plant = 75.0;
        let actuator = ActuatorParams {
            friction: c_plant,
            ..ActuatorParams::default()
        };
        let mut m = at_home();
        let still = m;
        m.base_twist = Twist {
            v: Vector3::new(0.05, -0.03, 0.08),
            w: Vector3::new(0.2, -0.1, 0.05),
        };
        let legs = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        let rates = legs.rates(&Twist::default(), &m.base_twist);
        let passive = Vector6::from_fn(|i, _| actuator.passive_force(legs.length[i], rates[i]));
        let wrench = |f: &Vector6<f64>| {
            let (force, torque) = legs.wrench_on_top(f);
            Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
        };
        let deck_wrench = wrench(&passive).norm();
        let mut c = Controller::new(ControllerParams::default()).unwrap();
        let memory = c.params.friction_estimation.unwrap().memory;
        let h = 1e-3;
        let left = |c: &Controller| {
            let u = c.command(&m).unwrap().leg_force;
            (wrench(&(u + passive)) - wrench(&c.command(&still).unwrap().leg_force)).norm()
                / deck_wrench
        };
        let mut shares = Vec::new();
        for k in 0..(5.0 * memory / h).round() as usize {
            if k % (memory / h / 2.0).round() as usize == 0 {
                shares.push((k as f64 * h, left(&c), c.feedforward_friction()));
            }
            let applied = c.command(&m).unwrap().leg_force;
            let mut sensed = m;
            sensed.legs = LegSensors {
                length: legs.length.into(),
                rate: rates,
                applied,
                total: applied + passive,
            };
            c.advance(&sensed, h);
        }
        shares.push((5.0 * memory, left(&c), c.feedforward_friction()));
        for (t, share, c_hat) in &shares {
            println!("t = {t:.1} s: estimate {c_hat:.4} N s/m, friction left {share:.3e} of {deck_wrench:.3} N");
            let expected = (c_hat - c_plant).abs() / c_plant;
            assert!(
                (share - expected).abs() < 1e-9,
                "{t}: {share} against {expected}"
            );
        }
        assert!((shares[0].1 - 1.0 / 3.0).abs() < 1e-9);
        assert!(shares[1..].iter().all(|s| s.1 < 1e-5), "{shares:?}");
    }

    /// Anti-windup: a measurement whose command needs the force limit (3 N,
    /// just above each leg's share of the weight, about 2.5 N; the platform
    /// 30 mm low and falling) leaves every resonant and integral state where
    /// it was; within the limit they integrate as before.
    #[test]
    fn states_hold_while_the_force_limit_acts() {
        let params = ControllerParams {
            force_limit: 3.0,
            ..ControllerParams::default()
        };
        let mut c = Controller::new(params).unwrap();
        let mut m = at_home();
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

    #[test]
    fn resonant_step_matches_the_continuous_solution() {
        // x' = A_r x + B_r e with e constant: compare with a fine RK4.
        let (w, h, e) = (0.4 * PI, 1e-3, 0.7);
        let mut x = [0.3, -0.2];
        let mut y = x;
        for _ in 0..1000 {
            resonant_step(&mut x, w, h, e);
        }
        let f = |y: [f64; 2]| [y[1], -w * w * y[0] + e];
        let dt = 1e-5;
        for _ in 0..100_000 {
            let k1 = f(y);
            let k2 = f([y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]]);
            let k3 = f([y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]]);
            let k4 = f([y[0] + dt * k3[0], y[1] + dt * k3[1]]);
            y = [
                y[0] + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
                y[1] + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            ];
        }
        assert!(
            (x[0] - y[0]).abs() < 1e-9 && (x[1] - y[1]).abs() < 1e-9,
            "{x:?} vs {y:?}"
        );
    }

    #[test]
    fn coupling_reproduces_the_wrench() {
        let m = Measurement {
            q: stewart_core::math::quat_from_euler(&Vector3::new(0.1, -0.05, 0.2)),
            ..at_home()
        };
        let (f, t) = (
            Vector3::new(1.0, -2.0, 13.4),
            Vector3::new(0.01, 0.02, -0.03),
        );
        let legs = couple(&Geometry::table2(), &m, &f, &t).unwrap();
        let l = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        let (fw, tw) = l.wrench_on_top(&legs);
        assert!((fw - f).norm() < 1e-9 && (tw - rotation(&m.q) * t).norm() < 1e-9);
    }

    /// A measurement `age` old maps the wrench through the stance moved
    /// forward by it: the top with its body-frame rate, the deck with its
    /// world-frame rate, against fine RK4 of `q' = q [0, w] / 2` and `q' =
    /// [0, w_B] q_B / 2`; the leg forces reproduce the wrench on that
    /// stance, and not on the measured one.
    #[test]
    fn an_aged_measurement_is_coupled_on_the_stance_moved_forward_by_its_age() {
        use stewart_core::math::{quat_derivative, quat_from_euler};
        let age = 0.04;
        let m = Measurement {
            p: Vector3::new(0.01, -0.02, 0.18),
            v: Vector3::new(0.05, 0.02, -0.03),
            q: quat_from_euler(&Vector3::new(0.1, -0.05, 0.2)),
            w: Vector3::new(0.4, -0.3, 0.2),
            base: Pose {
                p: Vector3::new(0.0, 0.01, 0.02),
                q: quat_from_euler(&Vector3::new(-0.05, 0.08, 0.1)),
            },
            base_twist: Twist {
                v: Vector3::new(-0.02, 0.04, 0.01),
                w: Vector3::new(-0.2, 0.3, 0.5),
            },
            age,
            ..at_home()
        };
        let rk4 = |q0: Quat, rate: &dyn Fn(&Quat) -> Quat| {
            let (n, mut q) = (1000, q0);
            let dt = age / n as f64;
            for _ in 0..n {
                let k1 = rate(&q);
                let k2 = rate(&(q + k1 * (dt / 2.0)));
                let k3 = rate(&(q + k2 * (dt / 2.0)));
                let k4 = rate(&(q + k3 * dt));
                q += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            }
            q
        };
        let top = rk4(m.q, &|q| quat_derivative(q, &m.w));
        let world = |q: &Quat| {
            let w = m.base_twist.w;
            quat_mul(&nalgebra::Vector4::new(0.0, w.x, w.y, w.z), q) * 0.5
        };
        let base = rk4(m.base.q, &world);
        let (t, b) = m.stance();
        assert!((t.q - top).norm() < 1e-12 && (b.q - base).norm() < 1e-12);
        assert_eq!(t.p, m.p + m.v * age);
        assert_eq!(b.p, m.base.p + m.base_twist.v * age);

        let (f, tau) = (
            Vector3::new(1.0, -2.0, 13.4),
            Vector3::new(0.01, 0.02, -0.03),
        );
        let legs = couple(&Geometry::table2(), &m, &f, &tau).unwrap();
        let (fw, tw) = Legs::new(&Geometry::table2(), &t, &b).wrench_on_top(&legs);
        assert!((fw - f).norm() < 1e-9 && (tw - rotation(&t.q) * tau).norm() < 1e-9);
        let measured = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        assert!((measured.wrench_on_top(&legs).0 - f).norm() > 1e-3);
    }

    /// The LU path of (4.83) gives the SVD pseudo-inverse's forces on
    /// well-conditioned stances, and hands a nearly singular one to the SVD
    /// (whose rank check then decides).
    #[test]
    fn lu_coupling_equals_the_pseudo_inverse_where_it_is_used() {
        let g = Geometry::table2();
        let w = Vector6::new(1.0, -2.0, 13.4, 0.01, 0.02, -0.03);
        for (rpy, dz) in [
            ((0.0, 0.0, 0.0), 0.0),
            ((0.1, -0.05, 0.2), 0.01),
            ((-0.3, 0.2, -0.4), -0.03),
        ] {
            let m = Measurement {
                p: Vector3::new(0.01, -0.02, 0.18 + dz),
                q: stewart_core::math::quat_from_euler(&Vector3::new(rpy.0, rpy.1, rpy.2)),
                ..at_home()
            };
            let (_, jt, _) = wrench_map(&g, &m, &Vector3::zeros(), &Vector3::zeros()).unwrap();
            let by_lu = couple_wrench(&jt, &w).unwrap();
            let by_svd = couple_by_svd(&jt, &w).unwrap();
            assert!(
                (by_lu - by_svd).norm() < 1e-12 * by_svd.norm(),
                "{by_lu:?} vs {by_svd:?}"
            );
        }
        // Rank 5 up to 1e-10: beyond the LU bound, refused by the SVD.
        let mut jt = Matrix6::identity();
        jt[(5, 5)] = 1e-10;
        let e = couple_wrench(&jt, &w).unwrap_err();
        assert!(e.contains("singular stance"), "{e}");
        // Badly but not singularly conditioned (1e8): the SVD serves it.
        jt[(5, 5)] = 1e-8;
        let f = couple_wrench(&jt, &w).unwrap();
        assert!((jt * f - w).norm() < 1e-9 * w.norm());
    }

    /// The remembered command is the command: for the same measurement and
    /// reference, until the state advances or is replaced.
    #[test]
    fn a_remembered_command_is_forgotten_when_anything_it_rests_on_changes() {
        let mut c = Controller::new(ControllerParams::default()).unwrap();
        let m = Measurement {
            p: Vector3::new(0.001, -0.002, 0.181),
            ..at_home()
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
        let zero = Controller::new(ControllerParams::default())
            .unwrap()
            .state()
            .clone();
        c.set_state(zero);
        assert_eq!(
            c.command_remembered(&m).unwrap().leg_force,
            c.command(&m).unwrap().leg_force
        );
    }

    #[test]
    fn singular_stance_is_an_error() {
        let g = Geometry::new(
            0.2,
            0.2,
            PI / 4.0,
            PI / 4.0,
            stewart_core::physics::geometry::JointLayout::Symmetric,
        );
        let err = couple(
            &g,
            &at_home(),
            &Vector3::new(0.0, 0.0, 13.4),
            &Vector3::zeros(),
        )
        .unwrap_err();
        assert!(err.contains("singular stance"), "{err}");
    }

    #[test]
    fn at_the_reference_every_mode_only_holds_the_weight() {
        for mode in [Mode::Proposed, Mode::InverseDynamics, Mode::GravityOnly] {
            let c = Controller::new(ControllerParams {
                mode,
                ..ControllerParams::default()
            })
            .unwrap();
            let cmd = c.command(&at_home()).unwrap();
            assert!(
                (cmd.force - Vector3::new(0.0, 0.0, 1.36 * 9.85)).norm() < 1e-9,
                "{mode:?}"
            );
            assert!(cmd.torque.norm() < 1e-12);
        }
    }

    /// A design is bounded in time: under a limit too short for it the
    /// synthesis stops at the limit and is refused naming it and
    /// n_harmonics; an outer limit shorter than the design's own holds.
    #[test]
    fn a_design_that_outlasts_its_time_limit_is_refused_by_name() {
        let p = ControllerParams {
            design_friction: 46.5,
            ..ControllerParams::default()
        };
        let t = std::time::Instant::now();
        let e = crate::lmi::with_time_limit(0.05, || p.synthesize()).unwrap_err();
        assert!(t.elapsed().as_secs_f64() < 1.0, "{:?}", t.elapsed());
        assert!(
            e.contains("time limit of 120 s")
                && e.contains("n_harmonics, here 2")
                && e.contains("0.05 s ran out"),
            "{e}"
        );
        assert!(p.synthesize().is_ok(), "the limit ends with the call");
    }

    #[test]
    fn dissertation_design_synthesizes_on_every_axis() {
        let p = ControllerParams {
            design_friction: 0.0,
            ..ControllerParams::default()
        };
        let g = p.synthesize().unwrap();
        println!(
            "dissertation design: mu {:.4}, slowest pole {:.3}, total solve {:.1} ms",
            g.mu,
            g.slowest_pole,
            g.solve_time * 1e3
        );
        assert!(g.slowest_pole < -p.region_rotation.xi.min(p.region_translation.xi));
        // Ideal actuators: x, y and z are the same problem (a direct sum).
        assert!(
            (&g.translation[0].k - &g.translation[2].k).norm() < 1e-6 * g.translation[0].k.norm()
        );
    }

    #[test]
    fn passive_damping_matches_the_issue_figures() {
        // The expected friction torque: about 0.036 c N m s on roll and pitch.
        let home = Pose {
            p: Vector3::new(0.0, 0.0, 0.18),
            q: stewart_core::math::quat_identity(),
        };
        let d = passive_damping(&Geometry::table2(), &home, 1.0);
        println!("J^T J diagonal at home: {:?}", d.as_slice());
        assert!((d[3] - 0.036).abs() < 0.002 && (d[4] - d[3]).abs() < 1e-12);
        assert!((d[0] - d[1]).abs() < 1e-12 && d[2] > d[0]);
        // Six unit legs: the translational diagonal sums to 6.
        assert!((d[0] + d[1] + d[2] - 6.0).abs() < 1e-12);
    }

    #[test]
    fn friction_aware_design_is_stable_on_the_full_order_model_over_the_spread() {
        assert_stable_over(
            &ControllerParams::default(),
            &[0.5, 0.75, 1.0, 1.25, 1.5],
            -1.0,
        );
    }

    /// More resonators than Table 3's two (k sigma_r, k = 1..n): the widened
    /// disk and the rescaled gain-bound problem keep both syntheses solvable
    /// and the poles inside their regions; the full-order loop is stable from
    /// 0.75 to 1.5 times the design friction. Not at 0.5 times: with four
    /// harmonics translation x and y go unstable there (slowest pole +1.7),
    /// with three they slow to -0.17 (docs/controller.md, n_harmonics).
    #[test]
    fn dissertation_design_with_four_harmonics_keeps_its_poles_in_table_3s_regions() {
        let sigma = 0.4 * PI;
        let p = ControllerParams {
            design_friction: 0.0,
            harmonics: (1..=4).map(|k| k as f64 * sigma).collect(),
            ..ControllerParams::default()
        };
        let g = p.synthesize().unwrap();
        for d in g.translation.iter().chain(g.rotation.iter()) {
            assert_eq!(d.k.len(), 11);
            assert!(
                d.poles.iter().all(|z| d.region.contains(*z)),
                "{:?}",
                d.poles
            );
        }
    }

    #[test]
    fn friction_aware_design_with_three_and_four_harmonics() {
        for n in [3, 4] {
            let sigma = 0.4 * PI;
            let p = ControllerParams {
                harmonics: (1..=n).map(|k| k as f64 * sigma).collect(),
                ..ControllerParams::default()
            };
            let g = assert_stable_over(&p, &[0.75, 1.0, 1.25, 1.5], -0.5);
            for d in g.translation.iter().chain(g.rotation.iter()) {
                assert_eq!(d.k.len(), 3 + 2 * n);
                assert!(
                    d.poles.iter().all(|z| d.region.contains(*z)),
                    "{n} harmonics: poles {:?} outside {:?}",
                    d.poles,
                    d.region
                );
            }
        }
    }

    /// The full-order loops (velocity state included) with the design's gains
    /// have every pole left of `bound` at each friction factor of `spread`.
    fn assert_stable_over(p: &ControllerParams, spread: &[f64], bound: f64) -> Gains {
        use crate::control::translational::axis_model;
        let p = ControllerParams {
            design: Design::FrictionAware,
            ..p.clone()
        };
        let g = p.synthesize().unwrap();
        let home = Pose {
            p: p.p_ref,
            q: p.q_ref,
        };
        let d = passive_damping(&p.geometry, &home, p.design_friction);
        println!(
            "friction-aware: mu {:.3e}, slowest reduced-model pole {:.3}, solve {:.0} ms",
            g.mu,
            g.slowest_pole,
            g.solve_time * 1e3
        );
        for k in 0..3 {
            for &f in spread {
                // Full order, with the velocity state the design neglected.
                let spec = AxisSpec {
                    mass: p.mass,
                    damping: d[k] * f,
                    harmonics: p.harmonics.clone(),
                    region: p.region_translation,
                    margin: 0.0,
                };
                let m = axis_model(&spec);
                let worst = m.slowest_closed_loop_pole(&g.translation[k].k);
                assert!(
                    worst < bound,
                    "translation axis {k}, friction x{f}: slowest pole {worst}"
                );
                let rs = RotationalSpec {
                    l2: p.l2,
                    inertia: p.inertia[k],
                    damping: d[3 + k] * f,
                    harmonics: p.harmonics.clone(),
                    region: p.region_rotation,
                    margin: 0.0,
                };
                let m = crate::control::rotational::rotational_axis(&rs);
                let worst = m.slowest_closed_loop_pole(&g.rotation[k].k);
                assert!(
                    worst < bound,
                    "rotation axis {k}, friction x{f}: slowest pole {worst}"
                );
            }
        }
        g
    }
}
