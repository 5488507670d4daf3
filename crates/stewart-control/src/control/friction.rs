//! Online estimate of the legs' viscous friction coefficient, for
//! the deck-motion feedforward, so that its cancellation does not rest on
//! knowing the friction.
//!
//! The regression: each leg's actuator force (after its limit and lag) and
//! the axial force the leg puts on the platform (a load cell at the rod
//! end) differ by the passive force, `applied - total = c l_dot` on a leg
//! off its end stops. One coefficient `c` for all six legs is fitted by
//! recursive least squares with exponential forgetting (memory `T`), in
//! continuous-time weights so the estimate does not depend on the step:
//!
//! ```text
//! I_k = max(e^{-h/T} I_{k-1}, I_floor) + h sum_i x_i^2
//! c_k = clamp(c_{k-1} + h sum_i x_i (y_i - c_{k-1} x_i) / I_k, 0, c_max)
//! ```
//!
//! with `x_i` the leg rate and `y_i` the passive force. With the legs moving
//! (RMS rate well above [`RATE_FLOOR`]) the error of a noise-free regression
//! falls about as `e^{-t/T}`: to 5 % of a change within `4 T` (`3 T`
//! for a steady excitation; the slack is for rates that vary within a
//! memory, as at low deck frequencies). The floor on the
//! information keeps the gain bounded when the legs stand still: the
//! estimate then holds. The projection keeps it in `[0, c_max]`, which is
//! all the loop's stability needs: the estimate enters only the
//! feedforward, a bounded input to a loop certified for every friction in
//! the envelope (docs/controller.md, "The friction estimate").

use nalgebra::Vector6;

/// Leg rate (m/s) below which a leg adds little information: the floor
/// on the information is that of six legs at this RMS rate over one memory.
pub const RATE_FLOOR: f64 = 1e-4;

/// What the legs' own sensors give the controller at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegSensors {
    /// Leg lengths (m).
    pub length: Vector6<f64>,
    /// Extension rates (m/s).
    pub rate: Vector6<f64>,
    /// Actuator forces after the force limit and lag (N, positive extends).
    pub applied: Vector6<f64>,
    /// Axial forces on the platform: actuator, friction and end stop (N).
    pub total: Vector6<f64>,
}

impl LegSensors {
    /// No force reached the inputs (a master that did not wire them).
    pub fn forces_unwired(&self) -> bool {
        self.applied
            .iter()
            .chain(self.total.iter())
            .all(|f| *f == 0.0)
    }
}

/// The estimator's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionEstimation {
    /// Memory of the forgetting (s): data this old weighs 1/e.
    pub memory: f64,
    /// Upper bound of the estimate (N s/m); the lower bound is 0.
    pub max: f64,
}

impl FrictionEstimation {
    /// The reference estimator: 1 s of memory, bounded at 500 N s/m.
    pub fn reference() -> Self {
        Self {
            memory: 1.0,
            max: 500.0,
        }
    }
}

/// The estimator's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionEstimate {
    /// The coefficient (N s/m).
    pub value: f64,
    /// The forgetting-weighted integral of the squared leg rates, summed
    /// over the legs (m^2/s).
    pub information: f64,
}

impl FrictionEstimation {
    /// The least information the estimator keeps (m^2/s).
    pub fn floor(&self) -> f64 {
        6.0 * RATE_FLOOR * RATE_FLOOR * self.memory
    }

    /// The state before any data: the prior `c0`, as uncertain as the floor.
    pub fn start(&self, c0: f64) -> FrictionEstimate {
        FrictionEstimate {
            value: c0.clamp(0.0, self.max),
            information: self.floor(),
        }
    }

    /// Whether a restored state is one this estimator can hold.
    pub fn check(&self, e: &FrictionEstimate) -> Result<(), String> {
        if !(0.0..=self.max).contains(&e.value) {
            return Err(format!(
                "the friction estimate {} N s/m is outside its bounds [0, {}] (friction_estimate_limit)",
                e.value, self.max
            ));
        }
        if !(e.information.is_finite() && e.information > 0.0) {
            return Err(format!(
                "the friction estimate's information {} is not a positive number",
                e.information
            ));
        }
        Ok(())
    }

