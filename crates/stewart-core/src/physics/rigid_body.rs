//! Newton-Euler dynamics of the top platform (eqs. 3.18-3.20), written about
//! the platform's reference point O_T so that an off-centre payload
//! (section 5.3.2) adds its offset terms.
//!
//! Without payload the centre of mass is O_T and this reduces exactly to
//! (3.20): `m v' = F`, `I_m w' = tau - S(w) I_m w`.

use crate::math::skew;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Mass properties of the moving body about its reference point.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Total mass `M` (kg).
    pub mass: f64,
    /// Centre of mass relative to the reference point, body frame (m).
    pub com: Vector3<f64>,
    /// Inertia about the reference point, body frame (kg m^2).
    pub inertia: Matrix3<f64>,
}

impl MassProperties {
    /// The bare platform: mass `m`, inertia `i_m` about its centre of mass.
    pub fn platform(m: f64, i_m: Matrix3<f64>) -> Self {
        Self {
            mass: m,
            com: Vector3::zeros(),
            inertia: i_m,
        }
    }

    /// Adds a rigid payload of mass `m_l` whose centre of mass sits at `r_l`
    /// (body frame, from the reference point) with inertia `i_l` about its own
    /// centre of mass (parallel-axis theorem).
    pub fn with_payload(&self, m_l: f64, r_l: Vector3<f64>, i_l: Matrix3<f64>) -> Self {
        let mass = self.mass + m_l;
        if m_l == 0.0 {
            let mut out = self.clone();
            out.inertia += i_l;
            return out;
        }
        let com = (self.com * self.mass + r_l * m_l) / mass;
        let shift = (Matrix3::identity() * r_l.norm_squared() - r_l * r_l.transpose()) * m_l;
        Self {
            mass,
            com,
            inertia: self.inertia + i_l + shift,
        }
    }

    /// Spatial mass matrix in mixed coordinates `[a_O (world); w' (body)]`:
    /// `[[M I, -M R S(c)], [M S(c) R^T, I_O]]`, symmetric positive definite.
    pub fn mass_matrix(&self, r: &Matrix3<f64>) -> Matrix6<f64> {
        let mc = skew(&self.com) * self.mass;
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-r * mc));
        m.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(mc * r.transpose()));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        m
    }

    /// Accelerations `(a_O world, w' body)` under world force `f` and body
    /// torque `tau` about the reference point, both excluding gravity, with
    /// gravity `g` (world) acting at the centre of mass.
    pub fn accelerations(
        &self,
        r: &Matrix3<f64>,
        w: &Vector3<f64>,
        f: &Vector3<f64>,
        tau: &Vector3<f64>,
        g: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let weight = g * self.mass;
        let f_tot = f + weight - r * w.cross(&w.cross(&self.com)) * self.mass;
        let tau_tot =
            tau + self.com.cross(&(r.transpose() * weight)) - w.cross(&(self.inertia * w));
        if self.com == Vector3::zeros() {
            // (3.20) exactly: decoupled translation and rotation.
            let wdot = self
                .inertia
                .cholesky()
                .map(|c| c.solve(&tau_tot))
                .unwrap_or_else(|| Vector3::repeat(f64::NAN));
            return (f_tot / self.mass, wdot);
        }
        let rhs = Vector6::new(f_tot.x, f_tot.y, f_tot.z, tau_tot.x, tau_tot.y, tau_tot.z);
        let acc = self
            .mass_matrix(r)
            .cholesky()
            .map(|c| c.solve(&rhs))
            .unwrap_or_else(|| Vector6::repeat(f64::NAN));
        (acc.fixed_rows::<3>(0).into(), acc.fixed_rows::<3>(3).into())
    }

    /// Kinetic energy for reference-point velocity `v` (world) and body rate `w`.
    pub fn kinetic_energy(&self, r: &Matrix3<f64>, v: &Vector3<f64>, w: &Vector3<f64>) -> f64 {
        0.5 * self.mass * v.norm_squared()
            + self.mass * v.dot(&(r * w.cross(&self.com)))
            + 0.5 * w.dot(&(self.inertia * w))
    }

    /// Linear momentum (world).
    pub fn linear_momentum(
        &self,
        r: &Matrix3<f64>,
        v: &Vector3<f64>,
        w: &Vector3<f64>,
    ) -> Vector3<f64> {
        (v + r * w.cross(&self.com)) * self.mass
    }

    /// Angular momentum about the centre of mass, world frame.
    pub fn angular_momentum_com(&self, r: &Matrix3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
        let c = self.com;
        let i_com =
            self.inertia - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * self.mass;
        r * (i_com * w)
    }
}
