//! Exponential integration of the plant: the second-order exponential
//! Runge-Kutta method ETD2RK (Cox and Matthews, J. Comput. Phys. 176, 2002),
//! which is exact for the linear stiff part and keeps its order however
//! stiff that part is (Hochbruck and Ostermann, SIAM J. Numer. Anal. 43,
//! 2005: it meets the stiff order conditions for order 2).
//!
//! What makes the plant stiff is linear in the twist `nu = [v (world);
//! w (body)]`: the leg dampers (friction, plus end-stop damping on a leg
//! beyond its stroke) act through `M nu' = -D nu + ...`, `D = J^T C J`, with
//! `J` the top Jacobian in twist coordinates. Split `nu' = A nu + n(t, y)`
//! with `A = -M^-1 D` frozen at the start of the substep and `n` the rest of
//! the exact derivative (rigid-body terms, held leg forces, the deck's
//! motion, and whatever of the damping the frozen `A` misses):
//!
//! ```text
//! nu_a = e^{hA} nu_0 + h phi1(hA) n_0                 (stage at t + h)
//! nu_1 = nu_a + h phi2(hA) (n_a - n_0)
//! ```
//!
//! The pose follows the twist's exact integral over the substep under the
//! same interpolation of `n`, `h phi1 nu_0 + h^2 phi2 n_0 (+ h^2 phi3 (n_a -
//! n_0))`, as a world displacement of the reference point and a body
//! rotation vector. The force lag is solved exactly for the held command.
//!
//! Freezing `A` costs an eigendecomposition (about 2.8 us with its
//! Cholesky factor and phi functions, twice the rest of the step), so the
//! operator is kept from substep to substep while the damping and mass
//! matrices stay within [`REUSE_TOLERANCE`] of the frozen ones, and the
//! stance it was frozen at is part of the FMU state.
//!
//! `A` is diagonal in the basis where `M = L L^T` and `L^-1 D L^-T = V Λ
//! V^T`: `phi_k(hA) = T phi_k(-h Λ) T^-1` with `T = L^-T V`.

use super::kinematics::{Legs, Pose};
use super::plant::{PlantConfig, PlantInputs, PlantState};
use crate::math::{quat_from_rotation_vector, quat_mul, rotation, Quat};
use nalgebra::{Matrix6, Vector3, Vector6};

/// `phi_0 .. phi_3` at `z`: `phi_0 = e^z`, `phi_{k+1}(z) = (phi_k(z) -
/// 1/k!) / z`, by their series near 0 where the recurrence cancels.
pub fn phi(z: f64) -> [f64; 4] {
    if z.abs() < 1.0 {
        // phi_k(z) = sum_j z^j / (j + k)!
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate() {
            let mut term = 1.0 / (1..=k).map(|i| i as f64).product::<f64>();
            let mut sum = 0.0;
            for j in 1..=18 {
                sum += term;
                term *= z / (j + k) as f64;
            }
            *o = sum;
        }
        return out;
    }
    let e = z.exp();
    let p1 = (e - 1.0) / z;
    let p2 = (p1 - 1.0) / z;
    let p3 = (p2 - 0.5) / z;
    [e, p1, p2, p3]
}

/// Largest relative change of the damping or mass matrix for which a
/// frozen operator is kept. What the frozen `A` then misses is treated
/// explicitly: at most `REUSE_TOLERANCE * h lambda_max` of the stiffest
/// decay over a substep, and never more than [`EXPLICIT_SHARE`]. The
/// error this adds is proportional to the tolerance (tests/physics.rs
/// measures it); at 1e-3 the default plant on the (5.4) ride refreezes
/// about one step in five and stays within 2e-8 m of RK4 at 64 substeps.
pub const REUSE_TOLERANCE: f64 = 1e-3;
/// Largest `h lambda_max` times the relative change that stays explicit.
pub const EXPLICIT_SHARE: f64 = 0.0125;

/// The damping operator `A = -M^-1 D` frozen at one stance, diagonalised,
/// and that stance: the top and base poses it is a pure function of, so a
/// saved state rebuilds it bit for bit.
#[derive(Clone, Debug)]
pub struct FrozenDamping {
    top: Pose,
    base: Pose,
    damping: Matrix6<f64>,
    mass: Matrix6<f64>,
    /// Which legs had their end-stop damper in `damping`.
    in_contact: [bool; 6],
    /// `T = L^-T V`: modal coordinates to twist.
    to_twist: Matrix6<f64>,
    /// `T^-1 = V^T L^T`.
    to_modes: Matrix6<f64>,
    /// The decay rates `lambda_i >= 0` of `A`'s modes.
    rate: Vector6<f64>,
    /// `phi_k(-h lambda_i)` per mode, for the substep `h` they were taken at.
    phi: Option<(f64, [Vector6<f64>; 4])>,
}

/// The exponential integrator's memory between steps: the frozen damping
/// operator, kept while the stance changes little.
#[derive(Clone, Debug, Default)]
pub struct ExponentialCache {
    frozen: Option<FrozenDamping>,
    /// Operators built so far (a measure of the cache's use).
    pub rebuilds: u64,
    /// Freeze the operator afresh at every substep (the method without
    /// reuse, exactly second order; for validation).
    pub always_refreeze: bool,
}

