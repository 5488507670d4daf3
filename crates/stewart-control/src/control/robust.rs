//! The robust design: one gain per axis for a whole envelope of
//! plants (leg friction, payload, actuator lag), not for one friction.
//!
//! Per axis, the gain comes from one LMI problem over several models with a
//! common Lyapunov matrix (multi-model D-stability, as Theorem 4.1's region
//! LMI (4.14) written at every model, with the gain-bound objective of
//! Theorem 4.3's design):
//!
//! - translation, the full second-order axis `m v' = u - d v` augmented as
//!   (4.7), at the nominal point (design friction, no payload) and at the four
//!   corners of the (mass, damping) rectangle. `A` is affine in `(1/m, d/m)`
//!   and `B` in `1/m`, and the rectangle maps onto the quadrilateral with
//!   those four corners, so the common Lyapunov matrix certifies every plant
//!   of the envelope (even one whose friction and payload change in time)
//!   with decay rate `CORNER_DECAY xi`; the nominal plant gets the full `xi`;
//! - rotation, the friction-dominated reduced axis of the friction-aware
//!   design (`eps' = (u - s eps) / (2 d)`) at the nominal friction and at the
//!   envelope's two frictions (`A` and `B` are affine in `1/d`);
//! - both with damping injected before the LMI sees the axis: a velocity
//!   feedback of `INJECTION` times the nominal axis damping. It narrows the
//!   damping spread the common Lyapunov matrix must cover (15x becomes 3.7x)
//!   and damps the modes that the actuator lag would otherwise destabilize.
//!
//! Scheduled resonators (`resonator_range` > 1): written in
//! the rotation form `(s w r, r')` ([`rotation_form`]), the resonant pairs'
//! `A` is affine in `s` (the share of the nominal frequencies) and `B` does
//! not depend on it, so a gain `Y0 + (s - 1) Y1` with the one `Q`, written at
//! both ends of the range, makes every block of the LMI multi-affine in
//! `(1/m, d/m, s)`: negative at the vertices of the product box, it is
//! negative on all of it (`x^T F x` is affine in each parameter alone), for
//! frequencies that move in time as well, since the Lyapunov matrix is
//! common. (In (4.7)'s companion form `(r, r')` the same problem is
//! infeasible already for a range of 1.5: its resonators' energy moves with
//! their frequency, so no common `Q` holds them.)
//!
//! What the LMIs do not contain (the payload's inertia on the rotational
//! axes, the actuator lag, the communication step, Jacobi exchange) is
//! certified on the sampled loop: [`super::sampled`] checks the spectral
//! radius of every axis at every corner of the envelope, lag included,
//! under both exchanges, and initialization refuses a design that fails.

use super::envelope::Envelope;
use super::params::ControllerParams;
use super::region::Region;
use super::time_unit::{
    frequencies_in, full_gain_in_own_time, reduced_gain_in_own_time, time_unit,
};
use super::translational::{
    augmented_axis, balancing, hinf_norm, reduced_axis, rotation_form, AxisDesign, AxisModel,
};
use crate::lmi::{Affine, Problem};
use nalgebra::{DMatrix, DVector};

/// Velocity feedback injected on every axis, as a share of the axis's
/// nominal damping (translation) or of its nominal rotational damping.
pub const INJECTION: [f64; 2] = [0.5, 0.1];

/// Decay rate certified at the envelope's corners, as a share of the
/// region's `xi` (which the nominal plant keeps).
pub const CORNER_DECAY: f64 = 0.35;

/// Decay rate certified everywhere on a scheduled design's box, as a share
/// of the region's `xi` over `resonator_range`: the resonators' lowest
/// frequencies are `1 / range` of the nominal ones, and a decay they
/// cannot reach leaves no common `Q` (with the nominal `xi` kept at the
/// nominal plant the LMIs have no solution already for a range of 1.5; with
/// `CORNER_DECAY` everywhere none for 3).
pub const SCHEDULED_DECAY: f64 = CORNER_DECAY;

/// One model of a multi-model problem, the decay rate it must have and
/// where it is on the schedule (`s - 1`; 0 for a fixed design).
struct Model {
    axis: AxisModel,
    decay: f64,
    schedule: f64,
}

/// A gain row and, for a scheduled design, its slope in `s`.
type Gain = (DVector<f64>, Option<DVector<f64>>);

/// The shares of the nominal resonant frequencies the LMIs are written at:
/// both ends of `[1 / range, range]`, or 1 alone for a fixed design.
pub fn schedule_ends(range: f64) -> Vec<f64> {
    if range > 1.0 {
        vec![1.0 / range, range]
    } else {
        vec![1.0]
    }
}

