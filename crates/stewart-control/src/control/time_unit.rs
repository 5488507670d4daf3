//! Designs solved in their own time unit. A platform of another size than
//! Table 2's has pole regions `1 / tn` times Table 3's (`tn` = Table 3's
//! region centre over the design's): its LMIs are solved with time run
//! `tn` times faster (`t' = t / tn`), where they are Table 3's and as well
//! conditioned as for the lab platform, and the gains are brought back to
//! the platform's own time here. `tn = 1` (every platform the size of
//! Table 2's) changes nothing.
//!
//! In the time unit `tn` every rate is `tn` times larger: the resonant
//! frequencies, the regions' bounds and every damping-to-inertia ratio of
//! the design model. Every design (friction-aware, robust, translation and
//! rotation) takes `tn` and its scalings from this module.

use super::region::Region;
use super::translational::AxisDesign;
use nalgebra::DVector;

/// The time unit of a design on `region` whose unscaled counterpart is
/// `table3` (Table 3's region for the same loop).
pub fn time_unit(table3: Region, region: Region) -> f64 {
    table3.centre / region.centre
}

/// A region for time run `tn` times faster: every bound times `tn`.
pub fn faster(r: Region, tn: f64) -> Region {
    Region {
        radius: r.radius * tn,
        centre: r.centre * tn,
        xi: r.xi * tn,
    }
}

/// Frequencies (rad/s) in the time unit `tn`.
pub fn frequencies_in(harmonics: &[f64], tn: f64) -> Vec<f64> {
    harmonics.iter().map(|w| w * tn).collect()
}

/// The second-order axis `[p, v, resonant..., z]` (the robust translation's)
/// solved in the time unit `tn`, in its own time. With `t' = t / tn` the axis
/// keeps its form for `v~ = tn v`, each resonant pair `(x1, x2) -> (x1 /
/// tn^2, x2 / tn)`, the integral `z / tn` and the force `u~ = tn^2 u`: `K =
/// K~ S / tn^2` with `S = diag(1, tn, 1/tn^2, 1/tn, ..., 1/tn)`. In the
/// rotation form (`rotation_form`) both states of a pair scale as `1 / tn`
/// (`w~ r~ = tn w r / tn^2`).
pub fn full_gain_in_own_time(k: DVector<f64>, tn: f64, rotation_form: bool) -> DVector<f64> {
    let n = k.len();
    DVector::from_fn(n, |i, _| {
        let s = match i {
            0 => 1.0,
            1 => tn,
            _ if i == n - 1 => 1.0 / tn,
            _ if i % 2 == 0 && !rotation_form => 1.0 / (tn * tn),
            _ => 1.0 / tn,
        };
        k[i] * s / (tn * tn)
    })
}

/// The reduced axis `[y, resonant..., z]` (every friction-aware design's and
/// the robust rotation's) solved in the time unit `tn`, in its own time: the
/// reduced model `y' = g u` with resonators `x1' = x2, x2' = -w^2 x1 - y` and
/// integrator `z' = -y` is the normalized one for `u~ = tn u`, `x1~ = x1 /
/// tn^2`, `x2~ = x2 / tn`, `z~ = z / tn`, so `K = K~ diag(1, 1/tn^2, 1/tn,
/// ..., 1/tn) / tn` (in the rotation form both states of a pair `1 / tn`).
pub fn reduced_gain_in_own_time(k: DVector<f64>, tn: f64, rotation_form: bool) -> DVector<f64> {
    let n = k.len();
    DVector::from_fn(n, |i, _| {
        let s = match i {
            0 => 1.0,
            _ if i == n - 1 => 1.0 / tn,
            _ if i % 2 == 1 && !rotation_form => 1.0 / (tn * tn),
            _ => 1.0 / tn,
        };
        k[i] * s / tn
    })
}