impl ExponentialCache {
    /// A cache that freezes the operator afresh at every substep.
    pub fn refreezing() -> Self {
        Self {
            always_refreeze: true,
            ..Self::default()
        }
    }

    /// The stance (top pose, deck pose) the operator was frozen at, none
    /// when nothing is frozen, for a saved state.
    pub fn stance(&self) -> Option<(Pose, Pose)> {
        self.frozen.as_ref().map(|f| (f.top, f.base))
    }

    /// Rebuilds the cache frozen at `stance` (as [`Self::stance`] gave it).
    pub fn from_stance(cfg: &PlantConfig, stance: Option<(Pose, Pose)>) -> Result<Self, String> {
        let Some((top, base)) = stance else {
            return Ok(Self::default());
        };
        let finite = |p: &Pose| p.p.iter().chain(p.q.iter()).all(|x| x.is_finite());
        let unit = |q: &Quat| (q.norm() - 1.0).abs() < 1e-9;
        if !finite(&top) || !finite(&base) || !unit(&top.q) || !unit(&base.q) {
            return Err(
                "the integrator's saved stance is not two finite poses with unit quaternions"
                    .into(),
            );
        }
        let legs = Legs::new(&cfg.geometry, &top, &base);
        let frozen = FrozenDamping::new(cfg, top, base, &legs)
            .ok_or("the integrator's saved stance gives no damping operator")?;
        Ok(Self {
            frozen: Some(frozen),
            ..Self::default()
        })
    }
}

/// Damping `D = J^T C J` of the legs at `legs` in twist coordinates, the
/// mass matrix, and which legs are beyond their stroke.
fn damping_and_mass(
    cfg: &PlantConfig,
    top_q: &Quat,
    legs: &Legs,
) -> (Matrix6<f64>, Matrix6<f64>, [bool; 6]) {
    let r = rotation(top_q);
    let mut jacobian = legs.jacobian_top();
    let angular = jacobian.fixed_view::<6, 3>(0, 3) * r;
    jacobian.fixed_view_mut::<6, 3>(0, 3).copy_from(&angular);
    let a = &cfg.actuator;
    let in_contact = legs.length.map(|l| l < a.stroke_min || l > a.stroke_max);
    let mut scaled = jacobian;
    for (i, contact) in in_contact.iter().enumerate() {
        let c = a.friction + if *contact { a.stop_damping } else { 0.0 };
        scaled.row_mut(i).scale_mut(c);
    }
    (
        jacobian.transpose() * scaled,
        cfg.mass.mass_matrix(&r),
        in_contact,
    )
}

impl FrozenDamping {
    /// `None` when the mass matrix is not positive definite or the damping
    /// is not finite (a non-finite state).
    fn new(cfg: &PlantConfig, top: Pose, base: Pose, legs: &Legs) -> Option<Self> {
        let (damping, mass, in_contact) = damping_and_mass(cfg, &top.q, legs);
        Self::from_matrices(top, base, damping, mass, in_contact)
    }

    fn from_matrices(
        top: Pose,
        base: Pose,
        damping: Matrix6<f64>,
        mass: Matrix6<f64>,
        in_contact: [bool; 6],
    ) -> Option<Self> {
        let l = mass.cholesky()?.unpack();
        let l_inv = l.solve_lower_triangular(&Matrix6::identity())?;
        let s = l_inv * damping * l_inv.transpose();
        if !s.iter().all(|v| v.is_finite()) {
            return None;
        }
        let eig = ((s + s.transpose()) * 0.5).symmetric_eigen();
        Some(Self {
            top,
            base,
            damping,
            mass,
            in_contact,
            to_twist: l_inv.transpose() * eig.eigenvectors,
            to_modes: eig.eigenvectors.transpose() * l.transpose(),
            rate: eig.eigenvalues.map(|v| v.max(0.0)),
            phi: None,
        })
    }

    /// Does this operator still stand for the damping and mass at a stance
    /// for a substep `h`?
    fn still_fits(
        &self,
        damping: &Matrix6<f64>,
        mass: &Matrix6<f64>,
        in_contact: &[bool; 6],
        h: f64,
    ) -> bool {
        let stiffest = h * self.rate.max();
        let tolerance = REUSE_TOLERANCE.min(EXPLICIT_SHARE / stiffest.max(1e-300));
        in_contact == &self.in_contact
            && (damping - self.damping).norm() <= tolerance * self.damping.norm()
            && (mass - self.mass).norm() <= tolerance * self.mass.norm()
    }

    /// `phi_0 .. phi_3` of `-h lambda_i`, per mode.
    fn phi(&mut self, h: f64) -> [Vector6<f64>; 4] {
        match self.phi {
            Some((at, phi)) if at == h => phi,
            _ => {
                let by_mode = self.rate.map(|r| phi(-h * r));
                let out = [0, 1, 2, 3].map(|k| Vector6::from_fn(|i, _| by_mode[i][k]));
                self.phi = Some((h, out));
                out
            }
        }
    }
}