/// [`solve_scaled`] at the state scaling `t`, and where Clarabel stops
/// short (the gain-bound normalization `Q >= I` conditions the problem by
/// the scale, as in the friction-aware design), at other ones: every
/// scale's answer is a point of the same feasible set.
fn solve(models: &[Model], t: &DMatrix<f64>, input_scale: f64) -> Result<(Gain, f64), String> {
    let mut failures = Vec::new();
    for scale in STATE_SCALES {
        match solve_scaled(models, &(t * scale), input_scale) {
            Ok(k) => return Ok(k),
            Err(e) => failures.push(format!("state scale {scale}: {e}")),
        }
    }
    Err(failures.join("; "))
}

/// State scales [`solve`] tries, in order.
const STATE_SCALES: [f64; 5] = [1.0, 0.3, 0.1, 0.03, 0.01];

/// Multi-model D-stability with the gain-bound objective: one `Q`, one `Y`
/// (`Y0 + schedule Y1` for a scheduled design); at every model `A Q + Q A^T
/// + B Y + Y^T B^T + 2 decay Q < 0`; `Q >= I` and `[[t, Y], [Y^T, I]] >= 0`
/// wherever the schedule is written, minimize `t`; `K = Y Q^-1`. Solved in
/// the state scaling `t` with the input in units of `input_scale`.
fn solve_scaled(
    models: &[Model],
    t: &DMatrix<f64>,
    input_scale: f64,
) -> Result<(Gain, f64), String> {
    let n = models[0].axis.a.nrows();
    let t_inv = DMatrix::from_diagonal(&t.diagonal().map(|x| 1.0 / x));
    let mut p = Problem::new();
    let q = p.symmetric(n).expr();
    let y = p.full(1, n).expr();
    let scheduled = models.iter().any(|m| m.schedule != 0.0);
    let slope = scheduled.then(|| p.full(1, n).expr());
    let y_at = |schedule: f64| match &slope {
        Some(y1) => &y + &y1.scale(schedule),
        None => y.clone(),
    };
    let bound = p.scalar();
    for (i, m) in models.iter().enumerate() {
        let a = &t_inv * &m.axis.a * t;
        let b = &t_inv * &m.axis.b_u * input_scale;
        let g = &q.left(&a) + &y_at(m.schedule).left(&b);
        p.less_than(
            &format!("decay {} (model {})", m.decay, i + 1),
            &(&g.sym() + &q.scale(2.0 * m.decay)),
            1e-9,
        );
    }
    p.greater_than("Q >= I", &(&q - &Affine::identity(n)), 0.0);
    let mut ends: Vec<f64> = models.iter().map(|m| m.schedule).collect();
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    for s in ends {
        let y = y_at(s);
        let gain = Affine::blocks(&[
            vec![bound.times_identity(1), y.clone()],
            vec![y.transpose(), Affine::identity(n)],
        ]);
        p.greater_than(&format!("gain bound (schedule {s})"), &gain, 0.0);
    }
    p.minimize(bound, 1.0);
    let sol = p.solve()?;
    let q_inv = sol
        .value(&q)
        .cholesky()
        .ok_or("Q is not positive definite at the solution")?
        .inverse();
    let to_gain = |y: &Affine| -> DVector<f64> {
        (sol.value(y) * &q_inv * &t_inv * input_scale)
            .row(0)
            .transpose()
    };
    Ok(((to_gain(&y), slope.as_ref().map(to_gain)), sol.solve_time))
}

/// The models of one axis at both ends of the schedule: `axis(plant,
/// harmonics)` for each `(plant, share of xi)` of `plants`, resonant pairs
/// from row `first`, in the rotation form when scheduled.
fn scheduled_models<P: Copy>(
    range: f64,
    (harmonics, first): (&[f64], usize),
    plants: &[(P, f64)],
    xi: f64,
    axis: impl Fn(P, &[f64]) -> AxisModel,
) -> Vec<Model> {
    let mut models = Vec::new();
    for s in schedule_ends(range) {
        let at: Vec<f64> = harmonics.iter().map(|w| w * s).collect();
        for (plant, share) in plants {
            models.push(Model {
                axis: in_form(range, axis(*plant, &at), (&at, first)),
                decay: match range > 1.0 {
                    true => SCHEDULED_DECAY * xi / range,
                    false => share * xi,
                },
                schedule: s - 1.0,
            });
        }
    }
    models
}

/// `axis` in the form its gain acts on: the rotation form when scheduled.
fn in_form(range: f64, axis: AxisModel, (harmonics, first): (&[f64], usize)) -> AxisModel {
    match range > 1.0 {
        true => rotation_form(&axis, first, harmonics),
        false => axis,
    }
}

