//! The designed loop as a master runs it: sampled at the communication
//! step `h`, the leg forces held over each step (ZOH), under ordered
//! (Gauss-Seidel) and Jacobi exchange. The LMIs place the continuous-time
//! poles; this checks that the sampled loop is stable at `h` with both
//! exchanges, per axis, on the design's own linear model, at the design
//! point and, for the robust design, at every corner of its envelope
//! ([`plant_points`]: the friction low, nominal and high, no payload and
//! the heaviest, no lag and the longest):
//!
//! - translation `k`: `y = e_p`, `m v' = F - d_k v` (the passive damping of
//!   the legs at the plant's friction, the payload's mass in `m`), `F` the
//!   held command or, with an actuator lag, `F' = (u - F) / lag`;
//! - rotation `k`: `y = eps` (vector part of the error quaternion, `eps' =
//!   w / 2` near the reference), `I_k w' = tau - d_(3+k) w` (the payload's
//!   inertia about the axis in `I_k`, the torque lagged as the force), with the L2 law
//!   linearized at `eta = 1`: `tau = -(2/rho^2) (a w + (b1 + b2) eps) + u`;
//! - the controller's resonant pairs advanced exactly with the error held,
//!   the integral by `h e` (as [`super::controller::Controller::advance`]);
//! - ordered exchange: the command at `t_k` uses the measurement of `t_k`;
//!   Jacobi exchange: the command applied over `[t_k, t_k+1]` was computed
//!   from the measurement of `t_(k-1)` with the state advanced since (one
//!   step of delay through the controller's direct feedthrough).
//!
//! The figure is the spectral radius of each closed-loop transition matrix:
//! below 1 the sampled loop is asymptotically stable.

use super::params::{passive_damping, ControllerParams, Design};
use super::synthesis::Gains;
use nalgebra::{DMatrix, DVector, Vector2};
use stewart_core::physics::kinematics::Pose;

/// Largest spectral radius of the sampled loops at `h`, with ordered and
/// with Jacobi exchange.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledRadius {
    pub ordered: f64,
    pub jacobi: f64,
}

/// Largest radius accepted as stable: a margin against rounding.
pub const STABLE_RADIUS: f64 = 1.0 - 1e-9;

/// One point the sampled loop is checked at: a plant, and where scheduled
/// resonators are on their schedule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantPoint {
    /// Leg friction (N s/m).
    pub friction: f64,
    /// Payload mass on top of the nominal mass (kg).
    pub added_mass: f64,
    /// Inertia the payload adds about the body axes x, y, z (kg m^2).
    pub added_inertia: [f64; 3],
    /// Actuator force lag (s).
    pub lag: f64,
    /// The resonators' frequencies as a share of their nominal ones (1 for
    /// fixed resonators).
    pub resonator_scale: f64,
}

impl std::fmt::Display for PlantPoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "leg friction {} N s/m, payload {} kg, actuator lag {} s",
            self.friction, self.added_mass, self.lag
        )?;
        if self.resonator_scale != 1.0 {
            write!(f, ", resonators at {} times sigma_r", self.resonator_scale)?;
        }
        Ok(())
    }
}

/// Frozen shares of the nominal resonant frequencies the sampled loop of a
/// scheduled design is checked at, evenly spaced in `log s` over `[1 /
/// range, range]` (1 among them).
pub const SCHEDULE_POINTS: usize = 7;

/// [`SCHEDULE_POINTS`] shares over `[1 / range, range]`, or 1 alone.
pub fn schedule_grid(range: f64) -> Vec<f64> {
    if range <= 1.0 {
        return vec![1.0];
    }
    let half = (SCHEDULE_POINTS / 2) as f64;
    (0..SCHEDULE_POINTS)
        .map(|i| range.powf((i as f64 - half) / half))
        .collect()
}

/// The plants a design is certified on: its design point, and for the
/// robust design every corner of its envelope (friction low, nominal and
/// high, payload none and heaviest, lag none and longest), each with
/// scheduled resonators frozen at every share of [`schedule_grid`] (the
/// LMIs certify the range continuously, frequencies that move included; the
/// sampled loop is checked at frozen frequencies).
pub fn plant_points(params: &ControllerParams) -> Vec<PlantPoint> {
    let nominal = PlantPoint {
        friction: params.design_friction,
        added_mass: 0.0,
        added_inertia: [0.0; 3],
        lag: 0.0,
        resonator_scale: 1.0,
    };
    if params.design != Design::Robust || params.design_friction <= 0.0 {
        return vec![nominal];
    }
    let e = &params.envelope;
    let f = params.design_friction;
    let mut out = Vec::with_capacity(12);
    for friction in [f, f * e.friction.0, f * e.friction.1] {
        for (added_mass, added_inertia) in [(0.0, [0.0; 3]), (e.payload_mass, e.added_inertia())] {
            for lag in [0.0, e.lag] {
                for resonator_scale in schedule_grid(params.resonator_range) {
                    out.push(PlantPoint {
                        friction,
                        added_mass,
                        added_inertia,
                        lag,
                        resonator_scale,
                    });
                }
            }
        }
    }
    out.dedup();
    out
}