impl ExponentialCache {
    /// The frozen operator for a substep of `h` at this stance: the one
    /// kept if it still fits, else one frozen here.
    fn operator(
        &mut self,
        cfg: &PlantConfig,
        top: &Pose,
        base: &Pose,
        legs: &Legs,
        h: f64,
    ) -> Option<&mut FrozenDamping> {
        let (damping, mass, in_contact) = damping_and_mass(cfg, &top.q, legs);
        let fits = !self.always_refreeze
            && self
                .frozen
                .as_ref()
                .is_some_and(|f| f.still_fits(&damping, &mass, &in_contact, h));
        if !fits {
            self.frozen = Some(FrozenDamping::from_matrices(
                *top, *base, damping, mass, in_contact,
            )?);
            self.rebuilds += 1;
        }
        self.frozen.as_mut()
    }
}

fn twist_of(x: &PlantState) -> Vector6<f64> {
    Vector6::new(x.v.x, x.v.y, x.v.z, x.w.x, x.w.y, x.w.z)
}

fn twist_rate(dx: &PlantState) -> Vector6<f64> {
    twist_of(&PlantState {
        v: dx.v,
        w: dx.w,
        ..*dx
    })
}

/// `x0` moved by the world displacement and body rotation vector in
/// `travel`, with twist `nu` and actuator forces `f_act`.
fn moved(
    x0: &PlantState,
    travel: &Vector6<f64>,
    nu: &Vector6<f64>,
    f_act: Vector6<f64>,
) -> PlantState {
    let theta = Vector3::new(travel[3], travel[4], travel[5]);
    PlantState {
        p: x0.p + travel.fixed_rows::<3>(0),
        v: nu.fixed_rows::<3>(0).into(),
        q: quat_mul(&x0.q, &quat_from_rotation_vector(&theta)).normalize(),
        w: nu.fixed_rows::<3>(3).into(),
        f_act,
    }
}

impl PlantConfig {
    /// The actuator forces `s` seconds on from `f0` under the held command:
    /// the force lag's exact solution.
    fn lagged_force(&self, f0: &Vector6<f64>, u: &PlantInputs, s: f64) -> Vector6<f64> {
        let a = &self.actuator;
        if a.lag <= 0.0 {
            return *f0;
        }
        let decay = (-s / a.lag).exp();
        Vector6::from_fn(|i, _| {
            let target = a.saturate(u.leg_force[i]);
            target + (f0[i] - target) * decay
        })
    }

    /// One ETD2RK substep of `h` from `x0` at `s` seconds into the step.
    fn exponential_substep(
        &self,
        x0: &PlantState,
        u: &PlantInputs,
        s: f64,
        h: f64,
        cache: &mut ExponentialCache,
    ) -> PlantState {
        let base = u.base.extrapolate(s);
        let (dx0, legs) = self.derivative_and_legs(x0, u, &base);
        let Some(m) = cache.operator(self, &x0.pose(), &base, &legs, h) else {
            return PlantState::from_vector(&super::plant::StateVector::repeat(f64::NAN));
        };
        let [e, p1, p2, p3] = m.phi(h);
        let z0 = m.to_modes * twist_of(x0);
        // Modal n = T^-1 nu' - Λ-part: n = nu' - A nu, with A = -T Λ T^-1.
        let n0 = m.to_modes * twist_rate(&dx0) + m.rate.component_mul(&z0);
        let z_a = e.component_mul(&z0) + p1.component_mul(&n0) * h;
        let travel_a = p1.component_mul(&z0) * h + p2.component_mul(&n0) * (h * h);
        let f_end = self.lagged_force(&x0.f_act, u, h);
        let x_a = moved(x0, &(m.to_twist * travel_a), &(m.to_twist * z_a), f_end);
        let dx_a = self.derivative(&x_a, u, &u.base.extrapolate(s + h));
        let n_a = m.to_modes * twist_rate(&dx_a) + m.rate.component_mul(&z_a);
        let dn = n_a - n0;
        let z1 = z_a + p2.component_mul(&dn) * h;
        let travel = travel_a + p3.component_mul(&dn) * (h * h);
        moved(x0, &(m.to_twist * travel), &(m.to_twist * z1), f_end)
    }

    /// Advances the state over `h` seconds with inputs held (deck extrapolated
    /// with its twist), by ETD2RK on `n` equal substeps, keeping the frozen
    /// damping operator in `cache` while it fits.
    pub fn step_exponential_cached(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        h: f64,
        n: usize,
        cache: &mut ExponentialCache,
    ) -> PlantState {
        let dt = h / n as f64;
        let mut state = *x;
        for k in 0..n {
            state = self.exponential_substep(&state, u, k as f64 * dt, dt, cache);
        }
        state
    }

    /// [`Self::step_exponential_cached`] with the operator frozen afresh at
    /// every substep.
    pub fn step_exponential(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        h: f64,
        n: usize,
    ) -> PlantState {
        self.step_exponential_cached(x, u, h, n, &mut ExponentialCache::refreezing())
    }
}
