//! Disturbance observer: an estimate of the wrench on the
//! platform that the design model does not have (what the deck-motion
//! feedforward misses: a friction it was not told, a reading that arrives
//! late, a payload's weight), subtracted from the command.
//!
//! Per axis (translation world x, y, z; rotation body x, y, z) the design
//! model is `M v' = u - D v + d` with `M` the nominal mass or inertia, `D`
//! the legs' passive damping at the observer's friction (the lowest of the
//! robust design's envelope, see
//! [`super::params::ControllerParams::observer_friction`]) and `d` the
//! disturbance. The observer is the classic
//! first-order one that needs no acceleration:
//!
//! `d_hat = z + L M v`, `z' = -L z - L (L M v + u - D v)`,
//!
//! so `d_hat' = L (d - d_hat)`: `d_hat` is `d` low-passed at the bandwidth
//! `L`. The command is `u = u_fb - d_hat`.
//!
//! The controller runs it sampled at the communication step `h`, with the
//! command held over the step, in the form that is exact on the sampled
//! design model: the disturbance a step's measurements imply, `d_k =
//! (v_k+1 - a v_k) / b - u_k` (`a = exp(-D h / M)`, `b = (1 - a) / D`, the
//! ZOH step of `M v' = u - D v + d`), low-passed as `d_hat_k+1 = (1 - g)
//! d_hat_k + g d_k` with `g = 1 - exp(-L h)`. Written without `v_k+1`
//! (which the step does not have yet) that is `d_hat = z + (g / b) v` and,
//! with `u_k = u_fb - d_hat_k`, `z+ = z - g (u_fb - D v)`
//! ([`ObserverModel::advance`]);
//! as `h -> 0`, `g / b -> L M`, the continuous form above.
//!
//! Why it keeps the design: on the sampled nominal model the estimate's
//! error obeys `e+ = (1 - g) e` whatever the loop does (with `d = 0` an
//! estimate that starts at 0 stays 0), so the loop's poles are the sampled
//! loop's on that plant and `1 - g = exp(-L h)` (separation); that plant is
//! a corner of the envelope the LMIs certify with one Lyapunov matrix. Off
//! the design model (friction, payload, lag of the envelope, sampling and
//! Jacobi exchange) the observer is part of the sampled loop the controller
//! certifies at initialization at every corner of the envelope, and a
//! bandwidth that is not stable there is refused by name.

use nalgebra::Vector6;

/// The observer's nominal model and bandwidth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverModel {
    /// `L` (rad/s).
    pub bandwidth: f64,
    /// Nominal mass (translation) and principal inertia (rotation) per axis.
    pub inertia: Vector6<f64>,
    /// The legs' passive damping at the observer's friction, per axis.
    pub damping: Vector6<f64>,
}

/// What the observer carries between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ObserverState {
    pub z: Vector6<f64>,
    /// The last step's length (s); 0 before the first (the continuous form).
    pub step: f64,
}

impl ObserverModel {
    /// `d_hat = z + (g / b) v` for the axis velocities `nu` (world `v`,
    /// body `w`).
    pub fn estimate(&self, s: &ObserverState, nu: &Vector6<f64>) -> Vector6<f64> {
        s.z + self.velocity_gain(s.step).component_mul(nu)
    }

    /// The step over `h` with the feedback wrench `u_fb` (the command
    /// before the estimate is subtracted) and `nu` of the step's start.
    pub fn advance(&self, s: &mut ObserverState, u_fb: &Vector6<f64>, nu: &Vector6<f64>, h: f64) {
        s.z -= (u_fb - self.damping.component_mul(nu)) * self.gain(h);
        s.step = h;
    }

    /// `g = 1 - exp(-L h)`: the share of its gap the estimate closes in a step.
    pub fn gain(&self, h: f64) -> f64 {
        -(-self.bandwidth * h).exp_m1()
    }

    /// `g / b` per axis, `b = (1 - exp(-D h / M)) / D` (`h / M` without
    /// damping); `L M` at `h = 0`.
    pub fn velocity_gain(&self, h: f64) -> Vector6<f64> {
        if h <= 0.0 {
            return self.inertia * self.bandwidth;
        }
        let g = self.gain(h);
        Vector6::from_fn(|k, _| {
            let (m, d) = (self.inertia[k], self.damping[k]);
            let b = if d > 0.0 {
                -(-d * h / m).exp_m1() / d
            } else {
                h / m
            };
            g / b
        })
    }

    /// The state with no estimate.
    pub fn start(&self) -> ObserverState {
        ObserverState::default()
    }