/// One axis's sampled model: the plant `[y, v]` (and the actuator force, with
/// a lag) over a step of `h` under a held command, and the linear state
/// feedback the controller applies.
struct SampledAxis {
    /// `x+ = phi x + gamma u`; the measured `[y, v]` come first.
    phi: DMatrix<f64>,
    gamma: DMatrix<f64>,
    /// Feedback on the measured `[y, v]` besides `K` (the L2 law).
    inner: Vector2<f64>,
    /// The gain row `K` and the resonant frequencies it acts with.
    k: DVector<f64>,
    harmonics: Vec<f64>,
    /// The pairs in the rotation form (a scheduled design).
    rotation: bool,
    /// The disturbance observer on this axis, if any.
    observer: Option<AxisObserver>,
}

/// One axis of the sampled disturbance observer ([`super::observer`]):
/// `d_hat = z + c v`, `z+ = z - g (u_fb - D v)`.
#[derive(Clone, Copy, Debug)]
struct AxisObserver {
    /// `c = g / b`, the estimate's velocity gain at the step.
    velocity_gain: f64,
    /// `g = 1 - exp(-L h)`.
    gain: f64,
    /// The nominal passive damping `D`.
    damping: f64,
}

/// `exp([[A, B], [0, 0]] h)`: the ZOH discretization.
fn zoh(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = a.nrows();
    let mut m = DMatrix::zeros(n + 1, n + 1);
    m.view_mut((0, 0), (n, n)).copy_from(&(a * h));
    m.view_mut((0, n), (n, 1)).copy_from(&(b * h));
    let e = m.exp();
    (
        e.view((0, 0), (n, n)).clone_owned(),
        e.view((0, n), (n, 1)).clone_owned(),
    )
}

/// The axis `y' = rate v`, `inertia v' = F - damping v`, with `F` the
/// command or, with a lag, `F' = (u - F) / lag`, sampled at `h`.
fn sampled_plant(
    rate: f64,
    inertia: f64,
    damping: f64,
    lag: f64,
    h: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = if lag > 0.0 { 3 } else { 2 };
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, 1);
    a[(0, 1)] = rate;
    a[(1, 1)] = -damping / inertia;
    if lag > 0.0 {
        a[(1, 2)] = 1.0 / inertia;
        a[(2, 2)] = -1.0 / lag;
        b[(2, 0)] = 1.0 / lag;
    } else {
        b[(1, 0)] = 1.0 / inertia;
    }
    zoh(&a, &b, h)
}

/// The controller's resonant pairs and integral over `h` with the error
/// held: `x_c+ = A_c x_c + B_c e`, the pairs in the rotation form `(w r,
/// r')` when `rotation` (a scheduled design's).
fn controller_step(harmonics: &[f64], h: f64, rotation: bool) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = 2 * harmonics.len() + 1;
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, 1);
    for (i, w) in harmonics.iter().enumerate() {
        let (s, c) = (w * h).sin_cos();
        let j = 2 * i;
        a[(j, j)] = c;
        a[(j, j + 1)] = s / w;
        a[(j + 1, j)] = -w * s;
        a[(j + 1, j + 1)] = c;
        b[(j, 0)] = (1.0 - c) / (w * w);
        b[(j + 1, 0)] = s / w;
        if rotation {
            // The similarity diag(w, 1) on the pair.
            a[(j, j + 1)] *= w;
            a[(j + 1, j)] /= w;
            b[(j, 0)] *= w;
        }
    }
    a[(n - 1, n - 1)] = 1.0;
    b[(n - 1, 0)] = h;
    (a, b)
}

