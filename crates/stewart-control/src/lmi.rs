//! A small LMI modelling layer on Clarabel's PSD cone.
//!
//! Decision variables are scalars, symmetric matrices and full matrices.
//! [`Affine`] is an affine matrix expression `F0 + sum_k x_k F_k` that can be
//! added, transposed, multiplied by constant matrices, Kronecker-multiplied by
//! a constant and assembled into blocks, so a synthesis problem reads like its
//! theorem. Each `F(x) <= -eps I` becomes one `PSDTriangleConeT` (Clarabel's
//! scaled-triangle vectorisation: upper triangle column by column,
//! off-diagonals times sqrt 2).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::DMatrix;
use std::collections::BTreeMap;

/// Debian's single-threaded OpenBLAS shares one buffer pool between
/// threads unless it was built with locking, which we do not rely on:
/// with it, one solve at a time per process. The reference
/// BLAS and LAPACK of the default feature keep no writable static data in
/// any routine the controller links (`fmu-test/test_binary.py` checks it),
/// so their solves run in parallel.
#[cfg(feature = "openblas-static")]
static BLAS_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

thread_local! {
    /// When the design this thread is solving must be done by, if any.
    static DEADLINE: std::cell::Cell<Option<(std::time::Instant, f64)>> =
        const { std::cell::Cell::new(None) };
}

/// Runs `f` (a design's solves) with a time limit of `seconds` over all of
/// the solves it makes on this thread: each solve gets what is left as
/// Clarabel's `time_limit`, and a solve begun with nothing left is refused.
/// An outer limit stays in force where it is the earlier one.
pub fn with_time_limit<T>(seconds: f64, f: impl FnOnce() -> T) -> T {
    let outer = DEADLINE.with(|d| d.get());
    let mine = (
        std::time::Instant::now() + std::time::Duration::from_secs_f64(seconds),
        seconds,
    );
    let chosen = match outer {
        Some(o) if o.0 <= mine.0 => o,
        _ => mine,
    };
    DEADLINE.with(|d| d.set(Some(chosen)));
    struct Restore(Option<(std::time::Instant, f64)>);
    impl Drop for Restore {
        fn drop(&mut self) {
            DEADLINE.with(|d| d.set(self.0));
        }
    }
    let _restore = Restore(outer);
    f()
}

/// Seconds left of this thread's time limit (infinite without one), and
/// the limit.
fn time_left() -> (f64, f64) {
    DEADLINE
        .with(|d| d.get())
        .map_or((f64::INFINITY, f64::INFINITY), |(end, limit)| {
            (
                end.saturating_duration_since(std::time::Instant::now())
                    .as_secs_f64(),
                limit,
            )
        })
}

/// A scalar decision variable.
#[derive(Clone, Copy, Debug)]
pub struct Scalar(usize);

/// A symmetric `n x n` decision matrix: `n(n+1)/2` scalars.
#[derive(Clone, Copy, Debug)]
pub struct Symmetric {
    start: usize,
    n: usize,
}

/// A full `rows x cols` decision matrix.
#[derive(Clone, Copy, Debug)]
pub struct Full {
    start: usize,
    rows: usize,
    cols: usize,
}

/// `constant + sum_k x_k coeff_k`.
#[derive(Clone, Debug)]
pub struct Affine {
    constant: DMatrix<f64>,
    terms: BTreeMap<usize, DMatrix<f64>>,
}

