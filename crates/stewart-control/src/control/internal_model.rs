//! The internal model each axis of the proposed loop runs (4.4)-(4.8):
//! its resonant pairs and integral advanced over a step with the error
//! held, and the state feedback on them.

use super::translational::AxisDesign;
use nalgebra::DVector;

/// [`resonant_step`] in the rotation form `(w r, r')` scheduled designs use
/// ([`super::translational::rotation_form`]).
pub fn rotating_resonant_step(x: &mut [f64], w: f64, h: f64, e: f64) {
    let (s, c) = (w * h).sin_cos();
    let (x1, x2) = (x[0], x[1]);
    x[0] = c * x1 + s * x2 + (1.0 - c) / w * e;
    x[1] = -s * x1 + c * x2 + s / w * e;
}

/// One resonant pair advanced exactly over `h` with the error held (ZOH):
/// `x_{k+1} = exp(A_r h) x_k + int_0^h exp(A_r s) B_r ds e_k`, which keeps the
/// discrete poles at `exp(+-j w h)`: the internal model stays exact.
pub fn resonant_step(x: &mut [f64], w: f64, h: f64, e: f64) {
    let (s, c) = (w * h).sin_cos();
    let (x1, x2) = (x[0], x[1]);
    x[0] = c * x1 + s / w * x2 + (1.0 - c) / (w * w) * e;
    x[1] = -w * s * x1 + c * x2 + s / w * e;
}

/// One axis's resonant pairs (at `scale` times `harmonics`, in the
/// rotation form for scheduled designs) and its integral, the last state.
pub struct InternalModel<'a> {
    pub harmonics: &'a [f64],
    pub scale: f64,
    pub rotation_form: bool,
}

impl InternalModel<'_> {
    /// Advances `x` over `h` with the error `e` held: every pair exactly
    /// (ZOH), the integral by `h e` (exact for a held input).
    pub fn advance(&self, x: &mut DVector<f64>, e: f64, h: f64) {
        let step = match self.rotation_form {
            true => rotating_resonant_step,
            false => resonant_step,
        };
        for (i, w) in self.harmonics.iter().enumerate() {
            step(
                &mut x.as_mut_slice()[2 * i..2 * i + 2],
                w * self.scale,
                h,
                e,
            );
        }
        let n = x.len();
        x[n - 1] += h * e;
    }
}

/// `K [y, y', x_c...]` for one axis, with the gain at the resonators'
/// share `scale` of their nominal frequencies ([`AxisDesign::gain_at`]).
pub fn axis_feedback(d: &AxisDesign, scale: f64, y: f64, ydot: f64, xc: &DVector<f64>) -> f64 {
    let apply = |k: &DVector<f64>| k[0] * y + k[1] * ydot + k.rows(2, xc.len()).dot(xc);
    match &d.k_schedule {
        Some(slope) => apply(&d.k) + (scale - 1.0) * apply(slope),
        None => apply(&d.k),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn resonant_step_matches_the_continuous_solution() {
        // x' = A_r x + B_r e with e constant: compare with a fine RK4.
        let (w, h, e) = (0.4 * PI, 1e-3, 0.7);
        let mut x = [0.3, -0.2];
        let mut y = x;
        for _ in 0..1000 {
            resonant_step(&mut x, w, h, e);
        }
        let f = |y: [f64; 2]| [y[1], -w * w * y[0] + e];
        let dt = 1e-5;
        for _ in 0..100_000 {
            let k1 = f(y);
            let k2 = f([y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]]);
            let k3 = f([y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]]);
            let k4 = f([y[0] + dt * k3[0], y[1] + dt * k3[1]]);
            y = [
                y[0] + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
                y[1] + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            ];
        }
        assert!(
            (x[0] - y[0]).abs() < 1e-9 && (x[1] - y[1]).abs() < 1e-9,
            "{x:?} vs {y:?}"
        );
    }

    /// The rotation form `(w x1, x2)` of a pair advances as the pair does.
    #[test]
    fn the_rotation_form_advances_as_the_pair_it_rotates() {
        let (w, h, e) = (2.3, 0.05, -0.4);
        let mut x = [0.3, -0.2];
        let mut r = [w * x[0], x[1]];
        for _ in 0..40 {
            resonant_step(&mut x, w, h, e);
            rotating_resonant_step(&mut r, w, h, e);
        }
        assert!(
            (r[0] - w * x[0]).abs() < 1e-12 && (r[1] - x[1]).abs() < 1e-12,
            "{r:?} vs {x:?}"
        );
    }

    /// The integral state gathers `h e` per step; the pairs move with it.
    #[test]
    fn the_integral_gathers_the_held_error() {
        let model = InternalModel {
            harmonics: &[1.0, 2.0],
            scale: 1.0,
            rotation_form: false,
        };
        let mut x = DVector::zeros(5);
        for _ in 0..10 {
            model.advance(&mut x, 0.5, 0.01);
        }
        assert!((x[4] - 0.05).abs() < 1e-15);
        assert!(x[1] != 0.0 && x[3] != 0.0);
    }
}
