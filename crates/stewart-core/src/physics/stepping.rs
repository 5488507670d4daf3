//! Advancing the plant over a communication step: by the configured
//! integrator (exponential ETD2RK, [`super::exponential`], or classical
//! RK4), on substeps of the free-motion size or, where a leg may reach an
//! end stop within the step, of the contact size, and never beyond
//! [`MAX_SUBSTEPS`] of them.

use super::exponential::ExponentialCache;
use super::plant::{Integrator, PlantConfig, PlantInputs, PlantState, StateVector, MAX_SUBSTEPS};

impl PlantConfig {
    /// Advances the state over `h` seconds with inputs held (deck extrapolated
    /// with its twist), by classical RK4 on `n` equal substeps; the quaternion
    /// is renormalised after each substep.
    pub fn step_rk4(&self, x: &PlantState, u: &PlantInputs, h: f64, n: usize) -> PlantState {
        let dt = h / n as f64;
        let mut xv = x.to_vector();
        for k in 0..n {
            let s = k as f64 * dt;
            let f = |xv: &StateVector, s: f64| -> StateVector {
                self.derivative(&PlantState::from_vector(xv), u, &u.base.extrapolate(s))
                    .to_vector()
            };
            let k1 = f(&xv, s);
            let k2 = f(&(xv + k1 * (0.5 * dt)), s + 0.5 * dt);
            let k3 = f(&(xv + k2 * (0.5 * dt)), s + 0.5 * dt);
            let k4 = f(&(xv + k3 * dt), s + dt);
            xv += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            let qn = xv.fixed_rows::<4>(6).normalize();
            xv.fixed_rows_mut::<4>(6).copy_from(&qn);
        }
        PlantState::from_vector(&xv)
    }

    /// Advances the state over `h` by the configured integrator on `n`
    /// equal substeps.
    pub fn step_with(&self, x: &PlantState, u: &PlantInputs, h: f64, n: usize) -> PlantState {
        self.step_with_cache(x, u, h, n, &mut ExponentialCache::default())
    }

    /// [`Self::step_with`] keeping the exponential integrator's frozen
    /// operator in `cache` from step to step.
    pub fn step_with_cache(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        h: f64,
        n: usize,
        cache: &mut ExponentialCache,
    ) -> PlantState {
        match self.integrator {
            Integrator::Exponential => self.step_exponential_cached(x, u, h, n, cache),
            Integrator::Rk4 => self.step_rk4(x, u, h, n),
        }
    }

    /// Number of substeps of at most `substep` in a step of `h`.
    pub fn substeps_for(&self, h: f64) -> usize {
        Self::count(h, self.substep)
    }

    fn count(h: f64, substep: f64) -> usize {
        ((h / substep) * (1.0 - 1e-12)).ceil().max(1.0) as usize
    }

    /// The substep for a step of `h` from `x`: the free-motion one, or the
    /// contact one when a leg may reach an end stop during the step.
    fn substep_from(&self, x: &PlantState, u: &PlantInputs, h: f64) -> f64 {
        if self.near_stop(x, u, h) {
            self.substep_contact
        } else {
            self.substep
        }
    }

    /// Advances the state over `h` (any number of substeps).
    pub fn step(&self, x: &PlantState, u: &PlantInputs, h: f64) -> PlantState {
        self.step_cached(x, u, h, &mut ExponentialCache::default())
    }

    /// [`Self::step`] keeping the exponential integrator's frozen operator
    /// in `cache` from step to step (what the FMU does).
    pub fn step_cached(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        h: f64,
        cache: &mut ExponentialCache,
    ) -> PlantState {
        let n = Self::count(h, self.substep_from(x, u, h));
        self.step_with_cache(x, u, h, n, cache)
    }

    /// [`Self::step_cached`] bounded in work: a step that would need more
    /// than [`MAX_SUBSTEPS`] substeps is refused before any is taken, with
    /// the largest step size that fits.
    pub fn checked_step(
        &self,
        x: &PlantState,
        u: &PlantInputs,
        h: f64,
        cache: &mut ExponentialCache,
    ) -> Result<PlantState, String> {
        let dt = self.substep_from(x, u, h);
        let n = (h / dt).ceil();
        if n.is_nan() || n > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "communicationStepSize {h} s needs {n:.0} substeps of {dt:.3e} s, more than the {MAX_SUBSTEPS} one doStep may take; use steps of at most {:.3e} s",
                dt * MAX_SUBSTEPS as f64
            ));
        }
        Ok(self.step_with_cache(x, u, h, Self::count(h, dt), cache))
    }
}