impl SampledAxis {
    /// The closed-loop transition matrix with ordered exchange (state
    /// `[plant, x_c, z]`) or Jacobi exchange (state `[plant, x_c, z, y_prev,
    /// v_prev]`), `z` the observer's state when there is one.
    fn closed_loop(&self, h: f64, jacobi: bool) -> DMatrix<f64> {
        let (ac, bc) = controller_step(&self.harmonics, h, self.rotation);
        let nc = ac.nrows();
        let np = self.phi.nrows();
        let k = &self.k;
        let ky = k[0] + self.inner[0];
        let kv = k[1] + self.inner[1];
        let no = usize::from(self.observer.is_some());
        let n = np + nc + no + if jacobi { 2 } else { 0 };
        let mut t = DMatrix::zeros(n, n);
        // Which [y, v] the command sees: now (ordered) or one step back.
        let seen = if jacobi { np + nc + no } else { 0 };
        for r in 0..np {
            for c in 0..np {
                t[(r, c)] += self.phi[(r, c)];
            }
            let g = self.gamma[(r, 0)];
            t[(r, seen)] += g * ky;
            t[(r, seen + 1)] += g * kv;
            for j in 0..nc {
                t[(r, np + j)] += g * k[2 + j];
            }
            // The estimate subtracted: u -= z + c v_seen.
            if let Some(o) = &self.observer {
                t[(r, np + nc)] -= g;
                t[(r, seen + 1)] -= g * o.velocity_gain;
            }
        }
        for r in 0..nc {
            for c in 0..nc {
                t[(np + r, np + c)] = ac[(r, c)];
            }
            // The error e = -y of the measurement at t_k, in both exchanges.
            t[(np + r, 0)] = -bc[(r, 0)];
        }
        if let Some(o) = &self.observer {
            // z+ = z - g (u_fb - D v), u_fb from the measurement at t_k and
            // the controller's state before the step, in both exchanges.
            let zi = np + nc;
            t[(zi, zi)] = 1.0;
            t[(zi, 0)] -= o.gain * ky;
            t[(zi, 1)] -= o.gain * (kv - o.damping);
            for j in 0..nc {
                t[(zi, np + j)] -= o.gain * k[2 + j];
            }
        }
        if jacobi {
            t[(n - 2, 0)] = 1.0;
            t[(n - 1, 1)] = 1.0;
        }
        t
    }
}

/// Iterations the Schur decomposition may take: nalgebra's own loop has no
/// bound, and a transition matrix of a step far beyond the loop's time
/// scales (10 s of stiff leg dampers) kept it going for good.
const SCHUR_MAX_ITERATIONS: usize = 10_000;

/// The spectral radius, or NaN (not certified) when the matrix is not
/// finite or its eigenvalues do not converge.
fn radius(m: &DMatrix<f64>) -> f64 {
    if !m.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    match m.clone().try_schur(f64::EPSILON, SCHUR_MAX_ITERATIONS) {
        Some(schur) => schur
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max),
        None => f64::NAN,
    }
}

/// The six sampled axes of a design on the plant `at`.
fn axes(params: &ControllerParams, gains: &Gains, h: f64, at: &PlantPoint) -> Vec<SampledAxis> {
    let home = Pose {
        p: params.p_ref,
        q: params.q_ref,
    };
    let d = passive_damping(&params.geometry, &home, at.friction);
    let l = &params.l2;
    let r2 = l.rho * l.rho;
    let observer = params.observer_model();
    let observer_on = |k: usize| {
        observer.map(|o| AxisObserver {
            velocity_gain: o.velocity_gain(h)[k],
            gain: o.gain(h),
            damping: o.damping[k],
        })
    };
    let s = at.resonator_scale;
    let rotation = params.scheduled_resonators();
    let harmonics: Vec<f64> = params.harmonics.iter().map(|w| w * s).collect();
    let mut out = Vec::with_capacity(6);
    for k in 0..3 {
        let (phi, gamma) = sampled_plant(1.0, params.mass + at.added_mass, d[k], at.lag, h);
        out.push(SampledAxis {
            phi,
            gamma,
            inner: Vector2::zeros(),
            k: gains.translation[k].gain_at(s),
            harmonics: harmonics.clone(),
            rotation,
            observer: observer_on(k),
        });
    }
    for k in 0..3 {
        let i = params.inertia[k] + at.added_inertia[k];
        let (phi, gamma) = sampled_plant(0.5, i, d[3 + k], at.lag, h);
        out.push(SampledAxis {
            phi,
            gamma,
            inner: Vector2::new(-2.0 * (l.b1 + l.b2) / r2, -2.0 * l.a / r2),
            k: gains.rotation[k].gain_at(s),
            harmonics: harmonics.clone(),
            rotation,
            observer: observer_on(3 + k),
        });
    }
    out
}

/// The largest spectral radius of the six sampled axes on the plant `at`,
/// for each exchange.
pub fn sampled_radius_at(
    params: &ControllerParams,
    gains: &Gains,
    h: f64,
    at: &PlantPoint,
) -> SampledRadius {
    let all = axes(params, gains, h, at);
    let worst = |jacobi: bool| {
        all.iter()
            .map(|a| radius(&a.closed_loop(h, jacobi)))
            .fold(0.0, f64::max)
    };
    SampledRadius {
        ordered: worst(false),
        jacobi: worst(true),
    }
}

/// The largest spectral radius at `h` over every plant of
/// [`plant_points`], for each exchange.
pub fn sampled_radius(params: &ControllerParams, gains: &Gains, h: f64) -> SampledRadius {
    plant_points(params)
        .iter()
        .map(|at| sampled_radius_at(params, gains, h, at))
        .fold(
            SampledRadius {
                ordered: 0.0,
                jacobi: 0.0,
            },
            |a, b| SampledRadius {
                ordered: a.ordered.max(b.ordered),
                jacobi: a.jacobi.max(b.jacobi),
            },
        )
}

