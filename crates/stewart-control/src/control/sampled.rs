//! The designed loop as a master runs it: sampled at the communication
//! step `h`, the leg forces held over each step (ZOH), under ordered
//! (Gauss-Seidel) and Jacobi exchange. The LMIs place the continuous-time
//! poles; this checks that the sampled loop is stable at `h` with both
//! exchanges, per axis, on the design's own linear model:
//!
//! - translation `k`: `y = e_p`, `m v' = u - d_k v` (the nominal passive
//!   damping of the legs, the design friction);
//! - rotation `k`: `y = eps` (vector part of the error quaternion, `eps' =
//!   w / 2` near the reference), `I_k w' = tau - d_(3+k) w`, with the L2 law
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

use super::controller::{passive_damping, ControllerParams, Gains};
use super::translational::AxisDesign;
use nalgebra::{DMatrix, Matrix3, Vector2};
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

/// One axis's sampled model: the plant `[y, v]` over a step of `h` under a
/// held force, and the linear state feedback the controller applies.
struct SampledAxis {
    /// `[y, v]+ = phi [y, v] + gamma u`.
    phi: nalgebra::Matrix2<f64>,
    gamma: Vector2<f64>,
    /// Feedback on the measured `[y, v]` besides `K` (the L2 law).
    inner: Vector2<f64>,
    design: AxisDesign,
}

/// `exp([[A, B], [0, 0]] h)` for a 2-state plant: the ZOH discretization.
fn zoh(
    a: nalgebra::Matrix2<f64>,
    b: Vector2<f64>,
    h: f64,
) -> (nalgebra::Matrix2<f64>, Vector2<f64>) {
    let mut m = Matrix3::zeros();
    m.fixed_view_mut::<2, 2>(0, 0).copy_from(&(a * h));
    m.fixed_view_mut::<2, 1>(0, 2).copy_from(&(b * h));
    let e = m.exp();
    (
        e.fixed_view::<2, 2>(0, 0).into(),
        e.fixed_view::<2, 1>(0, 2).into(),
    )
}

/// The controller's resonant pairs and integral over `h` with the error
/// held: `x_c+ = A_c x_c + B_c e`.
fn controller_step(harmonics: &[f64], h: f64) -> (DMatrix<f64>, DMatrix<f64>) {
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
    }
    a[(n - 1, n - 1)] = 1.0;
    b[(n - 1, 0)] = h;
    (a, b)
}

impl SampledAxis {
    /// The closed-loop transition matrix with ordered exchange (state `[y,
    /// v, x_c]`) or Jacobi exchange (state `[y, v, x_c, y_prev, v_prev]`).
    fn closed_loop(&self, harmonics: &[f64], h: f64, jacobi: bool) -> DMatrix<f64> {
        let (ac, bc) = controller_step(harmonics, h);
        let nc = ac.nrows();
        let k = &self.design.k;
        let ky = k[0] + self.inner[0];
        let kv = k[1] + self.inner[1];
        let n = 2 + nc + if jacobi { 2 } else { 0 };
        let mut t = DMatrix::zeros(n, n);
        // Which [y, v] the command sees: now (ordered) or one step back.
        let seen = if jacobi { 2 + nc } else { 0 };
        for r in 0..2 {
            for c in 0..2 {
                t[(r, c)] += self.phi[(r, c)];
            }
            t[(r, seen)] += self.gamma[r] * ky;
            t[(r, seen + 1)] += self.gamma[r] * kv;
            for j in 0..nc {
                t[(r, 2 + j)] += self.gamma[r] * k[2 + j];
            }
        }
        for r in 0..nc {
            for c in 0..nc {
                t[(2 + r, 2 + c)] = ac[(r, c)];
            }
            // The error e = -y of the measurement at t_k, in both exchanges.
            t[(2 + r, 0)] = -bc[(r, 0)];
        }
        if jacobi {
            t[(2 + nc, 0)] = 1.0;
            t[(2 + nc + 1, 1)] = 1.0;
        }
        t
    }
}

fn radius(m: &DMatrix<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
}

/// The six sampled axes of the friction-aware or exact design.
fn axes(params: &ControllerParams, gains: &Gains, h: f64) -> Vec<SampledAxis> {
    let home = Pose {
        p: params.p_ref,
        q: params.q_ref,
    };
    let d = passive_damping(&params.geometry, &home, params.design_friction);
    let l = &params.l2;
    let r2 = l.rho * l.rho;
    let mut out = Vec::with_capacity(6);
    for k in 0..3 {
        let a = nalgebra::Matrix2::new(0.0, 1.0, 0.0, -d[k] / params.mass);
        let (phi, gamma) = zoh(a, Vector2::new(0.0, 1.0 / params.mass), h);
        out.push(SampledAxis {
            phi,
            gamma,
            inner: Vector2::zeros(),
            design: gains.translation[k].clone(),
        });
    }
    for k in 0..3 {
        let i = params.inertia[k];
        let a = nalgebra::Matrix2::new(0.0, 0.5, 0.0, -d[3 + k] / i);
        let (phi, gamma) = zoh(a, Vector2::new(0.0, 1.0 / i), h);
        out.push(SampledAxis {
            phi,
            gamma,
            inner: Vector2::new(-2.0 * (l.b1 + l.b2) / r2, -2.0 * l.a / r2),
            design: gains.rotation[k].clone(),
        });
    }
    out
}