/// A reduced-model design (fixed resonators) solved in the time unit `tn`,
/// in its own time: the gain by [`reduced_gain_in_own_time`], the poles
/// divided by `tn`, the disturbance gain mu multiplied by it.
pub fn reduced_design_in_own_time(mut d: AxisDesign, tn: f64) -> AxisDesign {
    if tn == 1.0 {
        return d;
    }
    d.k = reduced_gain_in_own_time(d.k, tn, false);
    for p in &mut d.poles {
        *p /= tn;
    }
    d.mu *= tn;
    d.region = faster(d.region, 1.0 / tn);
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::translational::{augmented_axis, reduced_axis, rotation_form, AxisModel};
    use nalgebra::Complex;

    const TN: f64 = 0.37;
    const HARMONICS: [f64; 2] = [1.3, 2.6];

    /// An arbitrary gain of `n` entries (the poles are eigenvalues whatever
    /// their stability, so any gain tests the map).
    fn some_gain(n: usize) -> DVector<f64> {
        DVector::from_fn(n, |i, _| (-1.0f64).powi(i as i32) * (0.7 + 0.31 * i as f64))
    }

    fn sorted(mut z: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
        z.sort_by(|a, b| (a.re, a.im).partial_cmp(&(b.re, b.im)).unwrap());
        z
    }

    /// The loop of `normal` under `k_normal` (time `t' = t / tn`) has the
    /// poles `tn` times those of `own` under the gain brought back.
    fn assert_poles_scale(
        normal: &AxisModel,
        k_normal: &DVector<f64>,
        own: &AxisModel,
        k: &DVector<f64>,
    ) {
        let fast = sorted(normal.closed_loop_poles(k_normal));
        let slow = sorted(own.closed_loop_poles(k).iter().map(|z| z * TN).collect());
        for (a, b) in fast.iter().zip(&slow) {
            assert!(
                (a - b).norm() < 1e-9 * (1.0 + a.norm()),
                "{fast:?} vs {slow:?}"
            );
        }
    }

    #[test]
    fn a_reduced_gain_brought_back_keeps_the_loop_it_was_solved_for() {
        let (gain, stiffness) = (0.8, 0.3);
        let fast = frequencies_in(&HARMONICS, TN);
        let normal = reduced_axis(gain, TN * stiffness, &fast);
        let own = reduced_axis(gain, stiffness, &HARMONICS);
        let k_normal = some_gain(normal.a.nrows());
        let k = reduced_gain_in_own_time(k_normal.clone(), TN, false);
        assert_poles_scale(&normal, &k_normal, &own, &k);
        let normal_r = rotation_form(&normal, 1, &fast);
        let own_r = rotation_form(&own, 1, &HARMONICS);
        let k_r = reduced_gain_in_own_time(k_normal.clone(), TN, true);
        assert_poles_scale(&normal_r, &k_normal, &own_r, &k_r);
    }

    #[test]
    fn a_full_gain_brought_back_keeps_the_loop_it_was_solved_for() {
        let (mass, damping) = (1.36, 4.2);
        let fast = frequencies_in(&HARMONICS, TN);
        let normal = augmented_axis(1.0, 0.0, TN * damping, mass, &fast);
        let own = augmented_axis(1.0, 0.0, damping, mass, &HARMONICS);
        let k_normal = some_gain(normal.a.nrows());
        let k = full_gain_in_own_time(k_normal.clone(), TN, false);
        assert_poles_scale(&normal, &k_normal, &own, &k);
        let normal_r = rotation_form(&normal, 2, &fast);
        let own_r = rotation_form(&own, 2, &HARMONICS);
        let k_r = full_gain_in_own_time(k_normal.clone(), TN, true);
        assert_poles_scale(&normal_r, &k_normal, &own_r, &k_r);
    }

    #[test]
    fn a_reduced_design_in_its_own_time_has_its_poles_and_region_slowed() {
        let d = AxisDesign {
            k: some_gain(6),
            poles: vec![Complex::new(-2.0, 1.0)],
            mu: 0.5,
            solve_time: 0.0,
            region: Region::TABLE3_TRANSLATION,
            k_schedule: None,
        };
        let own = reduced_design_in_own_time(d.clone(), TN);
        assert_eq!(own.k, reduced_gain_in_own_time(d.k.clone(), TN, false));
        assert!((own.poles[0] - Complex::new(-2.0, 1.0) / TN).norm() < 1e-12);
        assert!((own.mu - 0.5 * TN).abs() < 1e-15);
        assert!((own.region.centre - d.region.centre / TN).abs() < 1e-12);
        assert_eq!(reduced_design_in_own_time(d.clone(), 1.0).k, d.k);
    }
}