    /// One step of `h` with the sensors `s`; legs outside `stroke` (on an
    /// end stop, whose force is not friction) are left out, and so is a
    /// step whose forces are unwired. Returns whether any leg was used.
    pub fn update(
        &self,
        e: &mut FrictionEstimate,
        s: &LegSensors,
        stroke: (f64, f64),
        h: f64,
    ) -> bool {
        if s.forces_unwired() {
            return false;
        }
        let (mut xx, mut xr, mut used) = (0.0, 0.0, false);
        for k in 0..6 {
            if !(stroke.0..=stroke.1).contains(&s.length[k]) {
                continue;
            }
            let (x, y) = (s.rate[k], s.applied[k] - s.total[k]);
            xx += x * x;
            xr += x * (y - e.value * x);
            used = true;
        }
        let forget = (-h / self.memory).exp();
        e.information = (forget * e.information).max(self.floor()) + h * xx;
        e.value = (e.value + h * xr / e.information).clamp(0.0, self.max);
        used
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const STROKE: (f64, f64) = (0.1, 0.3);

    /// Legs at mid-stroke moving as sinusoids of `f` Hz and `rate` m/s
    /// amplitude (phases spread over the legs), with friction `c`.
    fn sensors(t: f64, f: f64, rate: f64, c: f64) -> LegSensors {
        let mut s = LegSensors {
            length: Vector6::repeat(0.2),
            ..Default::default()
        };
        for k in 0..6 {
            let x = rate * (2.0 * std::f64::consts::PI * f * t + k as f64).sin();
            s.rate[k] = x;
            s.applied[k] = 10.0 + k as f64;
            s.total[k] = s.applied[k] - c * x;
        }
        s
    }

    /// Runs from `t0` to `t1` at 1 ms against friction `c(t)`.
    fn run(
        est: &FrictionEstimation,
        e: &mut FrictionEstimate,
        (t0, t1): (f64, f64),
        f: f64,
        rate: f64,
        c: impl Fn(f64) -> f64,
    ) {
        let h = 1e-3;
        let n = ((t1 - t0) / h).round() as usize;
        for k in 0..n {
            let t = t0 + k as f64 * h;
            est.update(e, &sensors(t, f, rate, c(t)), STROKE, h);
        }
    }

    /// The stated convergence: a friction that changes from 50 to 75 N s/m
    /// (and then to 25) is tracked to 5 % of the change within 4 memories,
    /// for deck frequencies from 0.05 to 5 Hz and leg rates from 1 mm/s;
    /// and not much faster than the memory says (the estimate is not
    /// noise-greedy).
    #[test]
    fn the_estimate_converges_to_a_changed_friction_within_four_memories() {
        let est = FrictionEstimation::reference();
        let t_mem = est.memory;
        for f in [0.05, 0.2, 1.0, 5.0] {
            for rate in [1e-3, 1e-2] {
                let mut e = est.start(50.0);
                run(&est, &mut e, (0.0, 10.0), f, rate, |_| 50.0);
                assert!((e.value - 50.0).abs() < 1e-9, "{f} Hz: {}", e.value);
                let c = |t: f64| if t < 10.0 + 4.0 * t_mem { 75.0 } else { 25.0 };
                run(&est, &mut e, (10.0, 10.0 + 0.3 * t_mem), f, rate, c);
                let early = e.value;
                run(
                    &est,
                    &mut e,
                    (10.0 + 0.3 * t_mem, 10.0 + 4.0 * t_mem),
                    f,
                    rate,
                    c,
                );
                println!(
                    "{f} Hz, {rate} m/s: {early:.2} after 0.3 T, {:.3} after 4 T",
                    e.value
                );
                assert!(
                    (e.value - 75.0).abs() <= 0.05 * 25.0,
                    "{f} Hz, {rate}: {}",
                    e.value
                );
                assert!(
                    early < 75.0 - 0.3 * 25.0,
                    "{f} Hz, {rate}: {early} too fast"
                );
                run(
                    &est,
                    &mut e,
                    (10.0 + 4.0 * t_mem, 10.0 + 8.0 * t_mem),
                    f,
                    rate,
                    c,
                );
                println!("  and {:.3} 4 T after the change to 25", e.value);
                assert!(
                    (e.value - 25.0).abs() <= 0.05 * 50.0,
                    "{f} Hz, {rate}: {}",
                    e.value
                );
            }
        }
    }

    /// Standing legs teach nothing: the estimate holds and its gain stays
    /// bounded by the floor; legs on a stop and unwired forces are left out.
    #[test]
    fn the_estimate_holds_without_information_and_ignores_stops_and_unwired_forces() {
        let est = FrictionEstimation::reference();
        let mut e = est.start(50.0);
        let still = LegSensors {
            length: Vector6::repeat(0.2),
            applied: Vector6::repeat(10.0),
            total: Vector6::repeat(10.0),
            ..Default::default()
        };
        for _ in 0..100_000 {
            est.update(&mut e, &still, STROKE, 1e-3);
        }
        assert_eq!(e.value, 50.0);
        assert!((e.information - est.floor()).abs() <= 1e-12 * est.floor());

        // On a stop the passive force is the stop's: no leg is used.
        let mut on_stop = sensors(0.3, 0.5, 1e-2, 80.0);
        on_stop.length = Vector6::repeat(0.31);
        on_stop.total -= Vector6::repeat(1e3);
        assert!(!est.update(&mut e, &on_stop, STROKE, 1e-3));
        assert_eq!(e.value, 50.0);

        // Forces never set (0) while the legs move: nothing learned.
        let mut unwired = sensors(0.3, 0.5, 1e-2, 80.0);
        unwired.applied = Vector6::zeros();
        unwired.total = Vector6::zeros();
        assert!(!est.update(&mut e, &unwired, STROKE, 1e-3));
        assert_eq!(e.value, 50.0);
    }

    /// The projection: a passive force no viscous friction explains drives
    /// the estimate to a bound, never beyond; a restored state out of the
    /// bounds is refused.
    #[test]
    fn the_estimate_stays_within_its_bounds() {
        let est = FrictionEstimation::reference();
        let mut e = est.start(50.0);
        run(&est, &mut e, (0.0, 5.0), 1.0, 1e-2, |_| 1e5);
        assert_eq!(e.value, est.max);
        run(&est, &mut e, (5.0, 10.0), 1.0, 1e-2, |_| -1e5);
        assert_eq!(e.value, 0.0);
        assert!(est.check(&e).is_ok());
        let bad = FrictionEstimate { value: 600.0, ..e };
        assert!(est
            .check(&bad)
            .unwrap_err()
            .contains("friction_estimate_limit"));
        let bad = FrictionEstimate {
            information: f64::NAN,
            ..e
        };
        assert!(est.check(&bad).is_err());
    }
}