/// The largest spectral radius of the six sampled axes at `h`, for each
/// exchange.
pub fn sampled_radius(params: &ControllerParams, gains: &Gains, h: f64) -> SampledRadius {
    let all = axes(params, gains, h);
    let worst = |jacobi: bool| {
        all.iter()
            .map(|a| radius(&a.closed_loop(&params.harmonics, h, jacobi)))
            .fold(0.0, f64::max)
    };
    SampledRadius {
        ordered: worst(false),
        jacobi: worst(true),
    }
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
    let r = sampled_radius(params, gains, h);
    if r.ordered.is_nan()
        || r.jacobi.is_nan()
        || r.ordered > STABLE_RADIUS
        || r.jacobi > STABLE_RADIUS
    {
        return Err(format!(
            "the design is not certified for a communication step of {h:?} s: sampled at that step, the loop's spectral radius is {:.6} with ordered exchange and {:.6} with Jacobi exchange (stable below 1)",
            r.ordered, r.jacobi
        ));
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::controller::{Controller, Measurement};
    use nalgebra::{DVector, Vector3};
    use stewart_core::math::quat_identity;

    /// The real controller (command, then advance) on one axis of a plant
    /// integrated by fine RK4, under either exchange, against the transition
    /// matrix: the same trajectory. `rotation` picks body axis x (a tiny
    /// angle, where the L2 law is linear), else world x.
    fn simulated_against_matrix(exact: bool, rotation: bool, jacobi: bool, h: f64) -> f64 {
        let mut params = ControllerParams::default();
        if exact {
            params.design_friction = 0.0;
        }
        let mut c = Controller::new(params.clone()).unwrap();
        let g = c.gains.clone().unwrap();
        let all = axes(&params, &g, h);
        let axis = &all[if rotation { 3 } else { 0 }];
        let t = axis.closed_loop(&params.harmonics, h, jacobi);
        let home = Pose {
            p: params.p_ref,
            q: params.q_ref,
        };
        let d = passive_damping(&params.geometry, &home, params.design_friction);
        let (inertia, damping, rate) = if rotation {
            (params.inertia[0], d[3], 0.5)
        } else {
            (params.mass, d[0], 1.0)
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
            // The plant over the step: fine RK4 of y' = rate v, v' = (u - d v) / I.
            let f = |_y: f64, v: f64| (rate * v, (u - damping * v) / inertia);
            let n = 200;
            let dt = h / n as f64;
            for _ in 0..n {
                let (a1, b1) = f(y, v);
                let (a2, b2) = f(y + a1 * dt / 2.0, v + b1 * dt / 2.0);
                let (a3, b3) = f(y + a2 * dt / 2.0, v + b2 * dt / 2.0);
                let (a4, b4) = f(y + a3 * dt, v + b3 * dt);
                y += (a1 + 2.0 * a2 + 2.0 * a3 + a4) * dt / 6.0;
                v += (b1 + 2.0 * b2 + 2.0 * b3 + b4) * dt / 6.0;
            }
            z = &t * z;
            worst = worst.max((z[0] - y).abs() / y0);
        }
        worst
    }

    /// The transition matrices are the loop the controller code and a
    /// master make: its trajectory, 2 s of it, to 1e-6 of the initial offset
    /// (the L2 law's nonlinearity at 1e-7 rad and the RK4 plant set the floor).
    #[test]
    fn the_sampled_model_is_the_controllers_loop() {
        for exact in [false, true] {
            for rotation in [false, true] {
                for jacobi in [false, true] {
                    let gap = simulated_against_matrix(exact, rotation, jacobi, 2e-3);
                    println!("exact {exact}, rotation {rotation}, Jacobi {jacobi}: largest gap {gap:.2e} of the initial offset");
                    assert!(gap < 1e-6, "{gap:e}");
                }
            }
        }
    }

    /// Both designs are certified at 1 ms under both exchanges; a step long
    /// enough to make the Jacobi loop unstable is refused by name.
    #[test]
    fn the_design_is_certified_at_its_step_and_refused_far_beyond() {
        let p = ControllerParams::default();
        let g = p.synthesize().unwrap();
        let r = certify_step(&p, &g, 1e-3).unwrap();
        println!("1 ms: ordered {:.6}, Jacobi {:.6}", r.ordered, r.jacobi);
        assert!(r.ordered < 1.0 && r.jacobi < 1.0);
        let e = certify_step(&p, &g, 0.2).unwrap_err();
        assert!(
            e.contains("not certified for a communication step of 0.2 s"),
            "{e}"
        );
        // Beyond the checkable range: refused at once, nothing computed.
        for h in [1e300, 11.0, 1e-9, f64::NAN] {
            let t = std::time::Instant::now();
            assert!(certify_step(&p, &g, h).is_err());
            assert!(t.elapsed().as_secs_f64() < 0.01);
        }
    }
}
