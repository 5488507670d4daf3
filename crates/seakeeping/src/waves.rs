//! A long-crested sea as a sum of regular wave components.
//!
//! Irregular: the spectrum's band is cut into `n` equal bins and each bin
//! gets one component at a random frequency inside it, with the amplitude
//! sqrt(2 S(w) dw) and a random phase. The random frequencies make the
//! components incommensurate, so the record does not repeat (equally spaced
//! frequencies would repeat after 2 pi / dw, a few minutes). The random
//! numbers come from ChaCha8 seeded with `seed`: the same seed gives the same
//! record on every machine and in every version of this crate.

use crate::spectrum::Jonswap;
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use std::f64::consts::PI;
use stewart_core::params::{check_finite, check_positive, fail, ParamError};

/// Components accepted in one sea.
pub const MAX_COMPONENTS: usize = 10_000;

/// eta(t) = amplitude cos(omega t + phase) at the reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveComponent {
    pub amplitude: f64,
    pub omega: f64,
    pub phase: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sea {
    pub components: Vec<WaveComponent>,
}

/// A uniform number in [0, 1) from the generator's next 53 bits.
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

impl Sea {
    /// An irregular sea of `n` components drawn from `spectrum`.
    pub fn irregular(spectrum: &Jonswap, n: usize, seed: u64) -> Result<Self, ParamError> {
        if n == 0 || n > MAX_COMPONENTS {
            return fail(
                "n_components",
                format!("must be within [1, {MAX_COMPONENTS}], got {n}"),
            );
        }
        let (lo, hi) = spectrum.band();
        let dw = (hi - lo) / n as f64;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let components = (0..n)
            .map(|k| {
                let omega = lo + (k as f64 + uniform(&mut rng)) * dw;
                let phase = 2.0 * PI * uniform(&mut rng);
                let amplitude = (2.0 * spectrum.density(omega) * dw).sqrt();
                WaveComponent {
                    amplitude,
                    omega,
                    phase,
                }
            })
            .collect();
        Ok(Self { components })
    }

    /// One regular wave of `amplitude` (m) and `period` (s).
    pub fn regular(amplitude: f64, period: f64, phase: f64) -> Result<Self, ParamError> {
        check_positive("wave_amplitude", amplitude)?;
        check_positive("wave_period", period)?;
        check_finite("wave_phase", phase)?;
        Ok(Self {
            components: vec![WaveComponent {
                amplitude,
                omega: 2.0 * PI / period,
                phase,
            }],
        })
    }

    /// Wave elevation (m, up) at the reference point at time `t`.
    pub fn elevation(&self, t: f64) -> f64 {
        self.components
            .iter()
            .map(|c| c.amplitude * (c.omega * t + c.phase).cos())
            .sum()
    }

    /// The significant wave height the components carry, 4 sqrt(sum a^2 / 2).
    pub fn significant_height(&self) -> f64 {
        let m0: f64 = self
            .components
            .iter()
            .map(|c| c.amplitude.powi(2) / 2.0)
            .sum();
        4.0 * m0.sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_sea_and_another_seed_another() {
        let s = Jonswap::new(2.0, 9.0, 3.3).unwrap();
        let a = Sea::irregular(&s, 300, 42).unwrap();
        assert_eq!(a, Sea::irregular(&s, 300, 42).unwrap());
        let b = Sea::irregular(&s, 300, 43).unwrap();
        assert!((a.elevation(10.0) - b.elevation(10.0)).abs() > 1e-6);
    }

    #[test]
    fn components_lie_in_their_bins_and_carry_the_spectrum() {
        let s = Jonswap::new(2.0, 9.0, 3.3).unwrap();
        let sea = Sea::irregular(&s, 500, 1).unwrap();
        let (lo, hi) = s.band();
        let dw = (hi - lo) / 500.0;
        for (k, c) in sea.components.iter().enumerate() {
            let bin = lo + k as f64 * dw;
            assert!(c.omega >= bin && c.omega < bin + dw);
            assert!((0.0..2.0 * PI).contains(&c.phase));
        }
        // The band holds all but ~0.1 % of m0; the bin sampling adds less than 1 %.
        let hs = sea.significant_height();
        assert!((hs / 2.0 - 1.0).abs() < 0.01, "Hs {hs}");
    }

    #[test]
    fn bad_counts_and_waves_are_named() {
        let s = Jonswap::new(2.0, 9.0, 3.3).unwrap();
        assert_eq!(Sea::irregular(&s, 0, 1).unwrap_err().name, "n_components");
        assert_eq!(
            Sea::regular(-1.0, 8.0, 0.0).unwrap_err().name,
            "wave_amplitude"
        );
        assert_eq!(Sea::regular(1.0, 0.0, 0.0).unwrap_err().name, "wave_period");
    }
}
