//! Figures of merit of section 5.3.3 (Tables 6-8, NOTES items 12-13), over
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
/// printed, without the square root (NOTES item 12).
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
}