impl Affine {
    pub fn constant(m: DMatrix<f64>) -> Self {
        Self {
            constant: m,
            terms: BTreeMap::new(),
        }
    }

    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self::constant(DMatrix::zeros(rows, cols))
    }

    pub fn identity(n: usize) -> Self {
        Self::constant(DMatrix::identity(n, n))
    }

    pub fn shape(&self) -> (usize, usize) {
        self.constant.shape()
    }

    fn map(&self, f: impl Fn(&DMatrix<f64>) -> DMatrix<f64>) -> Self {
        Self {
            constant: f(&self.constant),
            terms: self.terms.iter().map(|(k, m)| (*k, f(m))).collect(),
        }
    }

    pub fn scale(&self, a: f64) -> Self {
        self.map(|m| m * a)
    }

    pub fn transpose(&self) -> Self {
        self.map(|m| m.transpose())
    }

    /// `a * self`
    pub fn left(&self, a: &DMatrix<f64>) -> Self {
        self.map(|m| a * m)
    }

    /// `self * b`
    pub fn right(&self, b: &DMatrix<f64>) -> Self {
        self.map(|m| m * b)
    }

    /// `a ⊗ self` (Kronecker product with a constant on the left).
    pub fn kron_left(&self, a: &DMatrix<f64>) -> Self {
        self.map(|m| a.kronecker(m))
    }

    /// `self + self^T`
    pub fn sym(&self) -> Self {
        self + &self.transpose()
    }

    /// Block matrix of expressions; every block row shares a height and every
    /// block column a width.
    pub fn blocks(rows: &[Vec<Affine>]) -> Self {
        let heights: Vec<usize> = rows.iter().map(|r| r[0].shape().0).collect();
        let widths: Vec<usize> = rows[0].iter().map(|b| b.shape().1).collect();
        let (h, w) = (heights.iter().sum(), widths.iter().sum());
        let mut out = Affine::zeros(h, w);
        let mut r0 = 0;
        for (i, row) in rows.iter().enumerate() {
            let mut c0 = 0;
            for (j, block) in row.iter().enumerate() {
                assert_eq!(
                    block.shape(),
                    (heights[i], widths[j]),
                    "block ({i}, {j}) has the wrong shape"
                );
                out.add_at(block, r0, c0);
                c0 += widths[j];
            }
            r0 += heights[i];
        }
        out
    }

    fn add_at(&mut self, b: &Affine, r0: usize, c0: usize) {
        let (h, w) = b.shape();
        let (rows, cols) = self.shape();
        let place = |target: &mut DMatrix<f64>, m: &DMatrix<f64>| {
            let mut v = target.view_mut((r0, c0), (h, w));
            v += m;
        };
        place(&mut self.constant, &b.constant);
        for (k, m) in &b.terms {
            let t = self
                .terms
                .entry(*k)
                .or_insert_with(|| DMatrix::zeros(rows, cols));
            place(t, m);
        }
    }

    /// The value at the decision vector `x`.
    pub fn eval(&self, x: &[f64]) -> DMatrix<f64> {
        let mut v = self.constant.clone();
        for (k, m) in &self.terms {
            v += m * x[*k];
        }
        v
    }

    fn is_symmetric(&self) -> bool {
        let tol = |m: &DMatrix<f64>| 1e-12 * m.amax().max(1.0);
        (&self.constant - self.constant.transpose()).amax() <= tol(&self.constant)
            && self
                .terms
                .values()
                .all(|m| (m - m.transpose()).amax() <= tol(m))
    }
}

impl std::ops::Add for &Affine {
    type Output = Affine;
    fn add(self, o: &Affine) -> Affine {
        assert_eq!(
            self.shape(),
            o.shape(),
            "adding expressions of different shapes"
        );
        let mut out = self.clone();
        out.add_at(o, 0, 0);
        out
    }
}

impl std::ops::Sub for &Affine {
    type Output = Affine;
    fn sub(self, o: &Affine) -> Affine {
        self + &o.scale(-1.0)
    }
}

/// Upper-triangle, column-major vectorisation with off-diagonals times
/// sqrt 2 (Clarabel's `PSDTriangleConeT`).
pub fn svec(m: &DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut out = Vec::with_capacity(n * (n + 1) / 2);
    for c in 0..n {
        for r in 0..=c {
            out.push(if r == c {
                m[(r, c)]
            } else {
                std::f64::consts::SQRT_2 * 0.5 * (m[(r, c)] + m[(c, r)])
            });
        }
    }
    out
}

/// An LMI problem: minimize `c^T x` subject to `G_i(x) >= 0` (PSD).
#[derive(Default)]
pub struct Problem {
    n: usize,
    objective: BTreeMap<usize, f64>,
    /// Each constraint `G(x) >= 0` with a name for error messages.
    psd: Vec<(String, Affine)>,
}

/// What Clarabel returned.
#[derive(Debug, Clone)]
pub struct Solution {
    pub x: Vec<f64>,
    pub objective: f64,
    pub status: String,
    pub iterations: u32,
    pub solve_time: f64,
}

impl Solution {
    pub fn scalar(&self, s: Scalar) -> f64 {
        self.x[s.0]
    }
    pub fn value(&self, e: &Affine) -> DMatrix<f64> {
        e.eval(&self.x)
    }
}

impl Problem {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn scalar(&mut self) -> Scalar {
        self.n += 1;
        Scalar(self.n - 1)
    }

    pub fn symmetric(&mut self, n: usize) -> Symmetric {
        let v = Symmetric { start: self.n, n };
        self.n += n * (n + 1) / 2;
        v
    }

