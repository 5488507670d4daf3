//! The controller's parameters: its modes, the design's inputs, the
//! envelope the design holds for, and their validation. The design
//! computed from them is [`super::synthesis`]; the loop that runs it,
//! [`super::controller`].

use super::envelope::Envelope;
use super::frequency::FrequencyEstimation;
use super::friction::FrictionEstimation;
use super::mru::MruModel;
use super::observer::ObserverModel;
use super::region::Region;
use super::rotational::L2Params;
use super::stroke::StrokeBand;
use nalgebra::{Vector3, Vector6};
use std::f64::consts::PI;
use stewart_core::math::Quat;
use stewart_core::params::{check_finite, check_nonnegative, check_positive, fail, ParamError};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose};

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

impl ControllerParams {
    /// The reference controller of the physics tests: the platform of Table 2, Table 3's tuning,
    /// Table 4's IDC gains, the robust design at 50 N s/m of friction. The FMU's own
    /// defaults are its modelDescription's start values, not these.
    pub fn reference() -> Self {
        let sigma = 0.4 * PI;
        Self {
            mode: Mode::Proposed,
            mass: 1.36,
            inertia: Vector3::new(1.705e-4, 1.705e-4, 3.408e-4),
            gravity: 9.85,
            geometry: Geometry::table2(),
            design_friction: 50.0,
            design: Design::Robust,
            envelope: Envelope::reference(),
            harmonics: vec![sigma, 2.0 * sigma],
            region_translation: Region::TABLE3_TRANSLATION,
            region_rotation: Region::TABLE3_ROTATION,
            l2: L2Params::TABLE3,
            kp: 250.0,
            kd: 50.0,
            ki: 10.0,
            p_ref: Vector3::new(0.0, 0.0, 0.18),
            q_ref: stewart_core::math::quat_identity(),
            force_limit: 500.0,
            stroke: StrokeBand::of_reference_plant(),
            feedforward_friction: Some(50.0),
            friction_estimation: Some(FrictionEstimation::reference()),
            mru: MruModel::ideal(),
            observer_bandwidth: 0.0,
            frequency_estimation: FrequencyEstimation::reference(),
            resonator_range: 1.0,
        }
    }
}

/// Widest [`ControllerParams::resonator_range`]: the resonators may move a
/// decade either way.
pub const MAX_RESONATOR_RANGE: f64 = 10.0;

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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passive_damping_at_home_is_the_diagonal_of_j_transpose_j() {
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

    /// `resonator_range` below 1, beyond its bound or on a design that
    /// schedules no gains is refused by name.
    #[test]
    fn a_resonator_range_without_a_scheduled_design_is_refused() {
        for (r, design) in [
            (0.5, Design::Robust),
            (f64::NAN, Design::Robust),
            (MAX_RESONATOR_RANGE * 1.01, Design::Robust),
            (2.0, Design::FrictionAware),
        ] {
            let p = ControllerParams {
                resonator_range: r,
                design,
                ..ControllerParams::reference()
            };
            let e = p.validate().unwrap_err().to_string();
            assert!(e.contains("resonator_range"), "{e}");
        }
        let exact = ControllerParams {
            resonator_range: 2.0,
            design_friction: 0.0,
            ..ControllerParams::reference()
        };
        assert!(exact.validate().is_err());
    }
}