impl SampledRadius {
    /// Both radii below [`STABLE_RADIUS`].
    pub fn stable(&self) -> bool {
        let stable = |x: f64| !x.is_nan() && x <= STABLE_RADIUS;
        stable(self.ordered) && stable(self.jacobi)
    }
}

/// Where the disturbance observer is what makes a loop uncertified: the
/// largest bandwidth that is certified (for the refusal's message).
fn observer_advice(params: &ControllerParams, gains: &Gains, h: f64) -> String {
    if params.observer_model().is_none() {
        return String::new();
    }
    match largest_observer_bandwidth(params, gains, h) {
        // Rounded down, so the figure given is one that holds.
        Some(l) => format!(
            "; the disturbance observer makes it so: with this envelope and step, observer_bandwidth up to {} rad/s is certified",
            (l * 1e3).floor() / 1e3
        ),
        None => String::new(),
    }
}

/// The least share of its gap the disturbance observer must close in a
/// step (`g = 1 - exp(-L h)`) for the certificate to tell its pole `1 - g`
/// from the unit circle: a thousand times the margin of [`STABLE_RADIUS`].
/// A slower observer is refused by name before anything is computed (it
/// would estimate nothing in any run a master makes, and its pole cannot be
/// certified in floating point).
pub const LEAST_OBSERVER_STEP_SHARE: f64 = 1e-6;

/// The least observer bandwidth certifiable at a step of `h` (rad/s).
pub fn least_observer_bandwidth(h: f64) -> f64 {
    -(-LEAST_OBSERVER_STEP_SHARE).ln_1p() / h
}

/// Refuses an observer too slow for the step to be certified.
fn check_observer_speed(params: &ControllerParams, h: f64) -> Result<(), String> {
    let Some(observer) = params.observer_model() else {
        return Ok(());
    };
    let share = observer.gain(h);
    if share >= LEAST_OBSERVER_STEP_SHARE {
        return Ok(());
    }
    Err(format!(
        "observer_bandwidth {:?} rad/s is too slow to be certified at a communication step of {h:?} s: it closes {share:.3e} of its gap per step, and the certificate resolves {LEAST_OBSERVER_STEP_SHARE:e} or more; set observer_bandwidth to 0 (no observer) or to at least {:?} rad/s",
        observer.bandwidth,
        rounded_up(least_observer_bandwidth(h))
    ))
}

/// `x` rounded up to four significant digits (a figure a message offers
/// that still holds).
fn rounded_up(x: f64) -> f64 {
    format!("{:.3e}", x * (1.0 + 1e-3)).parse().unwrap_or(x)
}

/// `x` rounded down to three significant digits.
fn rounded_down(x: f64) -> f64 {
    let r: f64 = format!("{x:.2e}").parse().unwrap_or(x);
    if r <= x {
        r
    } else {
        format!("{:.2e}", x * (1.0 - 5e-3)).parse().unwrap_or(x)
    }
}

/// Whether the design is certified at the step `h` (what [`certify_step`]
/// checks, without its message).
fn certified_at(params: &ControllerParams, gains: &Gains, h: f64) -> bool {
    let (lo, hi) = CERTIFIABLE_STEPS;
    (lo..=hi).contains(&h)
        && check_observer_speed(params, h).is_ok()
        && sampled_radius(params, gains, h).stable()
}

/// The largest step below `h` at which the design is certified: the
/// longest of the steps `h / 2^k` that holds, then bisected (in the
/// logarithm) towards the shortest of them that does not, to 1 %.
/// Stability need not be monotone in the step: the answer is a step that
/// was checked. `None` when no step down to the shortest checkable holds.
pub fn largest_certified_step(params: &ControllerParams, gains: &Gains, h: f64) -> Option<f64> {
    let shortest = CERTIFIABLE_STEPS.0;
    let mut refused = h.min(CERTIFIABLE_STEPS.1 * 2.0);
    let mut holds = refused / 2.0;
    while !certified_at(params, gains, holds) {
        if holds <= shortest {
            return None;
        }
        refused = holds;
        holds = (holds / 2.0).max(shortest);
    }
    for _ in 0..MAX_BISECTIONS {
        if refused / holds < 1.01 {
            break;
        }
        let mid = (holds * refused).sqrt();
        if certified_at(params, gains, mid) {
            holds = mid;
        } else {
            refused = mid;
        }
    }
    Some(holds)
}

/// What a refused step's message adds: the largest step that holds.
fn step_advice(params: &ControllerParams, gains: &Gains, h: f64) -> String {
    match largest_certified_step(params, gains, h) {
        Some(l) => format!(
            "; the largest step this design is certified for is {:?} s (a doStep of up to it is taken; communication_step only chooses the step initialization certifies)",
            rounded_down(l)
        ),
        None => String::new(),
    }
}