    pub fn full(&mut self, rows: usize, cols: usize) -> Full {
        let v = Full {
            start: self.n,
            rows,
            cols,
        };
        self.n += rows * cols;
        v
    }

    pub fn num_variables(&self) -> usize {
        self.n
    }

    /// Adds `weight * s` to the objective.
    pub fn minimize(&mut self, s: Scalar, weight: f64) {
        *self.objective.entry(s.0).or_insert(0.0) += weight;
    }

    /// `expr <= -margin I`.
    pub fn less_than(&mut self, name: &str, expr: &Affine, margin: f64) {
        let n = expr.shape().0;
        self.psd.push((
            name.into(),
            &expr.scale(-1.0) - &Affine::identity(n).scale(margin),
        ));
    }

    /// `expr >= margin I`.
    pub fn greater_than(&mut self, name: &str, expr: &Affine, margin: f64) {
        let n = expr.shape().0;
        self.psd
            .push((name.into(), expr - &Affine::identity(n).scale(margin)));
    }

    /// Solves with Clarabel; an infeasible or failed solve is an error that
    /// names the constraints.
    pub fn solve(&self) -> Result<Solution, String> {
        let (mut rows, mut cols, mut vals, mut b, mut cones) =
            (vec![], vec![], vec![], vec![], vec![]);
        for (name, g) in &self.psd {
            let (n, m) = g.shape();
            assert_eq!(n, m, "constraint {name} is not square");
            assert!(g.is_symmetric(), "constraint {name} is not symmetric");
            let offset = b.len();
            b.extend(svec(&g.constant));
            for (k, coeff) in &g.terms {
                for (i, v) in svec(coeff).into_iter().enumerate() {
                    if v != 0.0 {
                        rows.push(offset + i);
                        cols.push(*k);
                        vals.push(-v);
                    }
                }
            }
            cones.push(if n == 1 {
                SupportedConeT::NonnegativeConeT(1)
            } else {
                SupportedConeT::PSDTriangleConeT(n)
            });
        }
        let a = CscMatrix::new_from_triplets(b.len(), self.n, rows, cols, vals);
        let p = CscMatrix::zeros((self.n, self.n));
        let mut q = vec![0.0; self.n];
        for (k, w) in &self.objective {
            q[*k] = *w;
        }
        let (left, limit) = time_left();
        let out_of_time = || format!("the design's time limit of {limit} s ran out");
        if left <= 0.0 {
            return Err(out_of_time());
        }
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .time_limit(left)
            .max_iter(200)
            .tol_gap_abs(1e-10)
            .tol_gap_rel(1e-10)
            .tol_feas(1e-10)
            .build()
            .map_err(|e| format!("solver settings: {e:?}"))?;
        #[cfg(feature = "openblas-static")]
        let _guard = BLAS_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
            .map_err(|e| format!("solver setup: {e:?}"))?;
        solver.solve();
        let s = &solver.solution;
        let names: Vec<&str> = self.psd.iter().map(|c| c.0.as_str()).collect();
        match s.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(Solution {
                x: s.x.clone(),
                objective: s.obj_val,
                status: format!("{:?}", s.status),
                iterations: s.iterations,
                solve_time: s.solve_time,
            }),
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Err(format!(
                "the LMIs {} have no common solution (Clarabel: {:?})",
                names.join(", "),
                s.status
            )),
            SolverStatus::MaxTime => Err(out_of_time()),
            other => Err(format!(
                "Clarabel did not solve the LMIs {} ({other:?})",
                names.join(", ")
            )),
        }
    }
}

impl Scalar {
    /// The scalar as a `rows x rows` multiple of the identity.
    pub fn times_identity(&self, rows: usize) -> Affine {
        let mut terms = BTreeMap::new();
        terms.insert(self.0, DMatrix::identity(rows, rows));
        Affine {
            constant: DMatrix::zeros(rows, rows),
            terms,
        }
    }
}

impl Symmetric {
    pub fn expr(&self) -> Affine {
        let n = self.n;
        let mut terms = BTreeMap::new();
        let mut k = self.start;
        for c in 0..n {
            for r in 0..=c {
                let mut m = DMatrix::zeros(n, n);
                m[(r, c)] = 1.0;
                m[(c, r)] = 1.0;
                terms.insert(k, m);
                k += 1;
            }
        }
        Affine {
            constant: DMatrix::zeros(n, n),
            terms,
        }
    }
}

