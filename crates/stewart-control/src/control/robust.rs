//! The robust design (issue 9): one gain per axis for a whole envelope of
//! plants (leg friction, payload, actuator lag), not for one friction.
//!
//! Per axis, the gain comes from one LMI problem over several models with a
//! common Lyapunov matrix (multi-model D-stability, as Theorem 4.1's region
//! LMI (4.14) written at every model, with the gain-bound objective of
//! Theorem 4.3's design):
//!
//! - translation, the full second-order axis `m v' = u - d v` augmented as
//!   (4.7), at the nominal point (design friction, no payload) and at the four
//!   corners of the (mass, damping) rectangle. `A` is affine in `(1/m, d/m)`
//!   and `B` in `1/m`, and the rectangle maps onto the quadrilateral with
//!   those four corners, so the common Lyapunov matrix certifies every plant
//!   of the envelope (even one whose friction and payload change in time)
//!   with decay rate `CORNER_DECAY xi`; the nominal plant gets the full `xi`;
//! - rotation, the friction-dominated reduced axis of the friction-aware
//!   design (`eps' = (u - s eps) / (2 d)`) at the nominal friction and at the
//!   envelope's two frictions (`A` and `B` are affine in `1/d`);
//! - both with damping injected before the LMI sees the axis: a velocity
//!   feedback of `INJECTION` times the nominal axis damping. It narrows the
//!   damping spread the common Lyapunov matrix must cover (15x becomes 3.7x)
//!   and damps the modes that the actuator lag would otherwise destabilize.
//!
//! What the LMIs do not contain (the payload's inertia on the rotational
//! axes, the actuator lag, the communication step, Jacobi exchange) is
//! certified on the sampled loop: [`super::sampled`] checks the spectral
//! radius of every axis at every corner of the envelope, lag included,
//! under both exchanges, and initialization refuses a design that fails.

use super::controller::ControllerParams;
use super::region::Region;
use super::translational::{
    augmented_axis, balancing, hinf_norm, reduced_axis, AxisDesign, AxisModel,
};
use crate::lmi::{Affine, Problem};
use nalgebra::{DMatrix, DVector};
use stewart_core::params::{check_nonnegative, fail, ParamError};

/// The plants the robust design holds for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Envelope {
    /// Lowest and highest leg friction, as shares of the design friction.
    pub friction: (f64, f64),
    /// Heaviest payload (kg).
    pub payload_mass: f64,
    /// Farthest the payload's centre of mass may be from the platform's
    /// z axis (m).
    pub payload_offset_horizontal: f64,
    /// Farthest it may be above or below the platform's centre (m).
    pub payload_offset_vertical: f64,
    /// Largest principal inertia of the payload about its own centre (kg m^2).
    pub payload_inertia: f64,
    /// Longest actuator force lag (s).
    pub lag: f64,
}

impl Default for Envelope {
    /// Issue 9's envelope on the lab platform: 10 to 150 N s/m at the design
    /// friction of 50, up to 4 kg at the offsets of 5.3.2 (20 mm off the
    /// axis, 30 mm up), lag up to 20 ms.
    fn default() -> Self {
        Self {
            friction: (0.2, 3.0),
            payload_mass: 4.0,
            payload_offset_horizontal: 0.02,
            payload_offset_vertical: 0.03,
            payload_inertia: 3e-4,
            lag: 0.02,
        }
    }
}

impl Envelope {
    /// Checks the envelope's own numbers, named as the modelDescription does.
    pub fn validate(&self) -> Result<(), ParamError> {
        let (lo, hi) = self.friction;
        if !(lo.is_finite() && lo > 0.0 && lo <= 1.0) {
            return fail(
                "envelope_friction_min",
                format!("must be in (0, 1] (a share of design_friction), got {lo}"),
            );
        }
        if !(hi.is_finite() && hi >= 1.0) {
            return fail(
                "envelope_friction_max",
                format!("must be at least 1 (a share of design_friction), got {hi}"),
            );
        }
        check_nonnegative("envelope_payload_m", self.payload_mass)?;
        check_nonnegative("envelope_payload_rh", self.payload_offset_horizontal)?;
        check_nonnegative("envelope_payload_rz", self.payload_offset_vertical)?;
        check_nonnegative("envelope_payload_I", self.payload_inertia)?;
        check_nonnegative("envelope_lag", self.lag)
    }

    /// The largest inertia the payload adds about the platform's body axes
    /// through its centre (parallel axes, `m d^2 + I_p`, `d` the distance
    /// from the axis): `m (r_h^2 + r_z^2) + I_p` about x and y, `m r_h^2 +
    /// I_p` about z.
    pub fn added_inertia(&self) -> [f64; 3] {
        let (h, v) = (
            self.payload_offset_horizontal.powi(2),
            self.payload_offset_vertical.powi(2),
        );
        let m = self.payload_mass;
        [m * (h + v), m * (h + v), m * h].map(|i| i + self.payload_inertia)
    }
}

