//! Leg forces within the force limit. (4.83) gives the leg forces `f` with
//! `J^T f = w` for the commanded wrench `w`; when one of them exceeds the
//! limit `F`, the forces are chosen instead by the small QP
//!
//! ```text
//! minimise 1/2 |J^T f - w|^2   subject to  -F <= f_k <= F,
//! ```
//!
//! the wrench closest to the commanded one that the legs can give, solved
//! with Clarabel in the scaled variable `f / F`. A solver failure falls back
//! to scaling `f` down uniformly, which keeps the wrench's direction.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{Matrix6, Vector6};

/// How a wrench's leg forces were bounded.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Allocation {
    /// `J^-T w` was within the limit: the forces are exactly (4.83)'s.
    #[default]
    Exact,
    /// The QP's forces, every one within the limit.
    Bounded,
    /// The QP failed: `J^-T w` scaled down to the limit.
    Scaled,
}

/// Leg forces within `limit` for the wrench `w`, given (4.83)'s `exact`
/// forces and `jt` = J^T.
pub fn within_limit(
    jt: &Matrix6<f64>,
    w: &Vector6<f64>,
    exact: Vector6<f64>,
    limit: f64,
) -> (Vector6<f64>, Allocation) {
    let peak = exact.amax();
    if peak <= limit {
        return (exact, Allocation::Exact);
    }
    match bounded_least_squares(jt, w, limit) {
        Some(f) => (f, Allocation::Bounded),
        None => (exact * (limit / peak), Allocation::Scaled),
    }
}

/// The QP in `x = f / limit`, the wrench scaled to unit size.
fn bounded_least_squares(jt: &Matrix6<f64>, w: &Vector6<f64>, limit: f64) -> Option<Vector6<f64>> {
    let size = w.norm().max(f64::MIN_POSITIVE);
    let a = jt * (limit / size);
    let b = w / size;
    let p = a.transpose() * a;
    let q = -(a.transpose() * b);
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..6 {
        for i in 0..=j {
            rows.push(i);
            cols.push(j);
            vals.push(p[(i, j)]);
        }
    }
    let p = CscMatrix::new_from_triplets(6, 6, rows, cols, vals);
    // x_k <= 1 and -x_k <= 1: [I; -I] x + s = 1, s >= 0.
    let rows: Vec<usize> = (0..12).collect();
    let cols: Vec<usize> = (0..6).chain(0..6).collect();
    let vals: Vec<f64> = [1.0; 6].into_iter().chain([-1.0; 6]).collect();
    let bounds = CscMatrix::new_from_triplets(12, 6, rows, cols, vals);
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(100)
        .build()
        .ok()?;
    let cones = [SupportedConeT::NonnegativeConeT(12)];
    let mut solver =
        DefaultSolver::new(&p, q.as_slice(), &bounds, &[1.0; 12], &cones, settings).ok()?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let x = &solver.solution.x;
            x.iter()
                .all(|v| v.is_finite())
                .then(|| Vector6::from_fn(|k, _| x[k].clamp(-1.0, 1.0) * limit))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A well-conditioned J^T like the platform's at home.
    fn jt() -> Matrix6<f64> {
        Matrix6::from_fn(|i, j| {
            if i == j {
                1.0
            } else {
                0.3 * ((i + 2 * j) as f64).sin()
            }
        })
    }

    #[test]
    fn forces_within_the_limit_are_left_exactly_as_they_are() {
        let f = Vector6::new(1.0, -2.0, 3.0, -4.0, 5.0, -6.0);
        let w = jt() * f;
        assert_eq!(within_limit(&jt(), &w, f, 6.0), (f, Allocation::Exact));
    }

    /// The QP's answer is within the bounds and satisfies the optimality
    /// conditions of a box-constrained least squares problem: the gradient
    /// of 1/2 |J^T f - w|^2 vanishes on free forces and points outward on
    /// forces at a bound; no feasible nudge lowers the wrench error.
    #[test]
    fn over_the_limit_the_forces_are_the_closest_wrench_the_legs_can_give() {
        let a = jt();
        let exact = Vector6::new(900.0, -40.0, 120.0, -700.0, 30.0, 10.0);
        let w = a * exact;
        let limit = 500.0;
        let (f, how) = within_limit(&a, &w, exact, limit);
        assert_eq!(how, Allocation::Bounded);
        assert!(f.amax() <= limit);
        let g = a.transpose() * (a * f - w);
        let scale = g.amax().max(1.0);
        for k in 0..6 {
            if f[k] >= limit * (1.0 - 1e-6) {
                assert!(g[k] <= 1e-5 * scale, "upper bound {k}: gradient {}", g[k]);
            } else if f[k] <= -limit * (1.0 - 1e-6) {
                assert!(g[k] >= -1e-5 * scale, "lower bound {k}: gradient {}", g[k]);
            } else {
                assert!(g[k].abs() <= 1e-5 * scale, "free {k}: gradient {}", g[k]);
            }
        }
        let error = |f: &Vector6<f64>| (a * f - w).norm();
        for k in 0..6 {
            for step in [-1.0, 1.0] {
                let mut nudged = f;
                nudged[k] = (f[k] + step).clamp(-limit, limit);
                assert!(error(&nudged) >= error(&f) * (1.0 - 1e-9));
            }
        }
        // And better than scaling the exact forces down.
        assert!(error(&f) < error(&(exact * (limit / exact.amax()))));
    }

    #[test]
    fn huge_wrenches_are_bounded_too() {
        let a = jt();
        let exact = Vector6::new(3e7, -1e8, 2e6, 5e7, -4e7, 1e5);
        let (f, how) = within_limit(&a, &(a * exact), exact, 500.0);
        assert_ne!(how, Allocation::Exact);
        assert!(f.amax() <= 500.0 && f.iter().all(|x| x.is_finite()));
    }
}
