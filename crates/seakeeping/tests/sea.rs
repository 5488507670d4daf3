//! The generated sea against its spectrum, the vessel's motion against
//! hand-known answers, and the kinematics against finite differences.

use nalgebra::{Rotation3, Vector3, Vector6};
use seakeeping::{FroudeScale, Jonswap, RaoTable, Sea, ShipMotion, ShipState};
use std::f64::consts::PI;

fn record(sea: &Sea, dt: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| sea.elevation(k as f64 * dt)).collect()
}

/// Welch's estimate of the one-sided spectral density (m^2 s/rad) at the
/// frequencies `omegas`, Hann-windowed segments of `len` samples, half
/// overlap, by direct Fourier sums (no FFT needed at these sizes).
fn welch(x: &[f64], dt: f64, len: usize, omegas: &[f64]) -> Vec<f64> {
    let window: Vec<f64> = (0..len)
        .map(|k| 0.5 - 0.5 * (2.0 * PI * k as f64 / len as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let starts: Vec<usize> = (0..)
        .map(|s| s * len / 2)
        .take_while(|s| s + len <= x.len())
        .collect();
    omegas
        .iter()
        .map(|w| {
            let mut sum = 0.0;
            for s in &starts {
                let (mut re, mut im) = (0.0, 0.0);
                for k in 0..len {
                    let (sn, cs) = (w * k as f64 * dt).sin_cos();
                    re += window[k] * x[s + k] * cs;
                    im -= window[k] * x[s + k] * sn;
                }
                sum += re * re + im * im;
            }
            // Two-sided |X|^2 dt / (2 pi sum w^2), doubled for one side.
            2.0 * sum / starts.len() as f64 * dt / (2.0 * PI * power)
        })
        .collect()
}

#[test]
fn an_hour_of_sea_has_its_significant_height_and_its_spectrum() {
    for (hs, tp, gamma, seed) in [
        (2.5, 8.0, 3.3, 1u64),
        (1.0, 11.0, 1.0, 7),
        (4.0, 6.0, 5.0, 99),
    ] {
        let spectrum = Jonswap::new(hs, tp, gamma).unwrap();
        let sea = Sea::irregular(&spectrum, 400, seed).unwrap();
        let dt = 0.25;
        let x = record(&sea, dt, 14_400);
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let m0 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64;
        let measured = 4.0 * m0.sqrt();
        println!("Hs {hs} Tp {tp} gamma {gamma}: record Hs {measured:.4}");
        assert!((measured / hs - 1.0).abs() < 0.03, "Hs {measured} vs {hs}");

        let wp = spectrum.peak_frequency();
        let omegas: Vec<f64> = (0..120).map(|k| wp * (0.5 + k as f64 * 0.025)).collect();
        let psd = welch(&x, dt, 1024, &omegas);
        let peak = omegas[psd
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0];
        // Welch's resolution: 2 pi / (1024 dt) = 0.0245 rad/s, Hann main lobe twice that.
        assert!(
            (peak - wp).abs() < 0.06,
            "peak at {peak} rad/s, Tp gives {wp}"
        );
        // Energy in bands of 0.25 wp around the peak against the target.
        for band in [(0.75, 1.0), (1.0, 1.25), (1.25, 1.75), (1.75, 2.75)] {
            let (lo, hi) = (band.0 * wp, band.1 * wp);
            let dw = 0.025 * wp;
            let est: f64 = omegas
                .iter()
                .zip(&psd)
                .filter(|(w, _)| **w >= lo && **w < hi)
                .map(|(_, s)| s * dw)
                .sum();
            let target: f64 = (0..1000)
                .map(|k| {
                    spectrum.density(lo + (k as f64 + 0.5) * (hi - lo) / 1000.0) * (hi - lo)
                        / 1000.0
                })
                .sum();
            println!("  band {band:?}: {est:.4} vs {target:.4} m^2");
            assert!(
                (est / target - 1.0).abs() < 0.2,
                "band {band:?}: {est} vs {target}"
            );
        }
    }
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    dot(a, b) / (dot(a, a) * dot(b, b)).sqrt()
}

#[test]
fn the_record_does_not_repeat_within_an_hour() {
    let spectrum = Jonswap::new(2.0, 9.0, 3.3).unwrap();
    let sea = Sea::irregular(&spectrum, 300, 5).unwrap();
    let dt = 0.5;
    let x = record(&sea, dt, 7200 + 1200);
    let window = &x[..1200];
    let worst = (120..7200)
        .map(|lag| correlation(window, &x[lag..lag + 1200]))
        .fold(0.0f64, f64::max);
    println!("largest correlation of the first 10 minutes with any later 10 minutes: {worst:.3}");
    assert!(worst < 0.6, "{worst}");
    // The test can fail: frequencies on a grid k dw repeat after 2 pi / dw.
    let mut even = sea.clone();
    let (lo, hi) = spectrum.band();
    let dw = (hi - lo) / 300.0;
    for (k, c) in even.components.iter_mut().enumerate() {
        c.omega = ((lo / dw).round() + k as f64) * dw;
    }
    let period = 2.0 * PI / dw;
    let y = record(&even, period / 1000.0, 2200);
    let repeat = correlation(&y[..1200], &y[1000..2200]);
    assert!(
        repeat > 0.95,
        "even spacing repeats after {period} s: {repeat}"
    );
}

fn regular(amplitude: f64, period: f64, heading: f64, mean_heading: f64) -> (Sea, ShipMotion) {
    let sea = Sea::regular(amplitude, period, 0.3).unwrap();
    let ship = ShipMotion::new(
        &sea,
        &RaoTable::generic_vessel(),
        heading,
        Vector3::zeros(),
        mean_heading,
        FroudeScale::new(1.0).unwrap(),
    )
    .unwrap();
    (sea, ship)
}

#[test]
fn one_regular_wave_gives_the_tables_amplitude_and_phase() {
    let table = RaoTable::generic_vessel();
    let (a, period, heading) = (1.5, 9.0, 150.0);
    let (_, ship) = regular(a, period, heading, 0.0);
    let w = 2.0 * PI / period;
    let h = table.at(w, heading);
    for k in 0..200 {
        let t = k as f64 * 0.37;
        let s = ship.sample(t);
        for (j, hj) in h.iter().enumerate() {
            let expected = a * hj.norm() * (w * t + 0.3 + hj.arg()).cos();
            assert!((s.eta[j] - expected).abs() < 1e-12, "dof {j} at t {t}");
        }
    }
}

/// A wave 70 times longer than the vessel and four times slower than its
/// slowest natural period (roll, 15 s): the hull follows the surface, heave
/// up equals the elevation and the deck tilts with the wave slope.
#[test]
fn a_long_wave_lifts_and_tilts_the_vessel_with_the_surface() {
    let (a, period) = (1.0, 60.0);
    let w = 2.0 * PI / period;
    let k = w * w / seakeeping::GRAVITY;
    // Head seas on a vessel heading east: waves travel west, toward -x.
    let (sea, ship) = regular(a, period, 180.0, PI / 2.0);
    for n in 0..100 {
        let t = n as f64 * 0.5;
        let s = ship.sample(t);
        let eta = sea.elevation(t);
        assert!((-s.eta[2] - eta).abs() < 0.03 * a, "heave at {t}");
        // Surface eta = a cos(w t + k x + phase): slope along x is -a k sin(.).
        let slope = -a * k * (w * t + 0.3).sin();
        assert!(
            (s.eta[4] - slope).abs() < 0.1 * a * k,
            "pitch {} vs slope {slope}",
            s.eta[4]
        );
        assert!(s.eta[3].abs() < 1e-9 && (s.eta[5] - PI / 2.0).abs() < 1e-9);
        // Surge (the orbital motion, about a in deep water) shows in East, not North.
        assert!(s.eta[0].abs() < 1e-9, "north {}", s.eta[0]);
        assert!((s.eta[1] - a * (w * t + 0.3 + PI / 2.0).cos()).abs() < 0.1 * a);
    }
    // Beam seas travelling toward starboard: the surface rises to starboard
    // where its slope along y is positive, and roll (starboard down) is minus it.
    let (_, ship) = regular(a, period, 90.0, 0.0);
    for n in 0..100 {
        let t = n as f64 * 0.5;
        let slope = a * k * (w * t + 0.3).sin();
        let roll = ship.sample(t).eta[3];
        assert!(
            (roll + slope).abs() < 0.1 * a * k,
            "roll {roll} vs -slope {}",
            -slope
        );
    }
}

fn six(v: Vector3<f64>, u: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(v.x, v.y, v.z, u.x, u.y, u.z)
}

/// nu from eta by central differences and the kinematics of Fossen (2.40).
fn nu_by_difference(ship: &ShipMotion, t: f64, h: f64) -> Vector6<f64> {
    let (a, b) = (ship.sample(t - h), ship.sample(t + h));
    let s = ship.sample(t);
    let d = (b.eta - a.eta) / (2.0 * h);
    let r = Rotation3::from_euler_angles(s.eta[3], s.eta[4], s.eta[5]);
    let v = r.transpose() * Vector3::new(d[0], d[1], d[2]);
    let (sf, cf) = s.eta[3].sin_cos();
    let (st, ct) = s.eta[4].sin_cos();
    let w = Vector3::new(
        d[3] - st * d[5],
        cf * d[4] + ct * sf * d[5],
        -sf * d[4] + ct * cf * d[5],
    );
    six(v, w)
}

#[test]
fn body_velocities_and_accelerations_are_the_derivatives_of_the_pose_at_any_scale() {
    let spectrum = Jonswap::new(6.0, 10.0, 3.3).unwrap();
    let sea = Sea::irregular(&spectrum, 200, 3).unwrap();
    for (ratio, heading, mean_heading, ramp) in [
        (1.0, 135.0, 0.4, 0.0),
        (25.0, 60.0, -2.0, 0.0),
        (16.0, 30.0, 1.0, 60.0),
    ] {
        let scale = FroudeScale::new(ratio).unwrap();
        let ship = ShipMotion::new(
            &sea,
            &RaoTable::generic_vessel(),
            heading,
            Vector3::new(100.0, -50.0, 0.0),
            mean_heading,
            scale,
        )
        .unwrap()
        .with_ramp(ramp)
        .unwrap();
        let h = 1e-4 / ratio.sqrt();
        let mut largest = [0.0f64; 2];
        for n in 0..200 {
            let t = 3.0 + n as f64 * 0.71 / ratio.sqrt();
            let s: ShipState = ship.sample(t);
            let nu_fd = nu_by_difference(&ship, t, h);
            let nu_dot_fd = (ship.sample(t + h).nu - ship.sample(t - h).nu) / (2.0 * h);
            let e1 = (s.nu - nu_fd).norm() / s.nu.norm().max(1e-9);
            let e2 = (s.nu_dot - nu_dot_fd).norm() / s.nu_dot.norm().max(1e-9);
            largest = [largest[0].max(e1), largest[1].max(e2)];
        }
        println!(
            "scale 1:{ratio}, ramp {ramp} s: relative error of nu {:.1e}, of nu_dot {:.1e}",
            largest[0], largest[1]
        );
        assert!(largest[0] < 1e-6 && largest[1] < 1e-6, "{largest:?}");
    }
}

#[test]
fn froude_scaling_shrinks_lengths_and_times_and_keeps_angles() {
    let spectrum = Jonswap::new(3.0, 9.0, 3.3).unwrap();
    let sea = Sea::irregular(&spectrum, 200, 11).unwrap();
    let table = RaoTable::generic_vessel();
    let make = |r: f64| {
        ShipMotion::new(
            &sea,
            &table,
            120.0,
            Vector3::zeros(),
            0.0,
            FroudeScale::new(r).unwrap(),
        )
        .unwrap()
    };
    let (full, model) = (make(1.0), make(25.0));
    for t in [0.0, 1.3, 17.0, 250.0] {
        let (f, m) = (full.sample(t * 5.0), model.sample(t));
        for j in 0..3 {
            assert!((m.eta[j] - f.eta[j] / 25.0).abs() < 1e-12);
            assert!((m.eta[j + 3] - f.eta[j + 3]).abs() < 1e-12);
            assert!((m.nu[j] - f.nu[j] / 5.0).abs() < 1e-12);
            assert!((m.nu[j + 3] - f.nu[j + 3] * 5.0).abs() < 1e-12);
        }
        assert!((m.elevation - f.elevation / 25.0).abs() < 1e-12);
    }
    assert_eq!(FroudeScale::new(0.5).unwrap_err().name, "froude_scale");
}

#[test]
fn the_ramp_starts_the_vessel_at_rest_and_reaches_the_full_sea() {
    let spectrum = Jonswap::new(3.0, 9.0, 3.3).unwrap();
    let sea = Sea::irregular(&spectrum, 200, 11).unwrap();
    let make = || {
        ShipMotion::new(
            &sea,
            &RaoTable::generic_vessel(),
            120.0,
            Vector3::zeros(),
            0.3,
            FroudeScale::new(1.0).unwrap(),
        )
        .unwrap()
    };
    let (full, ramped) = (make(), make().with_ramp(30.0).unwrap());
    let s0 = ramped.sample(0.0);
    assert!(s0.nu.norm() == 0.0 && s0.nu_dot.norm() == 0.0 && s0.elevation == 0.0);
    assert!(s0.eta[0] == 0.0 && (s0.eta[5] - 0.3).abs() < 1e-15);
    assert_eq!(full.sample(30.0), ramped.sample(30.0));
    assert!((ramped.sample(15.0).elevation - 0.5 * full.sample(15.0).elevation).abs() < 1e-12);
    assert_eq!(make().with_ramp(-1.0).unwrap_err().name, "ramp_duration");
}