impl Full {
    pub fn expr(&self) -> Affine {
        let mut terms = BTreeMap::new();
        for c in 0..self.cols {
            for r in 0..self.rows {
                let mut m = DMatrix::zeros(self.rows, self.cols);
                m[(r, c)] = 1.0;
                terms.insert(self.start + c * self.rows + r, m);
            }
        }
        Affine {
            constant: DMatrix::zeros(self.rows, self.cols),
            terms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svec_matches_clarabel_convention() {
        let m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 3.0]);
        let v = svec(&m);
        assert_eq!(v.len(), 3);
        assert!(
            (v[0] - 1.0).abs() < 1e-15
                && (v[1] - 2.0 * 2f64.sqrt()).abs() < 1e-15
                && (v[2] - 3.0).abs() < 1e-15
        );
    }

    #[test]
    fn smallest_eigenvalue_is_found() {
        // max t s.t. A - t I >= 0  =>  t = lambda_min(A).
        let a = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0]);
        let mut p = Problem::new();
        let t = p.scalar();
        p.greater_than(
            "A - t I",
            &(&Affine::constant(a.clone()) - &t.times_identity(3)),
            0.0,
        );
        p.minimize(t, -1.0);
        let s = p.solve().unwrap();
        let lmin = a.symmetric_eigenvalues().min();
        assert!(
            (s.scalar(t) - lmin).abs() < 1e-7,
            "{} vs {lmin}",
            s.scalar(t)
        );
    }

    #[test]
    fn lyapunov_lmi_gives_a_valid_certificate() {
        // A^T P + P A < 0, P > I for a stable A; check P by its eigenvalues.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -2.0, -3.0]);
        let mut p = Problem::new();
        let pv = p.symmetric(2);
        let pe = pv.expr();
        let t = p.scalar();
        p.greater_than("P > I", &(&pe - &Affine::identity(2)), 0.0);
        p.less_than("A^T P + P A < 0", &pe.right(&a).sym(), 1e-3);
        p.greater_than("t I > P", &(&t.times_identity(2) - &pe), 0.0);
        p.minimize(t, 1.0);
        let s = p.solve().unwrap();
        let pm = s.value(&pe);
        let lyap = a.transpose() * &pm + &pm * &a;
        assert!(lyap.symmetric_eigenvalues().max() < 0.0);
        assert!(pm.symmetric_eigenvalues().min() > 1.0 - 1e-7);
    }

    #[test]
    fn h_infinity_norm_of_a_first_order_system() {
        // G(s) = 1/(s + 2): ||G||_inf = 1/2. Bounded real lemma:
        // [[-4p + 1, p], [p, -gamma]] <= 0 at the optimum gamma = 1/4.
        let mut p = Problem::new();
        let pp = p.scalar();
        let g = p.scalar();
        let (a, b, c) = (-2.0, 1.0, 1.0);
        let e = |x: f64| Affine::constant(DMatrix::from_element(1, 1, x));
        let pe = pp.times_identity(1);
        let lmi = Affine::blocks(&[
            vec![&pe.scale(2.0 * a) + &e(c * c), pe.scale(b)],
            vec![pe.scale(b), g.times_identity(1).scale(-1.0)],
        ]);
        p.greater_than("P > 0", &pe, 0.0);
        p.less_than("bounded real", &lmi, 0.0);
        p.minimize(g, 1.0);
        let s = p.solve().unwrap();
        assert!(
            (s.scalar(g).sqrt() - 0.5).abs() < 1e-5,
            "mu = {}",
            s.scalar(g).sqrt()
        );
    }

    #[test]
    fn infeasible_problem_names_its_constraints() {
        let mut p = Problem::new();
        let t = p.scalar();
        p.greater_than("t >= 1", &t.times_identity(1), 1.0);
        p.less_than("t <= 0", &t.times_identity(1), 0.0);
        let err = p.solve().unwrap_err();
        assert!(
            err.contains("t >= 1") && err.contains("no common solution"),
            "{err}"
        );
    }

    #[test]
    fn kronecker_and_blocks_have_the_right_shapes() {
        let mut p = Problem::new();
        let q = p.symmetric(3).expr();
        let l = DMatrix::from_row_slice(2, 2, &[-1.0, 2.0, 2.0, -1.0]);
        assert_eq!(q.kron_left(&l).shape(), (6, 6));
        let x = Full {
            start: 0,
            rows: 2,
            cols: 3,
        };
        assert_eq!(x.expr().transpose().shape(), (3, 2));
    }
}