/// Velocity feedback injected on every axis, as a share of the axis's
/// nominal damping (translation) or of its nominal rotational damping.
pub const INJECTION: [f64; 2] = [0.5, 0.1];

/// Decay rate certified at the envelope's corners, as a share of the
/// region's `xi` (which the nominal plant keeps).
pub const CORNER_DECAY: f64 = 0.35;

/// One model of a multi-model problem and the decay rate it must have.
struct Model {
    axis: AxisModel,
    decay: f64,
}

/// [`solve_scaled`] at the state scaling `t`, and where Clarabel stops
/// short (the gain-bound normalization `Q >= I` conditions the problem by
/// the scale, as in the friction-aware design), at other ones: every
/// scale's answer is a point of the same feasible set.
fn solve(
    models: &[Model],
    t: &DMatrix<f64>,
    input_scale: f64,
) -> Result<(DVector<f64>, f64), String> {
    let mut failures = Vec::new();
    for scale in STATE_SCALES {
        match solve_scaled(models, &(t * scale), input_scale) {
            Ok(k) => return Ok(k),
            Err(e) => failures.push(format!("state scale {scale}: {e}")),
        }
    }
    Err(failures.join("; "))
}

/// State scales [`solve`] tries, in order.
const STATE_SCALES: [f64; 5] = [1.0, 0.3, 0.1, 0.03, 0.01];

/// Multi-model D-stability with the gain-bound objective: one `Q`, one `Y`;
/// at every model `A Q + Q A^T + B Y + Y^T B^T + 2 decay Q < 0`;
/// `Q >= I` and `[[t, Y], [Y^T, I]] >= 0`, minimize `t`; `K = Y Q^-1`.
/// Solved in the state scaling `t` with the input in units of `input_scale`.
fn solve_scaled(
    models: &[Model],
    t: &DMatrix<f64>,
    input_scale: f64,
) -> Result<(DVector<f64>, f64), String> {
    let n = models[0].axis.a.nrows();
    let t_inv = DMatrix::from_diagonal(&t.diagonal().map(|x| 1.0 / x));
    let mut p = Problem::new();
    let q = p.symmetric(n).expr();
    let y = p.full(1, n).expr();
    let bound = p.scalar();
    for (i, m) in models.iter().enumerate() {
        let a = &t_inv * &m.axis.a * t;
        let b = &t_inv * &m.axis.b_u * input_scale;
        let g = &q.left(&a) + &y.left(&b);
        p.less_than(
            &format!("decay {} (model {})", m.decay, i + 1),
            &(&g.sym() + &q.scale(2.0 * m.decay)),
            1e-9,
        );
    }
    let gain = Affine::blocks(&[
        vec![bound.times_identity(1), y.clone()],
        vec![y.transpose(), Affine::identity(n)],
    ]);
    p.greater_than("Q >= I", &(&q - &Affine::identity(n)), 0.0);
    p.greater_than("gain bound", &gain, 0.0);
    p.minimize(bound, 1.0);
    let sol = p.solve()?;
    let q_inv = sol
        .value(&q)
        .cholesky()
        .ok_or("Q is not positive definite at the solution")?
        .inverse();
    let k = sol.value(&y) * q_inv * &t_inv * input_scale;
    Ok((k.row(0).transpose(), sol.solve_time))
}

/// The nominal and corner frictions of the envelope (N s/m).
fn frictions(p: &ControllerParams, e: &Envelope) -> [f64; 3] {
    let f = p.design_friction;
    [f, f * e.friction.0, f * e.friction.1]
}

/// The design is solved in a time unit `tn` times the platform's (`tn` =
/// Table 3's region centre over this design's: 1 on the lab platform), so a
/// Froude-scaled platform solves the lab platform's LMIs to rounding and
/// gets the Froude image of its gain. With `t' = t / tn` the axis keeps its
/// form for `v~ = tn v`, each resonant pair `(x1, x2) -> (x1 / tn^2, x2 /
/// tn)`, the integral `z / tn`, every rate `tn` times faster and the force
/// `u~ = tn^2 u`: `K = K~ S / tn^2` with `S = diag(1, tn, 1/tn^2, 1/tn,
/// ..., 1/tn)`.
fn translation_in_own_time(k: DVector<f64>, tn: f64) -> DVector<f64> {
    let n = k.len();
    DVector::from_fn(n, |i, _| {
        let s = match i {
            0 => 1.0,
            1 => tn,
            _ if i == n - 1 => 1.0 / tn,
            _ if i % 2 == 0 => 1.0 / (tn * tn),
            _ => 1.0 / tn,
        };
        k[i] * s / (tn * tn)
    })
}

/// The reduced axis `[y, resonant..., z]` in the time unit `tn` (as the
/// friction-aware design's): `u~ = tn u`, `K = K~ diag(1, 1/tn^2, 1/tn,
/// ..., 1/tn) / tn`.
fn reduced_in_own_time(k: DVector<f64>, tn: f64) -> DVector<f64> {
    let n = k.len();
    DVector::from_fn(n, |i, _| {
        let s = match i {
            0 => 1.0,
            _ if i == n - 1 => 1.0 / tn,
            _ if i % 2 == 1 => 1.0 / (tn * tn),
            _ => 1.0 / tn,
        };
        k[i] * s / tn
    })
}

