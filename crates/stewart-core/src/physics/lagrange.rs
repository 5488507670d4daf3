//! Independent Euler-angle (Lagrange) model of the top platform, for the
//! validation of section 3.3.2 (eqs. 3.23-3.28).
//!
//! The text omits the Coriolis matrix V (3.25), so it is derived here
//! (docs/dissertation.md, note 5). Convention: `R = Rz(gamma) Ry(beta) Rx(alpha)`, body rates
//! `w = W(theta) theta'`, kinetic energy `T = 1/2 m |p'|^2 + 1/2 theta'^T M theta'`
//! with `M = W^T I_m W` (3.24 for a diagonal I_m). Lagrange's equations give
//! `M theta'' + M' theta' - 1/2 d/dtheta (theta'^T M theta') = W^T tau`
//! (the Christoffel form of `V theta'`), with the partial derivatives of W
//! written out analytically. No quaternion appears in this module.

use nalgebra::{Matrix3, SVector, Vector3};

pub type LagrangeState = SVector<f64, 12>;

/// `W(theta)`: body angular velocity from Euler angle rates.
pub fn rate_matrix(theta: &Vector3<f64>) -> Matrix3<f64> {
    let (sa, ca) = theta.x.sin_cos();
    let (sb, cb) = theta.y.sin_cos();
    Matrix3::new(1.0, 0.0, -sb, 0.0, ca, sa * cb, 0.0, -sa, ca * cb)
}

/// `dW/dtheta_k` for k = alpha, beta, gamma.
fn rate_matrix_partials(theta: &Vector3<f64>) -> [Matrix3<f64>; 3] {
    let (sa, ca) = theta.x.sin_cos();
    let (sb, cb) = theta.y.sin_cos();
    [
        Matrix3::new(0.0, 0.0, 0.0, 0.0, -sa, ca * cb, 0.0, -ca, -sa * cb),
        Matrix3::new(0.0, 0.0, -cb, 0.0, 0.0, -sa * sb, 0.0, 0.0, -ca * sb),
        Matrix3::zeros(),
    ]
}

/// Rigid body in Euler angles: state `[p, theta, p', theta']`.
pub struct LagrangeModel {
    pub mass: f64,
    pub inertia: Matrix3<f64>,
    /// Gravity vector (world).
    pub gravity: Vector3<f64>,
}

impl LagrangeModel {
    /// State derivative under world force `f` and body torque `tau`.
    pub fn derivative(
        &self,
        x: &LagrangeState,
        f: &Vector3<f64>,
        tau: &Vector3<f64>,
    ) -> LagrangeState {
        let theta: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let pdot: Vector3<f64> = x.fixed_rows::<3>(6).into();
        let thdot: Vector3<f64> = x.fixed_rows::<3>(9).into();
        let w = rate_matrix(&theta);
        let dw = rate_matrix_partials(&theta);
        let m = w.transpose() * self.inertia * w;
        let dm = dw.map(|d| d.transpose() * self.inertia * w + w.transpose() * self.inertia * d);
        let mdot = dm[0] * thdot.x + dm[1] * thdot.y + dm[2] * thdot.z;
        let grad = Vector3::from_fn(|k, _| 0.5 * thdot.dot(&(dm[k] * thdot)));
        let coriolis = mdot * thdot - grad; // V(x, x') x' of (3.23)
        let rhs = w.transpose() * tau - coriolis;
        let thddot = m
            .lu()
            .solve(&rhs)
            .unwrap_or_else(|| Vector3::repeat(f64::NAN));
        let pddot = f / self.mass + self.gravity;
        let mut out = LagrangeState::zeros();
        out.fixed_rows_mut::<3>(0).copy_from(&pdot);
        out.fixed_rows_mut::<3>(3).copy_from(&thdot);
        out.fixed_rows_mut::<3>(6).copy_from(&pddot);
        out.fixed_rows_mut::<3>(9).copy_from(&thddot);
        out
    }

    /// RK4 over `h` in `n` substeps with the loads held.
    pub fn step(
        &self,
        x: &LagrangeState,
        f: &Vector3<f64>,
        tau: &Vector3<f64>,
        h: f64,
        n: usize,
    ) -> LagrangeState {
        let dt = h / n as f64;
        let mut x = *x;
        for _ in 0..n {
            let k1 = self.derivative(&x, f, tau);
            let k2 = self.derivative(&(x + k1 * (0.5 * dt)), f, tau);
            let k3 = self.derivative(&(x + k2 * (0.5 * dt)), f, tau);
            let k4 = self.derivative(&(x + k3 * dt), f, tau);
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_is_symmetric_positive_definite() {
        // The printed (3.24) uses another angle convention than (2.13);
        // check what any M = W^T I W must be away from beta = +-pi/2.
        let i = Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0));
        let th = Vector3::new(0.3, -0.4, 0.9);
        let w = rate_matrix(&th);
        let m = w.transpose() * i * w;
        assert!((m - m.transpose()).norm() < 1e-14);
        assert!(m.cholesky().is_some());
    }

    #[test]
    fn rate_matrix_partials_match_finite_differences() {
        let th = Vector3::new(0.3, -0.4, 0.9);
        let d = rate_matrix_partials(&th);
        for k in 0..3 {
            let mut e = Vector3::zeros();
            e[k] = 1e-6;
            let fd = (rate_matrix(&(th + e)) - rate_matrix(&(th - e))) / 2e-6;
            assert!((fd - d[k]).norm() < 1e-9);
        }
    }

    #[test]
    fn torque_free_energy_is_conserved() {
        let model = LagrangeModel {
            mass: 1.0,
            inertia: Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)),
            gravity: Vector3::zeros(),
        };
        let mut x = LagrangeState::zeros();
        x[9] = 0.3;
        x[10] = 0.2;
        x[11] = -0.1;
        let energy = |x: &LagrangeState| {
            let w = rate_matrix(&x.fixed_rows::<3>(3).into()) * Vector3::new(x[9], x[10], x[11]);
            0.5 * w.dot(&(model.inertia * w))
        };
        let e0 = energy(&x);
        for _ in 0..2000 {
            x = model.step(&x, &Vector3::zeros(), &Vector3::zeros(), 1e-3, 1);
        }
        assert!((energy(&x) - e0).abs() < 1e-10 * e0.max(1.0));
    }
}
