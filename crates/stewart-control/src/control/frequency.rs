//! The deck motion's dominant frequency, estimated online: what
//! frequency-adaptive resonators follow.
//!
//! What the deck does to the platform is what it does to the legs: with the
//! platform held at its reference, leg `k` is `l_k(t)` long (3.6, the deck's
//! pose) and extends at `(J_B nu_B)_k` (3.12, the deck's twist). The
//! estimate is the mean frequency of that motion in Rice's sense, `omega =
//! sqrt(m2 / m0)` with `m0 = sum_k var(l_k)` and `m2 = sum_k mean(l_k'^2)`
//! (the spectral moments of the six legs' motion), each an exponentially
//! forgetting average over `memory`. For one sinusoid it is its frequency;
//! for a sea it is `sqrt(int w^2 S / int S)` of the legs' motion spectrum,
//! the mean zero up-crossing frequency.

use nalgebra::Vector6;

/// The estimate's setting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyEstimation {
    /// Time constant of the averages (s).
    pub memory: f64,
}

impl FrequencyEstimation {
    /// The reference estimate: 60 s of memory.
    pub fn reference() -> Self {
        Self { memory: 60.0 }
    }
}

/// The averages the estimate carries between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrequencyEstimate {
    /// Running mean of each leg's length (m).
    pub mean: Vector6<f64>,
    /// `m0`: the legs' variance about their means, summed (m^2).
    pub m0: f64,
    /// `m2`: the legs' mean squared rate, summed (m^2/s^2).
    pub m2: f64,
    /// Time averaged so far (s): the first step starts the means.
    pub time: f64,
}

impl FrequencyEstimation {
    /// One step of `h` with the deck-driven leg lengths and rates.
    pub fn update(
        &self,
        s: &mut FrequencyEstimate,
        lengths: &Vector6<f64>,
        rates: &Vector6<f64>,
        h: f64,
    ) {
        if s.time == 0.0 {
            s.mean = *lengths;
        }
        // The averages weigh the time averaged so far until it reaches the
        // memory: no start-up bias from the zero they start at.
        let span = (s.time + h).min(self.memory);
        let a = h / span;
        s.mean += (lengths - s.mean) * a;
        let deviation = lengths - s.mean;
        s.m0 += (deviation.norm_squared() - s.m0) * a;
        s.m2 += (rates.norm_squared() - s.m2) * a;
        s.time += h;
    }

    /// `sqrt(m2 / m0)` (rad/s), or 0 while the deck has not moved.
    pub fn frequency(&self, s: &FrequencyEstimate) -> f64 {
        if s.m0 > 0.0 && s.m2 > 0.0 {
            (s.m2 / s.m0).sqrt()
        } else {
            0.0
        }
    }

    /// Checks a restored estimate: finite, non-negative moments and time.
    pub fn check(&self, s: &FrequencyEstimate) -> Result<(), String> {
        let numbers = [s.m0, s.m2, s.time];
        let finite = s.mean.iter().chain(&numbers).all(|x| x.is_finite());
        if !(finite && numbers.iter().all(|x| *x >= 0.0)) {
            return Err(format!(
                "the deck frequency's averages (m0 {}, m2 {}, time {}) are not non-negative numbers",
                s.m0, s.m2, s.time
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Six legs moving as a sum of sinusoids `(amplitude, omega, phase)`
    /// per leg, sampled at `h` for `t_end`: the estimate.
    fn estimate(components: &[(f64, f64, f64)], memory: f64, t_end: f64, h: f64) -> f64 {
        let e = FrequencyEstimation { memory };
        let mut s = FrequencyEstimate::default();
        let n = (t_end / h) as usize;
        for i in 0..n {
            let t = i as f64 * h;
            let mut l = Vector6::repeat(0.2);
            let mut r = Vector6::zeros();
            for (k, (a, w, phase)) in components.iter().enumerate() {
                for leg in 0..6 {
                    let p = phase + leg as f64 * (1.0 + k as f64);
                    l[leg] += a * (w * t + p).sin();
                    r[leg] += a * w * (w * t + p).cos();
                }
            }
            e.update(&mut s, &l, &r, h);
        }
        e.frequency(&s)
    }

    /// One sinusoid: its frequency, to 0.1 % after ten periods.
    #[test]
    fn one_sinusoid_is_its_frequency() {
        for w in [0.5, 1.2566, 6.0] {
            let t_end = 10.0 * 2.0 * std::f64::consts::PI / w;
            let got = estimate(&[(0.01, w, 0.3)], 60.0, t_end, 1e-3);
            println!("omega {w}: estimated {got:.5} after {t_end:.1} s");
            assert!((got - w).abs() < 1e-3 * w, "{w} {got}");
        }
    }

    /// Two sinusoids and a sea of many: Rice's mean frequency of their
    /// spectrum, `sqrt(sum a^2 w^2 / sum a^2)`, to 1 % over a long memory.
    #[test]
    fn a_sum_of_sinusoids_is_its_mean_frequency() {
        let two = [(0.01, 0.8, 0.0), (0.004, 2.5, 1.0)];
        // A JONSWAP-like band: amplitudes sqrt(2 S(w) dw) of a peaked shape.
        let sea: Vec<(f64, f64, f64)> = (0..40)
            .map(|i| {
                let w = 0.5 + 0.025 * i as f64;
                let s = (-(w - 0.78f64).powi(2) / (2.0 * 0.1f64.powi(2))).exp();
                (0.005 * s.sqrt(), w, 2.399 * i as f64)
            })
            .collect();
        for (name, c, t_end) in [("two", &two[..], 600.0), ("sea", &sea[..], 3000.0)] {
            let expected = (c.iter().map(|(a, w, _)| a * a * w * w).sum::<f64>()
                / c.iter().map(|(a, _, _)| a * a).sum::<f64>())
            .sqrt();
            let got = estimate(c, t_end / 5.0, t_end, 1e-2);
            println!("{name}: estimated {got:.4} rad/s, spectrum's {expected:.4}");
            assert!((got - expected).abs() < 0.01 * expected, "{got} {expected}");
        }
    }

    /// A drifting frequency is followed within a few memories.
    #[test]
    fn a_changed_frequency_is_followed() {
        let e = FrequencyEstimation { memory: 20.0 };
        let mut s = FrequencyEstimate::default();
        let h = 1e-3;
        let (mut phase, mut last) = (0.0, 0.0);
        for i in 0..(200.0 / h) as usize {
            let t = i as f64 * h;
            let w = if t < 100.0 { 0.8 } else { 1.6 };
            phase += w * h;
            let l = Vector6::repeat(0.2 + 0.01 * phase.sin());
            let r = Vector6::repeat(0.01 * w * phase.cos());
            e.update(&mut s, &l, &r, h);
            if (t - 100.0 - 4.0 * e.memory).abs() < h / 2.0 {
                last = e.frequency(&s);
            }
        }
        println!("4 memories after 0.8 -> 1.6 rad/s: {last:.4}");
        assert!((last - 1.6).abs() < 0.05 * 1.6, "{last}");
    }
}
