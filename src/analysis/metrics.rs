//! Figures of merit of section 5.3.3 (Tables 6-8, docs/dissertation.md, notes 12-13), over
//! a steady-state window of samples taken every `dt` seconds.

/// Largest `max - min` of each actuator force over any 25 consecutive
/// samples (sliding window), per actuator (Table 6, footnote 3).
pub fn control_swing(forces: &[[f64; 6]], window: usize) -> [f64; 6] {
    let mut out = [0.0f64; 6];
    for k in 0..6 {
        for w in forces.windows(window) {
            let (lo, hi) = w
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), f| {
                    (lo.min(f[k]), hi.max(f[k]))
                });
            out[k] = out[k].max(hi - lo);
        }
    }
    out
}

/// `integral of |x|^2 dt` by the rectangle rule: the (2.29) "L2 norm" as
/// printed, without the square root (docs/dissertation.md, note 12).
pub fn integral_of_square<const N: usize>(xs: &[[f64; N]], dt: f64) -> f64 {
    xs.iter()
        .map(|x| x.iter().map(|v| v * v).sum::<f64>())
        .sum::<f64>()
        * dt
}

/// Relative difference of Table 8, `(suggested - other) / suggested`:
/// negative where the other controller does worse (the printed -2,132 % is
/// (0.7320 - 16.3439) / 0.7320).
pub fn relative_to(suggested: f64, other: f64) -> f64 {
    (suggested - other) / suggested
}

/// Root mean square of `|x|` over the samples.
pub fn rms<const N: usize>(xs: &[[f64; N]]) -> f64 {
    (integral_of_square(xs, 1.0) / xs.len().max(1) as f64).sqrt()
}

/// One bin of a two-sided power spectrum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bin {
    /// Hz; negative and positive frequencies both.
    pub frequency: f64,
    /// `|X_k|^2 / N^2` of the DFT `X_k = sum x_n e^(-2 pi i k n / N)`: a
    /// sinusoid of amplitude A on a bin puts A^2/4 at each of +-f.
    pub power: f64,
}

/// Power of the DFT bin `k` of `x`: `|X_k|^2 / N^2`.
fn bin_power(x: &[f64], k: i64) -> f64 {
    let w = -2.0 * std::f64::consts::PI * k as f64 / x.len() as f64;
    let (re, im) = x.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, v)| {
        let (s, c) = (w * j as f64).sin_cos();
        (re + v * c, im + v * s)
    });
    (re * re + im * im) / (x.len() * x.len()) as f64
}

/// The two-sided power spectrum (2SPS) of `x` sampled at `fs`, on the DFT
/// bins `k fs / N` for |k fs / N| <= `f_max` only. Each bin is the DFT sum
/// itself, the same number an FFT gives on that bin; evaluating only the few
/// bins shown costs O(N K) instead of O(N log N) for all N.
pub fn two_sided_power_spectrum(x: &[f64], fs: f64, f_max: f64) -> Vec<Bin> {
    let df = fs / x.len() as f64;
    let k_max = (f_max / df + 1e-9).floor() as i64;
    (-k_max..=k_max)
        .map(|k| Bin {
            frequency: k as f64 * df,
            power: bin_power(x, k),
        })
        .collect()
}

/// Power of `x` in the DFT bin nearest `f`, both sides summed.
pub fn power_at(x: &[f64], fs: f64, f: f64) -> f64 {
    let k = (f.abs() * x.len() as f64 / fs).round() as i64;
    if k == 0 {
        bin_power(x, 0)
    } else {
        bin_power(x, k) + bin_power(x, -k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn swing_of_a_ramp_and_a_step() {
        let ramp: Vec<[f64; 6]> = (0..100).map(|i| [i as f64; 6]).collect();
        assert_eq!(control_swing(&ramp, 25), [24.0; 6]);
        let mut step = vec![[0.0; 6]; 50];
        step[30][2] = 5.0;
        assert_eq!(control_swing(&step, 25)[2], 5.0);
        assert_eq!(control_swing(&step, 25)[0], 0.0);
    }

    #[test]
    fn integral_of_a_constant() {
        let xs = vec![[3.0, 4.0]; 1000];
        assert!((integral_of_square(&xs, 1e-3) - 25.0).abs() < 1e-12);
        assert!((relative_to(0.732, 16.3439) - (-21.327)).abs() < 1e-3);
    }
    #[test]
    fn spectrum_of_a_sinusoid_on_a_bin_and_parseval() {
        // 10 s at 1 kHz: 0.2 Hz falls on bin 2.
        let (fs, n) = (1000.0, 10_000);
        let x: Vec<f64> = (0..n)
            .map(|j| 3.0 * (2.0 * std::f64::consts::PI * 0.2 * j as f64 / fs + 0.7).sin() + 0.5)
            .collect();
        let s = two_sided_power_spectrum(&x, fs, 1.0);
        assert_eq!(s.len(), 21);
        let at = |f: f64| {
            s.iter()
                .find(|b| (b.frequency - f).abs() < 1e-9)
                .unwrap()
                .power
        };
        assert!((at(0.2) - 9.0 / 4.0).abs() < 1e-9);
        assert!((at(-0.2) - 9.0 / 4.0).abs() < 1e-9);
        assert!((at(0.0) - 0.25).abs() < 1e-9);
        assert!(at(0.3) < 1e-18);
        // Parseval: all the power is in the bins shown; it equals the mean square.
        let total: f64 = s.iter().map(|b| b.power).sum();
        let mean_square = x.iter().map(|v| v * v).sum::<f64>() / n as f64;
        assert!((total - mean_square).abs() < 1e-9);
        assert!((power_at(&x, fs, 0.2) - 4.5).abs() < 1e-9);
        // The DC bin is one bin, not two sides.
        assert!((power_at(&x, fs, 0.0) - 0.25).abs() < 1e-9);
    }

    #[test]
    fn rms_of_a_constant_vector() {
        assert!((rms(&[[3.0, 4.0]; 10]) - 5.0).abs() < 1e-12);
    }
}