/// [`balancing`], for the rotation form when scheduled: each pair's first
/// state then takes `1 / w` as the second does.
fn state_scaling(
    range: f64,
    n: usize,
    first: usize,
    harmonics: &[f64],
    centre: f64,
) -> DMatrix<f64> {
    let mut t = balancing(n, first, harmonics, centre);
    if range > 1.0 {
        for (h, w) in harmonics.iter().enumerate() {
            t[(first + 2 * h, first + 2 * h)] *= w.max(1e-3);
        }
    }
    t
}

/// The nominal and corner frictions of the envelope (N s/m).
fn frictions(p: &ControllerParams, e: &Envelope) -> [f64; 3] {
    let f = p.design_friction;
    [f, f * e.friction.0, f * e.friction.1]
}

/// Translation axis with nominal damping `d_unit` per N s/m of leg friction.
pub fn translation(p: &ControllerParams, e: &Envelope, d_unit: f64) -> Result<AxisDesign, String> {
    let region = p.region_translation;
    let tn = time_unit(Region::TABLE3_TRANSLATION, region);
    let harmonics = frequencies_in(&p.harmonics, tn);
    let nominal = p.design_friction * d_unit;
    let injected = INJECTION[0] * nominal;
    let [f_nom, f_lo, f_hi] = frictions(p, e);
    // In the time unit tn: every damping-to-mass ratio tn times larger.
    let axis = |(mass, f): (f64, f64), harmonics: &[f64]| {
        augmented_axis(1.0, 0.0, tn * (f * d_unit + injected), mass, harmonics)
    };
    let heavy = p.mass + e.payload_mass;
    let corner = CORNER_DECAY;
    let plants = [
        ((p.mass, f_nom), 1.0),
        ((p.mass, f_lo), corner),
        ((p.mass, f_hi), corner),
        ((heavy, f_lo), corner),
        ((heavy, f_hi), corner),
    ];
    let range = p.resonator_range;
    let models = scheduled_models(range, (&harmonics, 2), &plants, region.xi * tn, axis);
    let centre = region.centre * tn;
    let t = state_scaling(range, models[0].axis.a.nrows(), 2, &harmonics, centre);
    // The input in units of the force that holds a unit position error at
    // the region's speed against the nominal damping (N per m), in the
    // time unit tn (u~ = tn^2 u).
    let ((k, slope), solve_time) = solve(&models, &t, tn * tn * nominal * region.centre)?;
    let scheduled = p.scheduled_resonators();
    let mut k = full_gain_in_own_time(k, tn, scheduled);
    k[1] -= injected;
    let plant = in_form(
        range,
        augmented_axis(1.0, 0.0, f_nom * d_unit, p.mass, &p.harmonics),
        (&p.harmonics, 2),
    );
    // Not an LMI bound here (the objective is the gain's): the nominal
    // closed loop's H-infinity norm from F_ext to the state, as (4.12)'s mu
    // bounds it for the other designs, by a frequency sweep.
    let closed = &plant.a + &plant.b_u * k.transpose();
    Ok(AxisDesign {
        mu: hinf_norm(&closed, &plant.b_phi),
        poles: plant.closed_loop_poles(&k),
        k,
        solve_time,
        region,
        k_schedule: slope.map(|s| full_gain_in_own_time(s, tn, scheduled)),
    })
}

