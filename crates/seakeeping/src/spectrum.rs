//! The JONSWAP wave spectrum, Pierson-Moskowitz at gamma = 1.
//!
//! S(w) = alpha w^-5 exp(-5/4 (wp/w)^4) gamma^r, r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
//! sigma = 0.07 below the peak and 0.09 above (Hasselmann et al. 1973, in the
//! form of DNV-RP-C205, section 3.5.5). alpha is found by quadrature so that
//! the spectrum's zeroth moment is exactly Hs^2 / 16, for every gamma (DNV's
//! closed form A_gamma = 1 - 0.287 ln(gamma) is an approximation of it).

use std::f64::consts::PI;
use stewart_core::params::{check_positive, fail, ParamError};

/// Peak enhancement factors accepted (DNV-RP-C205 gives 1 to 7).
pub const GAMMA_RANGE: (f64, f64) = (1.0, 7.0);

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jonswap {
    pub hs: f64,
    pub tp: f64,
    pub gamma: f64,
    alpha: f64,
}

impl Jonswap {
    /// The spectrum of significant wave height `hs` (m), peak period `tp`
    /// (s) and peak enhancement `gamma`.
    pub fn new(hs: f64, tp: f64, gamma: f64) -> Result<Self, ParamError> {
        check_positive("hs", hs)?;
        check_positive("tp", tp)?;
        if gamma.is_nan() || gamma < GAMMA_RANGE.0 || gamma > GAMMA_RANGE.1 {
            return fail(
                "gamma",
                format!(
                    "must be within [{}, {}] (1 is Pierson-Moskowitz, 3.3 the North Sea mean), got {gamma}",
                    GAMMA_RANGE.0, GAMMA_RANGE.1
                ),
            );
        }
        let shape = Self {
            hs,
            tp,
            gamma,
            alpha: 1.0,
        };
        let alpha = hs * hs / 16.0 / shape.moment(0);
        Ok(Self { alpha, ..shape })
    }

    /// Peak frequency (rad/s).
    pub fn peak_frequency(&self) -> f64 {
        2.0 * PI / self.tp
    }

    /// Spectral density S(w) (m^2 s / rad) at `w` (rad/s).
    pub fn density(&self, w: f64) -> f64 {
        if w <= 0.0 {
            return 0.0;
        }
        let wp = self.peak_frequency();
        let sigma = if w <= wp { 0.07 } else { 0.09 };
        let r = (-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
        self.alpha * w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp() * self.gamma.powf(r)
    }

    /// The spectral moment m_n = int w^n S(w) dw (n < 4), by Simpson's rule
    /// on a logarithmic grid from 0.2 wp to 60 wp (below it S is under
    /// exp(-780) of its peak), plus the tail above, where S = alpha w^-5 to
    /// within 1e-7, in closed form.
    pub fn moment(&self, n: i32) -> f64 {
        assert!(n < 4, "the moment m_{n} of a w^-5 tail diverges");
        let wp = self.peak_frequency();
        let (a, b) = ((0.2f64).ln(), (60.0f64).ln());
        let steps = 20_000;
        let dx = (b - a) / steps as f64;
        let f = |x: f64| {
            let w = wp * x.exp();
            w.powi(n) * self.density(w) * w
        };
        let inner: f64 = (1..steps)
            .map(|k| f(a + k as f64 * dx) * if k % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        let top = wp * b.exp();
        let tail = self.alpha * top.powi(n - 4) / f64::from(4 - n);
        (f(a) + inner + f(b)) * dx / 3.0 + tail
    }

    /// The frequency band holding all but about 0.1 % of the energy:
    /// 0.5 wp to 6 wp.
    pub fn band(&self) -> (f64, f64) {
        let wp = self.peak_frequency();
        (0.5 * wp, 6.0 * wp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_one_is_pierson_moskowitz_in_closed_form() {
        let s = Jonswap::new(2.5, 9.0, 1.0).unwrap();
        let wp = s.peak_frequency();
        for w in [0.4, 0.7, 1.0, 2.0] {
            let pm = 5.0 / 16.0
                * 2.5f64.powi(2)
                * wp.powi(4)
                * f64::powi(w, -5)
                * (-1.25 * (wp / w).powi(4)).exp();
            assert!((s.density(w) / pm - 1.0).abs() < 1e-9, "w {w}");
        }
    }

    #[test]
    fn zeroth_moment_is_hs_squared_over_16_and_dnv_closed_form_agrees() {
        for gamma in [1.0, 2.0, 3.3, 5.0, 7.0] {
            let s = Jonswap::new(3.0, 10.0, gamma).unwrap();
            assert!((4.0 * s.moment(0).sqrt() / 3.0 - 1.0).abs() < 1e-9);
            // DNV-RP-C205 (3.5.5): alpha = A_gamma * alpha_PM, A_gamma = 1 - 0.287 ln gamma.
            let wp = s.peak_frequency();
            let pm_alpha = 5.0 / 16.0 * 9.0 * wp.powi(4);
            let dnv = 1.0 - 0.287 * gamma.ln();
            assert!(
                (s.alpha / pm_alpha / dnv - 1.0).abs() < 0.02,
                "gamma {gamma}"
            );
        }
    }

    #[test]
    fn the_peak_is_at_the_peak_period() {
        for gamma in [1.0, 3.3] {
            let s = Jonswap::new(1.0, 8.0, gamma).unwrap();
            let wp = s.peak_frequency();
            let w_max = (1..20_000)
                .map(|k| wp * (0.5 + k as f64 * 1e-4))
                .max_by(|a, b| s.density(*a).total_cmp(&s.density(*b)))
                .unwrap();
            assert!(
                (w_max / wp - 1.0).abs() < 2e-4,
                "gamma {gamma}: {w_max} vs {wp}"
            );
        }
    }

    #[test]
    fn out_of_range_parameters_are_named() {
        assert_eq!(Jonswap::new(0.0, 8.0, 3.3).unwrap_err().name, "hs");
        assert_eq!(Jonswap::new(1.0, f64::NAN, 3.3).unwrap_err().name, "tp");
        assert_eq!(Jonswap::new(1.0, 8.0, 0.5).unwrap_err().name, "gamma");
    }
}
