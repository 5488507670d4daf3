//! Translational controller (section 4.1): the plant augmented with
//! resonant and integral states (4.4)-(4.8), state feedback from the LMI
//! problem of Theorem 4.1 (D-stability and H-infinity, eqs. 4.12-4.16).
//!
//! The augmented model is a direct sum of three identical 7-state axes
//! (x, y, z) when the design model has no cross terms, so the 21-state
//! problem splits into one 7-state problem per axis with the same optimum.

use super::region::Region;
use crate::lmi::{Affine, Problem};
use nalgebra::{Complex, DMatrix, DVector};

/// One axis of (4.7): states `[p, v, (x_r1, x_r2) per harmonic, x_I]`.
#[derive(Clone, Debug)]
pub struct AxisModel {
    pub a: DMatrix<f64>,
    pub b_u: DMatrix<f64>,
    pub b_phi: DMatrix<f64>,
}

impl AxisModel {
    /// Eigenvalues of `A + B_u K` for the state feedback `u = K x`.
    pub fn closed_loop_poles(&self, k: &DVector<f64>) -> Vec<Complex<f64>> {
        (&self.a + &self.b_u * k.transpose())
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect()
    }

    /// The largest real part of [`AxisModel::closed_loop_poles`].
    pub fn slowest_closed_loop_pole(&self, k: &DVector<f64>) -> f64 {
        self.closed_loop_poles(k)
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Design inputs of Theorem 4.1 for one axis.
#[derive(Clone, Debug)]
pub struct AxisSpec {
    /// Nominal moving mass (kg).
    pub mass: f64,
    /// Nominal passive damping on this axis (N s/m); 0 for ideal actuators.
    pub damping: f64,
    /// Resonant frequencies (rad/s): sigma_r and its harmonics (4.6).
    pub harmonics: Vec<f64>,
    pub region: Region,
    /// Strictness margin of the LMIs, relative (see [`synthesize_axis`]).
    pub margin: f64,
}

impl AxisSpec {
    /// Table 3 with the mass of Table 2: ideal actuators, sigma_r = 0.4 pi
    /// and 2 sigma_r, disk r = c = 7, xi = 1.4.
    pub fn dissertation() -> Self {
        let sigma = 0.4 * std::f64::consts::PI;
        Self {
            mass: 1.36,
            damping: 0.0,
            harmonics: vec![sigma, 2.0 * sigma],
            region: Region::TABLE3_TRANSLATION,
            margin: 1e-9,
        }
    }
}

/// The gain of one axis and what it achieves.
#[derive(Clone, Debug)]
pub struct AxisDesign {
    /// `u_F = K x_a` (4.13), row of length `2 + 2 h + 1`.
    pub k: DVector<f64>,
    /// H-infinity bound `mu` from F_ext to z_1 (the square root of the LMI's gamma).
    pub mu: f64,
    pub poles: Vec<Complex<f64>>,
    pub solve_time: f64,
    /// The region the poles were placed in (the LMI's, which may be pulled in).
    pub region: Region,
    /// A scheduled design's gain slope: with the resonators at `s` times
    /// their nominal frequencies the gain is `k + (s - 1) k_schedule`
    /// ([`Self::gain_at`]), and it acts on resonant pairs in the rotation
    /// form ([`rotation_form`]); `None` for a design at fixed frequencies
    /// (resonant pairs as (4.7) has them).
    pub k_schedule: Option<DVector<f64>>,
}

impl AxisDesign {
    /// The gain row with the resonators at `scale` times their nominal
    /// frequencies (`k` itself for a fixed design).
    pub fn gain_at(&self, scale: f64) -> DVector<f64> {
        match &self.k_schedule {
            Some(slope) => &self.k + slope * (scale - 1.0),
            None => self.k.clone(),
        }
    }
}

/// The resonant pairs of an augmented axis (from row `first`) in the
/// rotation form `(w r, r')`: `x1' = w x2`, `x2' = -w x1 + e`, the
/// similarity `D = diag(w)` on each pair's first state. The pair's matrix
/// is then `w` times a rotation generator, lossless for every `w` with the
/// same quadratic energy, and affine in `w`: the form a design whose
/// frequencies move needs (the companion form's energy `w^2 r^2 + r'^2`
/// moves with `w`).
pub fn rotation_form(axis: &AxisModel, first: usize, harmonics: &[f64]) -> AxisModel {
    let n = axis.a.nrows();
    let mut d = DVector::from_element(n, 1.0);
    for (h, w) in harmonics.iter().enumerate() {
        d[first + 2 * h] = *w;
    }
    let d_inv = d.map(|x| 1.0 / x);
    let scale = |m: &DMatrix<f64>| DMatrix::from_diagonal(&d) * m;
    AxisModel {
        a: scale(&axis.a) * DMatrix::from_diagonal(&d_inv),
        b_u: scale(&axis.b_u),
        b_phi: scale(&axis.b_phi),
    }
}

/// (4.5)-(4.7) for one axis: `v' = (u + F - damping v) / m`, each resonant
/// pair `x_r' = A_r x_r - B_r p` (error `e = r - p` with zero reference),
/// `x_I' = -p`.
pub fn axis_model(spec: &AxisSpec) -> AxisModel {
    augmented_axis(1.0, 0.0, spec.damping, spec.mass, &spec.harmonics)
}

/// A second-order axis `y' = kin v`, `v' = (u + w - stiffness y - damping v)
/// / inertia`, augmented with one resonant pair per harmonic and an
/// integrator, all driven by the error `-y` (4.7, 4.77).
pub fn augmented_axis(
    kin: f64,
    stiffness: f64,
    damping: f64,
    inertia: f64,
    harmonics: &[f64],
) -> AxisModel {
    let nh = harmonics.len();
    let n = 3 + 2 * nh;
    let mut a = DMatrix::zeros(n, n);
    a[(0, 1)] = kin;
    a[(1, 0)] = -stiffness / inertia;
    a[(1, 1)] = -damping / inertia;
    augment(&mut a, 2, harmonics);
    let mut b = DMatrix::zeros(n, 1);
    b[(1, 0)] = 1.0 / inertia;
    AxisModel {
        a,
        b_u: b.clone(),
        b_phi: b,
    }
}

/// Theorem 4.1 on one axis: find `Q = Q^T > 0`, `Y`, `gamma = mu^2`
/// minimizing gamma subject to (4.12), with the block-diagonal region LMI
/// (4.14) passed as its two blocks; `K = Y Q^-1`.
///
/// Scaling (docs/dissertation.md, note 10): Q's eigenvalues span several decades at the
/// optimum, so an absolute margin `eps I` biases K. The problem is solved in
/// coordinates `x = T x~` with `T = diag(t_i)` that balance the states, and
/// the strict inequalities use `eps I` in those coordinates.
pub fn synthesize_axis(spec: &AxisSpec) -> Result<AxisDesign, String> {
    if spec.mass.is_nan() || spec.mass <= 0.0 {
        return Err(format!("nominal mass must be positive, got {}", spec.mass));
    }
    let model = axis_model(spec);
    let t = balancing(model.a.nrows(), 2, &spec.harmonics, spec.region.centre);
    synthesize(&model, &t, &spec.region, spec.margin, Objective::HInfinity)
}

/// What the LMI problem optimizes besides the region constraints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// Theorem 4.1: minimize gamma = mu^2 of the bounded-real LMI (4.12).
    HInfinity,
    /// Theorem 4.3 is a feasibility problem; this picks the point with the
    /// smallest gain bound: `Q >= I`, `[[t I, Y], [Y^T, I]] >= 0`, minimize t
    /// (then `|K| = |Y Q^-1| <= |Y| <= sqrt t`).
    GainBound,
}

/// The D-stability LMI (4.14)-(4.17) with `objective`, for `x' = A x + B_u u
/// + B_phi w`, `z = x`; `K = Y Q^-1`. `t` is a diagonal state scaling: the
/// problem is solved in `x~ = T^-1 x` (docs/dissertation.md, note 10) and K mapped back.
pub fn synthesize(
    model: &AxisModel,
    t: &DMatrix<f64>,
    region: &Region,
    margin: f64,
    objective: Objective,
) -> Result<AxisDesign, String> {
    synthesize_robust(std::slice::from_ref(model), t, region, margin, objective)
}

/// As [`synthesize`] for several vertex models with one `Q` and `Y`
/// (quadratic D-stability, and one H-infinity bound over all vertices): the
/// gain then places the poles of every model of the polytope in the region.
/// Poles are reported for the first model.
pub fn synthesize_robust(
    models: &[AxisModel],
    t: &DMatrix<f64>,
    region: &Region,
    margin: f64,
    objective: Objective,
) -> Result<AxisDesign, String> {
    region.validate("region")?;
    if objective == Objective::HInfinity {
        return solve_region_lmis(models, t, region, margin, objective);
    }
    // The gain-bound objective normalizes `Q >= I` in the scaled state, so
    // its conditioning depends on the scale: with more than two resonators
    // Clarabel stops with a numerical error at unit scale and solves at a
    // smaller one. Unit scale first (Table 3's designs), then smaller ones;
    // the answer is a point of the same feasible set whichever scale found it.
    let mut failures = Vec::new();
    for scale in GAIN_BOUND_SCALES {
        match solve_region_lmis(models, &(t * scale), region, margin, objective) {
            Ok(d) => return Ok(d),
            Err(e) => failures.push(format!("state scale {scale}: {e}")),
        }
    }
    Err(failures.join("; "))
}

/// State scales the gain-bound problem is tried at, in order.
const GAIN_BOUND_SCALES: [f64; 4] = [1.0, 0.1, 0.01, 0.001];

/// One solve of [`synthesize_robust`]'s LMIs at the scaling `t`.
fn solve_region_lmis(
    models: &[AxisModel],
    t: &DMatrix<f64>,
    region: &Region,
    margin: f64,
    objective: Objective,
) -> Result<AxisDesign, String> {
    let n = models[0].a.nrows();
    let m_in = models[0].b_u.ncols();
    let t_inv = DMatrix::from_diagonal(&t.diagonal().map(|x| 1.0 / x));
    let mut p = Problem::new();
    let q = p.symmetric(n).expr();
    let y = p.full(m_in, n).expr();
    let bound = p.scalar();
    let (lc, mc) = region.disk();
    let (lp, mp) = region.half_plane();
    for (v, model) in models.iter().enumerate() {
        // In x~ = T^-1 x: A~ = T^-1 A T, B~ = T^-1 B, z = C x = (C T) x~.
        let a = &t_inv * &model.a * t;
        let b_u = &t_inv * &model.b_u;
        let b_phi = &t_inv * &model.b_phi;
        let g = &q.left(&a) + &y.left(&b_u); // Gamma(Q, Y) = A Q + B Y
        let lmi_region = |l: &DMatrix<f64>, m: &DMatrix<f64>| {
            &(&q.kron_left(l) + &g.kron_left(m)) + &g.transpose().kron_left(&m.transpose())
        };
        let tag = if models.len() > 1 {
            format!(", vertex {}", v + 1)
        } else {
            String::new()
        };
        p.less_than(
            &format!("D_c disk (4.15){tag}"),
            &lmi_region(&lc, &mc),
            margin,
        );
        p.less_than(
            &format!("D_p half-plane (4.16){tag}"),
            &lmi_region(&lp, &mp),
            margin,
        );
        if objective == Objective::HInfinity {
            let w = b_phi.ncols();
            let hinf = Affine::blocks(&[
                vec![
                    g.sym(),
                    Affine::constant(b_phi.clone()),
                    q.right(&t.transpose()),
                ],
                vec![
                    Affine::constant(b_phi.transpose()),
                    bound.times_identity(w).scale(-1.0),
                    Affine::zeros(w, n),
                ],
                vec![
                    q.left(t),
                    Affine::zeros(n, w),
                    Affine::identity(n).scale(-1.0),
                ],
            ]);
            p.less_than(&format!("H-infinity (4.12){tag}"), &hinf, margin);
        }
    }
    match objective {
        Objective::HInfinity => p.greater_than("Q > 0", &q, margin),
        Objective::GainBound => {
            let gain = Affine::blocks(&[
                vec![bound.times_identity(m_in), y.clone()],
                vec![y.transpose(), Affine::identity(n)],
            ]);
            p.greater_than("Q >= I", &(&q - &Affine::identity(n)), 0.0);
            p.greater_than("gain bound", &gain, 0.0);
        }
    }
    p.minimize(bound, 1.0);
    let sol = p.solve()?;
    let qv = sol.value(&q);
    let q_inv = qv
        .cholesky()
        .ok_or("Q is not positive definite at the solution")?
        .inverse();
    // K~ = Y Q^-1 acts on x~ = T^-1 x: K = K~ T^-1.
    let k_full = sol.value(&y) * q_inv * &t_inv;
    let closed = &models[0].a + &models[0].b_u * &k_full;
    Ok(AxisDesign {
        mu: if objective == Objective::HInfinity {
            sol.scalar(bound).max(0.0).sqrt()
        } else {
            f64::NAN
        },
        poles: closed.complex_eigenvalues().iter().copied().collect(),
        k: k_full.row(0).transpose(),
        solve_time: sol.solve_time,
        region: *region,
        k_schedule: None,
    })
}

/// The internal model (4.7): from row `first`, one resonant pair
/// `r'' = -w^2 r - e` per harmonic, then the integral `x_I' = -e`, all driven
/// by the error `e` = state 0; `a` has `first + 2 n_h + 1` rows.
fn augment(a: &mut DMatrix<f64>, first: usize, harmonics: &[f64]) {
    for (h, w) in harmonics.iter().enumerate() {
        let i = first + 2 * h;
        a[(i, i + 1)] = 1.0;
        a[(i + 1, i)] = -w * w;
        a[(i + 1, 0)] = -1.0;
    }
    let n = a.nrows();
    a[(n - 1, 0)] = -1.0;
}

/// A first-order axis `y' = gain (u + w - stiffness y)` with the same
/// resonant and integral augmentation, states `[y, resonant..., x_I]`: the
/// reduced (singular-perturbation) model of an axis whose velocity mode is
/// fast because of leg friction (`gain = 1/damping`).
pub fn reduced_axis(gain: f64, stiffness: f64, harmonics: &[f64]) -> AxisModel {
    let nh = harmonics.len();
    let n = 2 + 2 * nh;
    let mut a = DMatrix::zeros(n, n);
    a[(0, 0)] = -gain * stiffness;
    augment(&mut a, 1, harmonics);
    let mut b = DMatrix::zeros(n, 1);
    b[(0, 0)] = gain;
    AxisModel {
        a,
        b_u: b.clone(),
        b_phi: b,
    }
}

/// State scaling: unit for position and velocity, and each resonant or
/// integral state scaled by the magnitude it takes for a unit position
/// error at its own frequency (`1/w^2`, `1/w`; integrator `1/c`).
pub fn balancing(n: usize, first_resonant: usize, harmonics: &[f64], centre: f64) -> DMatrix<f64> {
    let mut t = DVector::from_element(n, 1.0);
    for (h, w) in harmonics.iter().enumerate() {
        let i = first_resonant + 2 * h;
        t[i] = 1.0 / w.max(1e-3).powi(2);
        t[i + 1] = 1.0 / w.max(1e-3);
    }
    t[n - 1] = 1.0 / centre;
    DMatrix::from_diagonal(&t)
}

/// The 21-state augmented model (4.7) written whole: the direct sum of the
/// three axes (ordered axis by axis), with three inputs and disturbances,
/// and the matching block-diagonal scaling. Solving Theorem 4.1 on it is the
/// full formulation the per-axis problems split.
pub fn full_translational_model(spec: &AxisSpec) -> (AxisModel, DMatrix<f64>) {
    let axis = axis_model(spec);
    let t_axis = balancing(axis.a.nrows(), 2, &spec.harmonics, spec.region.centre);
    let n = axis.a.nrows();
    let mut a = DMatrix::zeros(3 * n, 3 * n);
    let mut b = DMatrix::zeros(3 * n, 3);
    let mut t = DMatrix::zeros(3 * n, 3 * n);
    for k in 0..3 {
        a.view_mut((k * n, k * n), (n, n)).copy_from(&axis.a);
        b.view_mut((k * n, k), (n, 1)).copy_from(&axis.b_u);
        t.view_mut((k * n, k * n), (n, n)).copy_from(&t_axis);
    }
    (
        AxisModel {
            a,
            b_u: b.clone(),
            b_phi: b,
        },
        t,
    )
}

/// `sup_w ||(jw I - A)^-1 B||_2` (z = the full state) by a dense logarithmic
/// sweep refined by golden-section search: an independent check of mu.
pub fn hinf_norm(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    let gain = |w: f64| {
        let n = a.nrows();
        let m = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(-a[(i, j)], if i == j { w } else { 0.0 })
        });
        let bc = b.map(|x| Complex::new(x, 0.0));
        m.lu()
            .solve(&bc)
            .map(|x| x.map(|c| c.norm_sqr()).sum().sqrt())
            .unwrap_or(f64::INFINITY)
    };
    let grid: Vec<f64> = (0..=4000)
        .map(|i| 10f64.powf(-4.0 + 8.0 * i as f64 / 4000.0))
        .collect();
    let (mut best, mut at) = (gain(0.0), 0usize);
    for (i, w) in grid.iter().enumerate() {
        let g = gain(*w);
        if g > best {
            best = g;
            at = i;
        }
    }
    let (mut lo, mut hi) = (
        grid[at.saturating_sub(1)],
        grid[(at + 1).min(grid.len() - 1)],
    );
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        let (m1, m2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
        if gain(m1) > gain(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    best.max(gain(0.5 * (lo + hi)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The printed x column of K (5.2): [p, v, A_r (2), A_h (2), integrator].
    const K_PRINTED: [f64; 7] = [-331.3, -34.1, 1765.1, 1150.9, 2381.5, -484.4, 993.5];
    /// The x-axis poles of (5.3).
    const POLES_PRINTED: [(f64, f64); 7] = [
        (-10.5292, 0.0),
        (-4.2031, 0.0),
        (-2.2122, 3.0971),
        (-2.2122, -3.0971),
        (-2.0054, 1.3597),
        (-2.0054, -1.3597),
        (-1.9362, 0.0),
    ];

    #[test]
    fn dissertation_preset_reproduces_printed_gain_and_poles() {
        let d = synthesize_axis(&AxisSpec::dissertation()).unwrap();
        println!(
            "K = {:?}\nmu = {}\npoles = {:?}\nsolve {:.3} ms",
            d.k.as_slice(),
            d.mu,
            d.poles,
            d.solve_time * 1e3
        );
        for (k, printed) in d.k.iter().zip(K_PRINTED) {
            // within one unit of the last printed digit (0.1)
            assert!(
                (k - printed).abs() < 0.1,
                "K {:?} vs {K_PRINTED:?}",
                d.k.as_slice()
            );
        }
        let mut poles = d.poles.clone();
        for (re, im) in POLES_PRINTED {
            let (i, dist) = poles
                .iter()
                .enumerate()
                .map(|(i, p)| (i, (p - Complex::new(re, im)).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            assert!(dist < 1e-3, "pole {re}+{im}i not reproduced: {:?}", d.poles);
            poles.remove(i);
        }
    }

    #[test]
    fn optimum_does_not_move_when_the_margin_shrinks() {
        let solve = |m: f64| {
            synthesize_axis(&AxisSpec {
                margin: m,
                ..AxisSpec::dissertation()
            })
            .unwrap()
        };
        let (a, b) = (solve(1e-9), solve(1e-11));
        let rel = (&a.k - &b.k).norm() / b.k.norm();
        println!(
            "K(1e-9) vs K(1e-11): relative change {rel:.2e}; mu {} vs {}",
            a.mu, b.mu
        );
        assert!(rel < 1e-4 && (a.mu - b.mu).abs() < 1e-6);
    }

    #[test]
    fn poles_lie_in_the_region_and_mu_bounds_the_true_norm() {
        for spec in [
            AxisSpec::dissertation(),
            AxisSpec {
                damping: 50.0 * 2.4,
                ..AxisSpec::dissertation()
            },
        ] {
            let d = synthesize_axis(&spec).unwrap();
            for p in &d.poles {
                assert!(
                    spec.region.contains(*p),
                    "pole {p} outside {:?}",
                    spec.region
                );
            }
            let m = axis_model(&spec);
            let closed = &m.a + &m.b_u * d.k.transpose();
            let norm = hinf_norm(&closed, &m.b_phi);
            println!(
                "damping {}: mu {:.6}, frequency-sweep H-inf norm {:.6}",
                spec.damping, d.mu, norm
            );
            assert!(
                norm <= d.mu * (1.0 + 1e-6),
                "||T||inf {norm} exceeds mu {}",
                d.mu
            );
        }
    }

    #[test]
    fn an_empty_region_is_infeasible_and_says_which_constraint() {
        let spec = AxisSpec {
            region: Region {
                radius: 0.5,
                centre: 1.0,
                xi: 0.9,
            },
            ..AxisSpec::dissertation()
        };
        let err = synthesize_axis(&spec).unwrap_err();
        assert!(
            err.contains("D_c disk") || err.contains("no common solution"),
            "{err}"
        );
    }

    #[test]
    fn full_formulation_gives_the_same_mu_as_the_split_one() {
        // One harmonic keeps the whole problem (15 states) quick enough for a
        // unit test; `cargo bench --bench synthesis` times the 21-state one.
        let spec = AxisSpec {
            harmonics: vec![0.4 * std::f64::consts::PI],
            ..AxisSpec::dissertation()
        };
        let axis = synthesize_axis(&spec).unwrap();
        let (model, t) = full_translational_model(&spec);
        let full = synthesize(&model, &t, &spec.region, spec.margin, Objective::HInfinity).unwrap();
        println!(
            "mu split {:.8}, full {:.8}; Clarabel {:.1} ms per axis vs {:.1} ms whole",
            axis.mu,
            full.mu,
            axis.solve_time * 1e3,
            full.solve_time * 1e3
        );
        assert!((axis.mu - full.mu).abs() < 1e-4 * axis.mu);
        for p in &full.poles {
            assert!(spec.region.contains(*p));
        }
    }
}