/// Rotation axis with nominal leg damping `d_unit` per N s/m.
pub fn rotation(p: &ControllerParams, e: &Envelope, d_unit: f64) -> Result<AxisDesign, String> {
    let region = p.region_rotation;
    let tn = time_unit(Region::TABLE3_ROTATION, region);
    let harmonics = frequencies_in(&p.harmonics, tn);
    let l = &p.l2;
    let r2 = l.rho * l.rho;
    let l2_damping = 2.0 * l.a / r2;
    let stiffness = 2.0 * (l.b1 + l.b2) / r2;
    let injected = INJECTION[1] * (l2_damping + p.design_friction * d_unit);
    let damping = |f: f64| l2_damping + f * d_unit + injected;
    let [f_nom, f_lo, f_hi] = frictions(p, e);
    let d_nom = damping(f_nom);
    // eps' = (u - s eps) / (2 d) with u = 2 d_nom u~, in the time unit tn
    // (u~ scaled by tn): gain d_nom / d, stiffness tn s / (2 d_nom).
    let axis = |f: f64, harmonics: &[f64]| {
        reduced_axis(
            d_nom / damping(f),
            tn * stiffness / (2.0 * d_nom),
            harmonics,
        )
    };
    let plants = [(f_nom, 1.0), (f_lo, CORNER_DECAY), (f_hi, CORNER_DECAY)];
    let range = p.resonator_range;
    let models = scheduled_models(range, (&harmonics, 1), &plants, region.xi * tn, axis);
    let n = models[0].axis.a.nrows();
    let t = state_scaling(range, n, 1, &harmonics, region.centre * tn);
    let ((k_reduced, slope), solve_time) = solve(&models, &t, 1.0)?;
    let in_own_time =
        |k: DVector<f64>| reduced_gain_in_own_time(k, tn, p.scheduled_resonators()) * (2.0 * d_nom);
    let k_reduced = in_own_time(k_reduced);
    let nominal = reduced_axis(1.0 / (2.0 * d_nom), stiffness, &p.harmonics);
    let poles = in_form(range, nominal, (&p.harmonics, 1)).closed_loop_poles(&k_reduced);
    // The controller's layout [k_eps, k_w, k_c...]: the rate gain is the
    // injection (which the schedule does not move).
    let layout = |k: &DVector<f64>, rate: f64| {
        DVector::from_iterator(
            k.len() + 1,
            std::iter::once(k[0])
                .chain(std::iter::once(rate))
                .chain(k.iter().skip(1).copied()),
        )
    };
    Ok(AxisDesign {
        mu: f64::NAN,
        poles,
        k: layout(&k_reduced, -injected),
        solve_time,
        region,
        k_schedule: slope.map(|s| layout(&in_own_time(s), 0.0)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::params::passive_damping;
    use stewart_core::physics::kinematics::Pose;

    /// A scheduled design (resonator_range 2) on the translational axes: at
    /// every plant of a grid over the envelope's mass and friction and at
    /// every share of the range (vertices and points between them, which
    /// the LMIs were not written at), the closed loop's poles have decay
    /// at least `SCHEDULED_DECAY xi / range`; the design fixed at sigma_r
    /// does not hold that decay across the range (the check can fail).
    #[test]
    fn a_scheduled_design_holds_its_decay_on_the_whole_box() {
        let range = 2.0;
        let p = ControllerParams {
            resonator_range: range,
            ..ControllerParams::reference()
        };
        let e = p.envelope;
        let home = Pose {
            p: p.p_ref,
            q: p.q_ref,
        };
        let unit = passive_damping(&p.geometry, &home, 1.0);
        let scheduled = p.synthesize().unwrap();
        let fixed = ControllerParams::reference().synthesize().unwrap();
        let decay = SCHEDULED_DECAY * p.region_translation.xi / range;
        let (f_lo, f_hi) = (e.friction.0 * 50.0, e.friction.1 * 50.0);
        let mut worst = f64::NEG_INFINITY;
        let mut worst_fixed = f64::NEG_INFINITY;
        for k in 0..3 {
            for i in 0..=4 {
                let mass = p.mass + e.payload_mass * i as f64 / 4.0;
                for j in 0..=4 {
                    let friction = f_lo + (f_hi - f_lo) * j as f64 / 4.0;
                    for l in 0..=8 {
                        let s = range.powf(l as f64 / 4.0 - 1.0);
                        let harmonics: Vec<f64> = p.harmonics.iter().map(|w| w * s).collect();
                        let axis = augmented_axis(1.0, 0.0, friction * unit[k], mass, &harmonics);
                        let rotated = rotation_form(&axis, 2, &harmonics);
                        let g = scheduled.translation[k].gain_at(s);
                        worst = worst.max(rotated.slowest_closed_loop_pole(&g));
                        let f = &fixed.translation[k].k;
                        worst_fixed = worst_fixed.max(axis.slowest_closed_loop_pole(f));
                    }
                }
            }
        }
        println!(
            "slowest pole over the box: scheduled {worst:.4} (bound -{decay:.4}), fixed at sigma_r {worst_fixed:.4}"
        );
        assert!(worst <= -decay * (1.0 - 1e-6), "{worst} > -{decay}");
        assert!(worst_fixed > -decay, "{worst_fixed}");
    }

    /// The rotation form is the companion form in other coordinates: the
    /// same poles under the gain mapped by the similarity.
    #[test]
    fn the_rotation_form_is_a_similarity() {
        let harmonics = [1.3, 2.6];
        let axis = augmented_axis(1.0, 0.0, 30.0, 1.4, &harmonics);
        let rotated = rotation_form(&axis, 2, &harmonics);
        let k = DVector::from_vec(vec![-400.0, -30.0, 50.0, 300.0, 200.0, 100.0, 60.0]);
        // K acts on x = D^-1 x~: K~ = K D^-1.
        let mut k_rotated = k.clone();
        k_rotated[2] /= harmonics[0];
        k_rotated[4] /= harmonics[1];
        let mut a = axis.closed_loop_poles(&k);
        let mut b = rotated.closed_loop_poles(&k_rotated);
        let key = |z: &nalgebra::Complex<f64>| (z.re, z.im);
        a.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
        b.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).norm() < 1e-8 * (1.0 + x.norm()), "{x} against {y}");
        }
        let r = &rotated.a;
        assert_eq!((r[(2, 3)], r[(3, 2)]), (1.3, -1.3));
    }
}