    /// Checks a restored state: finite numbers and a step that is a step.
    pub fn check(&self, s: &ObserverState) -> Result<(), String> {
        if !s.z.iter().all(|x| x.is_finite()) {
            return Err("the disturbance observer's state is not finite".into());
        }
        if !(s.step.is_finite() && s.step >= 0.0) {
            return Err(format!(
                "the disturbance observer's last step {} s is not a length of time",
                s.step
            ));
        }
        Ok(())
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> ObserverModel {
        ObserverModel {
            bandwidth: 80.0,
            inertia: Vector6::new(1.36, 1.36, 1.36, 1.7e-4, 1.7e-4, 3.4e-4),
            damping: Vector6::new(40.0, 40.0, 220.0, 0.6, 0.6, 0.0),
        }
    }

    /// The exact step over `h` of `M v' = u - D v + d` with `u + d` held.
    fn plant_step(
        o: &ObserverModel,
        nu: &Vector6<f64>,
        force: &Vector6<f64>,
        h: f64,
    ) -> Vector6<f64> {
        Vector6::from_fn(|k, _| {
            let (m, d) = (o.inertia[k], o.damping[k]);
            if d > 0.0 {
                let a = (-d * h / m).exp();
                a * nu[k] + (1.0 - a) / d * force[k]
            } else {
                nu[k] + h / m * force[k]
            }
        })
    }

    /// A feedback the observer is told (it damps the velocity and pushes
    /// the axes about).
    fn feedback(o: &ObserverModel, nu: &Vector6<f64>, k: usize) -> Vector6<f64> {
        Vector6::from_fn(|i, _| (0.02 * k as f64 + i as f64).sin()).component_mul(&o.inertia) * 30.0
            - o.inertia.component_mul(nu) * 20.0
    }

    /// The design model driven by a constant disturbance: the estimate is
    /// `(1 - exp(-L t)) d` at every step, to rounding, whatever the
    /// feedback does; the loop with it subtracted then rejects `d`.
    #[test]
    fn the_estimate_of_a_constant_disturbance_rises_at_the_bandwidth() {
        let o = model();
        let h = 1e-3;
        let d = Vector6::new(2.0, -1.0, 5.0, 1e-3, -2e-3, 5e-4);
        let mut s = o.start();
        s.step = h;
        let mut nu = Vector6::zeros();
        let mut worst = 0.0f64;
        for k in 1..=200 {
            let u_fb = feedback(&o, &nu, k);
            let u = u_fb - o.estimate(&s, &nu);
            o.advance(&mut s, &u_fb, &nu, h);
            nu = plant_step(&o, &nu, &(u + d), h);
            let expected = d * (1.0 - (-o.bandwidth * k as f64 * h).exp());
            worst = worst.max((o.estimate(&s, &nu) - expected).component_div(&d).amax());
        }
        println!("largest gap to (1 - exp(-L t)) d, relative to d: {worst:.2e}");
        assert!(worst < 1e-9, "{worst}");
    }

    /// With no disturbance an estimate that starts at 0 stays 0, for any
    /// feedback: the observer moves none of the sampled design's poles.
    #[test]
    fn with_no_disturbance_the_estimate_stays_zero() {
        let o = model();
        let h = 1e-3;
        let mut s = o.start();
        s.step = h;
        let mut nu = Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
        s.z = -o.estimate(&s, &nu); // d_hat = 0 at the start
        let mut worst = 0.0f64;
        for k in 0..300 {
            let u_fb = feedback(&o, &nu, k);
            let u = u_fb - o.estimate(&s, &nu);
            o.advance(&mut s, &u_fb, &nu, h);
            nu = plant_step(&o, &nu, &u, h);
            worst = worst.max(o.estimate(&s, &nu).component_div(&o.inertia).amax());
        }
        println!("largest |d_hat| / M with no disturbance: {worst:.2e}");
        assert!(worst < 1e-9, "{worst}");
    }

    /// The sampled velocity gain tends to the continuous `L M` as the step
    /// shrinks, with and without damping.
    #[test]
    fn the_sampled_form_tends_to_the_continuous_one() {
        let o = model();
        let continuous = o.velocity_gain(0.0);
        // The fastest rate of the model: the rotation's friction-dominated
        // `D / M` (3500 1/s here), which is why the sampled form is not the
        // continuous one at 1 ms.
        let rate = o.damping.component_div(&o.inertia).amax() + o.bandwidth;
        for h in [1e-3, 1e-6, 1e-8] {
            let gap = (o.velocity_gain(h) - continuous)
                .component_div(&continuous)
                .amax();
            println!(
                "h {h:e}: relative gap {gap:.2e} (rate x h = {:.1e})",
                rate * h
            );
            if rate * h < 0.01 {
                assert!(gap < rate * h, "{h} {gap}");
            }
        }
    }
}