/// Translation axis with nominal damping `d_unit` per N s/m of leg friction.
pub fn translation(p: &ControllerParams, e: &Envelope, d_unit: f64) -> Result<AxisDesign, String> {
    let region = p.region_translation;
    let tn = Region::TABLE3_TRANSLATION.centre / region.centre;
    let harmonics: Vec<f64> = p.harmonics.iter().map(|w| w * tn).collect();
    let nominal = p.design_friction * d_unit;
    let injected = INJECTION[0] * nominal;
    let [f_nom, f_lo, f_hi] = frictions(p, e);
    // In the time unit tn: every damping-to-mass ratio tn times larger.
    let axis = |mass: f64, f: f64| {
        augmented_axis(1.0, 0.0, tn * (f * d_unit + injected), mass, &harmonics)
    };
    let heavy = p.mass + e.payload_mass;
    let xi = region.xi * tn;
    let mut models = vec![Model {
        axis: axis(p.mass, f_nom),
        decay: xi,
    }];
    for (mass, f) in [(p.mass, f_lo), (p.mass, f_hi), (heavy, f_lo), (heavy, f_hi)] {
        models.push(Model {
            axis: axis(mass, f),
            decay: CORNER_DECAY * xi,
        });
    }
    let centre = region.centre * tn;
    let t = balancing(models[0].axis.a.nrows(), 2, &harmonics, centre);
    // The input in units of the force that holds a unit position error at
    // the region's speed against the nominal damping (N per m), in the
    // time unit tn (u~ = tn^2 u).
    let (k, solve_time) = solve(&models, &t, tn * tn * nominal * region.centre)?;
    let mut k = translation_in_own_time(k, tn);
    k[1] -= injected;
    let plant = augmented_axis(1.0, 0.0, f_nom * d_unit, p.mass, &p.harmonics);
    // Not an LMI bound here (the objective is the gain's): the nominal
    // closed loop's H-infinity norm from F_ext to the state, as (4.12)'s mu
    // bounds it for the other designs, by a frequency sweep.
    let closed = &plant.a + &plant.b_u * k.transpose();
    Ok(AxisDesign {
        mu: hinf_norm(&closed, &plant.b_phi),
        poles: plant.closed_loop_poles(&k),
        k,
        solve_time,
        region,
    })
}

/// Rotation axis with nominal leg damping `d_unit` per N s/m.
pub fn rotation(p: &ControllerParams, e: &Envelope, d_unit: f64) -> Result<AxisDesign, String> {
    let region = p.region_rotation;
    let tn = Region::TABLE3_ROTATION.centre / region.centre;
    let harmonics: Vec<f64> = p.harmonics.iter().map(|w| w * tn).collect();
    let l = &p.l2;
    let r2 = l.rho * l.rho;
    let l2_damping = 2.0 * l.a / r2;
    let stiffness = 2.0 * (l.b1 + l.b2) / r2;
    let injected = INJECTION[1] * (l2_damping + p.design_friction * d_unit);
    let damping = |f: f64| l2_damping + f * d_unit + injected;
    let [f_nom, f_lo, f_hi] = frictions(p, e);
    let d_nom = damping(f_nom);
    // eps' = (u - s eps) / (2 d) with u = 2 d_nom u~, in the time unit tn
    // (u~ scaled by tn): gain d_nom / d, stiffness tn s / (2 d_nom).
    let axis = |f: f64| {
        reduced_axis(
            d_nom / damping(f),
            tn * stiffness / (2.0 * d_nom),
            &harmonics,
        )
    };
    let xi = region.xi * tn;
    let models: Vec<Model> = [
        (f_nom, xi),
        (f_lo, CORNER_DECAY * xi),
        (f_hi, CORNER_DECAY * xi),
    ]
    .into_iter()
    .map(|(f, decay)| Model {
        axis: axis(f),
        decay,
    })
    .collect();
    let t = balancing(models[0].axis.a.nrows(), 1, &harmonics, region.centre * tn);
    let (k_reduced, solve_time) = solve(&models, &t, 1.0)?;
    let k_reduced = reduced_in_own_time(k_reduced, tn) * (2.0 * d_nom);
    let poles =
        reduced_axis(1.0 / (2.0 * d_nom), stiffness, &p.harmonics).closed_loop_poles(&k_reduced);
    // The controller's layout [k_eps, k_w, k_c...]: the rate gain is the injection.
    let k = DVector::from_iterator(
        k_reduced.len() + 1,
        std::iter::once(k_reduced[0])
            .chain(std::iter::once(-injected))
            .chain(k_reduced.iter().skip(1).copied()),
    );
    Ok(AxisDesign {
        mu: f64::NAN,
        poles,
        k,
        solve_time,
        region,
    })
}
