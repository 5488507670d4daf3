//! Sensor model (section 5.3.3, docs/dissertation.md, note 15): white Gaussian noise on the
//! measured p, q, v, w with noise power = signal power / 10^(SNR/10), the
//! signal power of each channel given as its RMS. Seeded and exactly
//! reproducible (xorshift64* and Box-Muller), its state saved with the FMU.

/// Number of measured channels: p (3), q (4), v (3), w (3).
pub const CHANNELS: usize = 13;

#[derive(Clone, Debug, PartialEq)]
pub struct SensorNoise {
    pub std: [f64; CHANNELS],
    state: u64,
}

impl SensorNoise {
    /// Noise with `snr_db` against the channel RMS values `rms`.
    pub fn new(snr_db: f64, rms: [f64; CHANNELS], seed: u64) -> Self {
        let scale = 10f64.powf(-snr_db / 20.0);
        Self {
            std: rms.map(|r| r * scale),
            // splitmix64 of the seed: any seed, 0 included, gives a good state.
            state: splitmix(seed).max(1),
        }
    }

    pub fn state(&self) -> u64 {
        self.state
    }

    pub fn with_state(mut self, state: u64) -> Self {
        self.state = state.max(1);
        self
    }

    fn next_u64(&mut self) -> u64 {
        let mut x = self.state;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.state = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform on (0, 1].
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// A standard normal sample (Box-Muller, one of the pair).
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// One noise vector for all channels.
    pub fn sample(&mut self) -> [f64; CHANNELS] {
        let mut out = [0.0; CHANNELS];
        for (o, s) in out.iter_mut().zip(self.std) {
            *o = s * self.normal();
        }
        out
    }
}

fn splitmix(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_has_the_requested_power_and_is_reproducible() {
        let rms = [2.0; CHANNELS];
        let mut a = SensorNoise::new(60.0, rms, 7);
        let mut b = SensorNoise::new(60.0, rms, 7);
        let n = 20_000;
        let mut power = [0.0; CHANNELS];
        let mut mean = 0.0;
        for _ in 0..n {
            let (x, y) = (a.sample(), b.sample());
            assert_eq!(x, y);
            for k in 0..CHANNELS {
                power[k] += x[k] * x[k] / n as f64;
            }
            mean += x[0] / n as f64;
        }
        // 60 dB: noise power = 4 / 1e6; the estimate's relative error ~ sqrt(2/n) = 1 %.
        for p in power {
            assert!((p / 4e-6 - 1.0).abs() < 0.05, "power {p}");
        }
        assert!(mean.abs() < 4.0 * 2e-3 / (n as f64).sqrt());
        let mut c = SensorNoise::new(60.0, rms, 8);
        assert_ne!(c.sample(), SensorNoise::new(60.0, rms, 7).sample());
    }

    #[test]
    fn restored_state_continues_the_sequence() {
        let mut a = SensorNoise::new(40.0, [1.0; CHANNELS], 3);
        a.sample();
        let b = SensorNoise::new(40.0, [1.0; CHANNELS], 99).with_state(a.state());
        let mut b = SensorNoise { std: a.std, ..b };
        assert_eq!(a.sample(), b.sample());
    }
}