/// Most halvings [`largest_observer_bandwidth`] makes: from any bandwidth
/// of the declared range down to 0.1 % of the bracket takes fewer.
const MAX_BISECTIONS: usize = 64;

/// The largest observer bandwidth below the one in `params` at which the
/// sampled loop is certified on every plant of [`plant_points`], by
/// bisection to 0.1 % between [`least_observer_bandwidth`] and it, in at
/// most [`MAX_BISECTIONS`] halvings (stability need not be monotone in the
/// bandwidth: the answer is one that was checked, not a proof that none
/// above it holds); `None` if not even the least bandwidth is certified.
pub fn largest_observer_bandwidth(params: &ControllerParams, gains: &Gains, h: f64) -> Option<f64> {
    let certified = |l: f64| {
        let p = ControllerParams {
            observer_bandwidth: l,
            ..params.clone()
        };
        sampled_radius(&p, gains, h).stable()
    };
    let least = least_observer_bandwidth(h) * (1.0 + 1e-9);
    let (mut lo, mut hi) = (least, params.observer_bandwidth);
    if hi < lo || !certified(lo) {
        return None;
    }
    if certified(hi) {
        return Some(hi);
    }
    for _ in 0..MAX_BISECTIONS {
        if hi - lo <= 1e-3 * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if certified(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The communication steps a design can be certified for (s): the range of
/// the controller's `communication_step`.
pub const CERTIFIABLE_STEPS: (f64, f64) = (1e-6, 10.0);

/// Refuses a communication step at which the sampled loop is not stable
/// under both exchanges, naming the step and the radii.
pub fn certify_step(
    params: &ControllerParams,
    gains: &Gains,
    h: f64,
) -> Result<SampledRadius, String> {
    let (lo, hi) = CERTIFIABLE_STEPS;
    if !(lo..=hi).contains(&h) {
        return Err(format!(
            "the design is not certified for a communication step of {h:?} s: steps from {lo} s to {hi} s can be checked"
        ));
    }
    check_observer_speed(params, h)?;
    let mut worst = SampledRadius {
        ordered: 0.0,
        jacobi: 0.0,
    };
    for at in plant_points(params) {
        let r = sampled_radius_at(params, gains, h, &at);
        if !r.stable() {
            return Err(format!(
                "the design is not certified for a communication step of {h:?} s: sampled at that step on the plant with {at}, the loop's spectral radius is {:.6} with ordered exchange and {:.6} with Jacobi exchange (stable below 1){}{}",
                r.ordered, r.jacobi, observer_advice(params, gains, h), step_advice(params, gains, h)
            ));
        }
        worst.ordered = worst.ordered.max(r.ordered);
        worst.jacobi = worst.jacobi.max(r.jacobi);
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::controller::Controller;
    use crate::control::signals::Measurement;
    use nalgebra::{DVector, Vector3};
    use stewart_core::math::quat_identity;

    /// The real controller (command, then advance) on one axis of a plant
    /// integrated by fine RK4, under either exchange, against the transition
    /// matrix: the same trajectory. `rotation` picks body axis x (a tiny
    /// angle, where the L2 law is linear), else world x.
    fn simulated_against_matrix(
        exact: bool,
        rotation: bool,
        jacobi: bool,
        h: f64,
        corner: Option<usize>,
        observer_bandwidth: f64,
        schedule: Option<f64>,
    ) -> f64 {
        let mut params = ControllerParams {
            observer_bandwidth,
            ..ControllerParams::reference()
        };
        if exact {
            params.design_friction = 0.0;
        }
        if schedule.is_some() {
            params.resonator_range = 2.0;
            params.frequency_estimation.memory = 1e12;
        }
        let gains = crate::control::design_cache::design(&params, None)
            .unwrap()
            .map(|(g, _)| g);
        let mut c = Controller::new(params.clone(), gains).unwrap();
        if let Some(s) = schedule {
            held_at_deck_frequency(&mut c, s * params.harmonics[0]);
        }
        let g = c.gains.clone().unwrap();
        let at = PlantPoint {
            resonator_scale: schedule.unwrap_or(1.0),
            ..plant_points(&params)[corner.unwrap_or(0)]
        };
        let all = axes(&params, &g, h, &at);
        let axis = &all[if rotation { 3 } else { 0 }];
        let t = axis.closed_loop(h, jacobi);
        let home = Pose {
            p: params.p_ref,
            q: params.q_ref,
        };
        let d = passive_damping(&params.geometry, &home, at.friction);
        let (inertia, damping, rate) = if rotation {
            (params.inertia[0] + at.added_inertia[0], d[3], 0.5)
        } else {
            (params.mass + at.added_mass, d[0], 1.0)
        };
        let y0 = if rotation { 1e-7 } else { 1e-6 };
        let measure = |y: f64, v: f64| {
            let mut m = Measurement {
                p: params.p_ref,
                v: Vector3::zeros(),
                q: quat_identity(),
                w: Vector3::zeros(),
                base: Pose {
                    p: Vector3::zeros(),
                    q: quat_identity(),
                },
                base_twist: Default::default(),
                legs: Default::default(),
                age: 0.0,
            };
            if rotation {
                // eps = sin(theta / 2) = y.
                m.q = nalgebra::Vector4::new((1.0 - y * y).sqrt(), y, 0.0, 0.0);
                m.w.x = v;
            } else {
                m.p.x += y;
                m.v.x = v;
            }
            m
        };
        let input = |m: &Measurement, c: &Controller| {
            let cmd = c.command(m).unwrap();
            if rotation {
                cmd.torque.x
            } else {
                cmd.force.x
            }
        };
        let (mut y, mut v) = (y0, 0.0);
        let mut x = Vector3::new(y0, 0.0, 0.0);
        let mut previous = measure(y, v);
        let mut z = DVector::zeros(t.nrows());
        z[0] = y0;
        if jacobi {
            z[t.nrows() - 2] = y0;
        }
        let mut worst = 0.0f64;
        for _ in 0..2000 {
            let now = measure(y, v);
            let u = if jacobi {
                input(&previous, &c)
            } else {
                input(&now, &c)
            };
            c.advance(&now, h);
            previous = now;
            // The plant over the step: fine RK4 of y' = rate v, v' = (F - d v) / I,
            // F' = (u - F) / lag (F = u without a lag).
            let lag = at.lag;
            let f = |x: Vector3<f64>| {
                let force = if lag > 0.0 { x[2] } else { u };
                let df = if lag > 0.0 { (u - x[2]) / lag } else { 0.0 };
                Vector3::new(rate * x[1], (force - damping * x[1]) / inertia, df)
            };
            let n = 200;
            let dt = h / n as f64;
            for _ in 0..n {
                let k1 = f(x);
                let k2 = f(x + k1 * (dt / 2.0));
                let k3 = f(x + k2 * (dt / 2.0));
                let k4 = f(x + k3 * dt);
                x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            }
            let (y_new, v_new) = (x[0], x[1]);
            y = y_new;
            v = v_new;
            z = &t * z;
            worst = worst.max((z[0] - y).abs() / y0);
        }
        worst
    }

    /// A deck frequency estimate of `w` on a still deck that the step's
    /// update leaves as it is (the averages' memory is long and the legs
    /// are at their means).
    fn held_at_deck_frequency(c: &mut Controller, w: f64) {
        let p = &c.params;
        let held = Pose {
            p: p.p_ref,
            q: p.q_ref,
        };
        let deck = Pose {
            p: Vector3::zeros(),
            q: quat_identity(),
        };
        let legs = stewart_core::physics::kinematics::Legs::new(&p.geometry, &held, &deck);
        let mut state = c.state().clone();
        state.frequency = crate::control::frequency::FrequencyEstimate {
            mean: nalgebra::Vector6::from(legs.length),
            m0: 1.0,
            m2: w * w,
            time: 1e9,
        };
        c.set_state(state);
    }

    /// A scheduled design (resonator_range 2) with its resonators held at
    /// a share of sigma_r off 1 (a point of the certificate's grid): the
    /// transition matrices, rotation-form pairs and scheduled gain, are
    /// the controller's loop as well.
    #[test]
    fn the_sampled_model_of_a_scheduled_design_is_the_controllers_loop() {
        let s = schedule_grid(2.0)[5];
        for rotation in [false, true] {
            for jacobi in [false, true] {
                let gap =
                    simulated_against_matrix(false, rotation, jacobi, 2e-3, None, 0.0, Some(s));
                println!("resonators at {s:.4} sigma_r, rotation {rotation}, Jacobi {jacobi}: largest gap {gap:.2e}");
                assert!(gap < 1e-6, "{gap:e}");
            }
        }
    }

    /// On the default envelope (20 ms of lag) at 1 ms, scheduled designs
    /// over ranges 1.5 and 2 are certified at every corner and every share
    /// of their grid; a range of 3 is refused, naming the share where it
    /// fails (the figures are docs/controller.md's).
    #[test]
    fn scheduled_ranges_are_certified_up_to_2_on_the_default_envelope() {
        for (range, certified) in [(1.5, true), (2.0, true), (3.0, false)] {
            let p = ControllerParams {
                resonator_range: range,
                ..ControllerParams::reference()
            };
            let g = p.synthesize().unwrap();
            assert_eq!(plant_points(&p).len(), 12 * SCHEDULE_POINTS);
            match certify_step(&p, &g, 1e-3) {
                Ok(r) => {
                    println!(
                        "range {range}: certified, radii {:.6} / {:.6}",
                        r.ordered, r.jacobi
                    );
                    assert!(certified, "range {range}");
                }
                Err(e) => {
                    println!("range {range}: {e}");
                    assert!(!certified && e.contains("times sigma_r"), "{e}");
                }
            }
        }
    }

    /// The transition matrices are the loop the controller code and a
    /// master make: its trajectory, 2 s of it, to 1e-6 of the initial offset
    /// (the L2 law's nonlinearity at 1e-7 rad and the RK4 plant set the floor).
    #[test]
    fn the_sampled_model_is_the_controllers_loop() {
        for exact in [false, true] {
            for rotation in [false, true] {
                for jacobi in [false, true] {
                    for observer in [0.0, 60.0] {
                        let gap = simulated_against_matrix(
                            exact, rotation, jacobi, 2e-3, None, observer, None,
                        );
                        println!("exact {exact}, rotation {rotation}, Jacobi {jacobi}, observer {observer} rad/s: largest gap {gap:.2e} of the initial offset");
                        assert!(gap < 1e-6, "{gap:e}");
                    }
                }
            }
        }
    }

    /// With a lag and a payload the transition matrices still are the loop:
    /// the robust design at its envelope's hardest corner (lowest friction,
    /// heaviest payload, longest lag).
    #[test]
    fn the_sampled_model_with_a_lag_is_the_controllers_loop() {
        let p = ControllerParams::reference();
        let corner = plant_points(&p)
            .iter()
            .position(|at| at.friction == 10.0 && at.added_mass == 4.0 && at.lag == 0.02)
            .unwrap();
        for rotation in [false, true] {
            for jacobi in [false, true] {
                // An observer certified at that corner (docs/controller.md: 3.5 rad/s
                // at most with 20 ms of lag).
                for observer in [0.0, 3.0] {
                    let gap = simulated_against_matrix(
                        false,
                        rotation,
                        jacobi,
                        1e-3,
                        Some(corner),
                        observer,
                        None,
                    );
                    println!(
                        "corner {corner}, rotation {rotation}, Jacobi {jacobi}, observer {observer} rad/s: largest gap {gap:.2e}"
                    );
                    assert!(gap < 1e-6, "{gap:e}");
                }
            }
        }
    }

    /// The robust design is certified on all twelve plants of its envelope
    /// under both exchanges; the friction-aware design's gains, certified at
    /// their design point only, are unstable on some of them (the check can
    /// fail, and it fails where a Jacobi master was measured to diverge).
    #[test]
    fn the_robust_design_holds_at_every_corner_and_the_friction_aware_one_does_not() {
        let p = ControllerParams::reference();
        let robust = p.synthesize().unwrap();
        let aware = ControllerParams {
            design: Design::FrictionAware,
            ..p.clone()
        }
        .synthesize()
        .unwrap();
        let points = plant_points(&p);
        assert_eq!(points.len(), 12);
        let mut unstable = Vec::new();
        for at in &points {
            let r = sampled_radius_at(&p, &robust, 1e-3, at);
            let f = sampled_radius_at(&p, &aware, 1e-3, at);
            println!(
                "{at}: robust {:.6} / {:.6}, friction-aware {:.6} / {:.6}",
                r.ordered, r.jacobi, f.ordered, f.jacobi
            );
            assert!(
                r.ordered < STABLE_RADIUS && r.jacobi < STABLE_RADIUS,
                "{at}"
            );
            if f.ordered > 1.0 || f.jacobi > 1.0 {
                unstable.push(*at);
            }
        }
        assert!(unstable.iter().any(|at| at.friction == 10.0));
        assert!(unstable.iter().any(|at| at.lag == 0.02));
        let r = certify_step(&p, &robust, 1e-3).unwrap();
        assert!(r.ordered < 1.0 && r.jacobi < 1.0);
    }

    /// Both designs are certified at 1 ms under both exchanges; a step long
    /// enough to make the Jacobi loop unstable is refused by name.
    /// The disturbance observer in the certificate: on the default
    /// envelope (20 ms of lag) a slow one is certified and a fast one is
    /// refused with the largest bandwidth that is; with a faster actuator
    /// in the envelope the certified bandwidth grows. The table of the
    /// largest certified bandwidth against the envelope's lag is docs/controller.md's.
    #[test]
    fn the_observer_is_certified_only_where_the_sampled_loop_holds() {
        let mut p = ControllerParams::reference();
        let g = p.synthesize().unwrap();
        let mut largest = Vec::new();
        for lag in [0.0, 0.002, 0.005, 0.01, 0.02] {
            p.envelope.lag = lag;
            p.observer_bandwidth = 1000.0;
            let l = largest_observer_bandwidth(&p, &g, 1e-3).unwrap();
            p.observer_bandwidth = l;
            let r = sampled_radius(&p, &g, 1e-3);
            println!(
                "envelope lag {lag} s: largest certified observer bandwidth {l:.1} rad/s (radius {:.6} / {:.6})",
                r.ordered, r.jacobi
            );
            assert!(r.stable());
            p.observer_bandwidth = 1.01 * l;
            assert!(!sampled_radius(&p, &g, 1e-3).stable(), "{lag}");
            largest.push(l);
        }
        // A faster actuator leaves room for a faster observer.
        assert!(largest.windows(2).all(|w| w[0] > w[1]), "{largest:?}");
        assert!(largest[0] > 100.0 && largest[4] > 1.0, "{largest:?}");
        // Refused by name, with the bandwidth that would be certified.
        p.envelope.lag = 0.02;
        p.observer_bandwidth = 20.0;
        let e = certify_step(&p, &g, 1e-3).unwrap_err();
        println!("{e}");
        assert!(
            e.contains("observer_bandwidth up to") && e.contains("actuator lag 0.02 s"),
            "{e}"
        );
        // Without the observer the same envelope is certified.
        p.observer_bandwidth = 0.0;
        assert!(certify_step(&p, &g, 1e-3).is_ok());
    }

    /// An observer too slow for the step (its pole within the rounding
    /// margin of the unit circle) is refused by name at once, at any step
    /// of the checkable range; the least bandwidth the message names is
    /// certified, and the search for a certified bandwidth ends in bounded
    /// time from anywhere (it once halved into subnormal numbers for good).
    #[test]
    fn an_observer_too_slow_for_the_step_is_refused_quickly_by_name() {
        let mut p = ControllerParams::reference();
        let g = p.synthesize().unwrap();
        for (l, h) in [
            (1e-6, 1e-3),
            (1e-300, 1e-3),
            (5e-324, 1e-3),
            (1e-5, 1.01e-6),
        ] {
            p.observer_bandwidth = l;
            let t = std::time::Instant::now();
            let e = certify_step(&p, &g, h).unwrap_err();
            assert!(t.elapsed().as_secs_f64() < 0.01, "{l} at {h}");
            assert!(
                e.contains(&format!("observer_bandwidth {l:?} rad/s is too slow"))
                    && e.contains("at least"),
                "{e}"
            );
            let t = std::time::Instant::now();
            assert_eq!(largest_observer_bandwidth(&p, &g, h), None);
            assert!(t.elapsed().as_secs_f64() < 0.01, "{l} at {h}");
        }
        p.observer_bandwidth = least_observer_bandwidth(1e-3) * (1.0 + 1e-9);
        assert!(certify_step(&p, &g, 1e-3).is_ok());
        p.observer_bandwidth = least_observer_bandwidth(1e-3) * (1.0 - 1e-6);
        assert!(certify_step(&p, &g, 1e-3).is_err());
        // From the top of the declared range the search ends, with a
        // bandwidth that is certified.
        p.observer_bandwidth = 1e6;
        let t = std::time::Instant::now();
        let l = largest_observer_bandwidth(&p, &g, 1e-3).unwrap();
        println!(
            "largest certified from 1e6 rad/s: {l} rad/s in {:?}",
            t.elapsed()
        );
        p.observer_bandwidth = l;
        assert!(sampled_radius(&p, &g, 1e-3).stable());
    }

    #[test]
    fn the_design_is_certified_at_its_step_and_refused_far_beyond() {
        let p = ControllerParams::reference();
        let g = p.synthesize().unwrap();
        let r = certify_step(&p, &g, 1e-3).unwrap();
        println!("1 ms: ordered {:.6}, Jacobi {:.6}", r.ordered, r.jacobi);
        assert!(r.ordered < 1.0 && r.jacobi < 1.0);
        let e = certify_step(&p, &g, 0.2).unwrap_err();
        assert!(
            e.contains("not certified for a communication step of 0.2 s"),
            "{e}"
        );
        // The refusal names the largest step that holds (a master's default
        // step of 32 ms is refused, the message says how far to go down),
        // and that step is certified while 2 % more is not.
        let e = certify_step(&p, &g, 0.032).unwrap_err();
        println!("{e}");
        let largest: f64 = e
            .split("the largest step this design is certified for is ")
            .nth(1)
            .and_then(|rest| rest.split(' ').next())
            .and_then(|x| x.parse().ok())
            .unwrap_or_else(|| panic!("{e}"));
        assert!(largest > 1e-3 && largest < 0.032, "{largest}");
        assert!(certify_step(&p, &g, largest).is_ok());
        assert!(certify_step(&p, &g, largest * 1.02).is_err());
        // The longest checkable step (the fuzzer's find: its transition
        // matrices once kept an unbounded Schur iteration going): refused,
        // quickly.
        let t = std::time::Instant::now();
        assert!(certify_step(&p, &g, 10.0).is_err());
        assert!(t.elapsed().as_secs_f64() < 1.0);
        // Beyond the checkable range: refused at once, nothing computed.
        for h in [1e300, 11.0, 1e-9, f64::NAN] {
            let t = std::time::Instant::now();
            assert!(certify_step(&p, &g, h).is_err());
            assert!(t.elapsed().as_secs_f64() < 0.01);
        }
    }
}
