//! The design: from the controller's parameters to its gains (Theorems
//! 4.1 and 4.3; the friction-aware and robust designs of the project).
//! A design is a pure function of [`DesignKey`]; it knows nothing of the
//! loop that runs it ([`super::controller`]) nor of the cache that keeps
//! it ([`super::design_cache`]).

use super::params::{passive_damping, ControllerParams, Design};
use super::region::Region;
use super::rotational::{synthesize_rotational, RotationalSpec};
use super::time_unit::{faster, frequencies_in, reduced_design_in_own_time, time_unit};
use super::translational::{
    balancing, reduced_axis, synthesize_axis, synthesize_robust, AxisDesign, AxisSpec, Objective,
};
use nalgebra::{DVector, Matrix3};
use stewart_core::physics::kinematics::Pose;

/// The longest a design's synthesis may take (s), over all of its LMI
/// solves: the bound README states for an initialization that solves a
/// design. The slowest design of the declared ranges (four harmonics)
/// takes about a third of it on a 2-core machine.
pub const DESIGN_TIME_LIMIT: f64 = 120.0;

/// Every input of [`ControllerParams::synthesize`], as the bits of its
/// numbers in a fixed order: equal keys give equal designs.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct DesignKey(Vec<u64>);

impl DesignKey {
    pub fn of(p: &ControllerParams) -> Self {
        let mut x: Vec<f64> = vec![p.mass, p.design_friction];
        x.extend(p.inertia.iter());
        for joint in p.geometry.top.iter().chain(p.geometry.base.iter()) {
            x.extend(joint.iter());
        }
        x.push(p.harmonics.len() as f64);
        x.extend(&p.harmonics);
        for r in [p.region_translation, p.region_rotation] {
            x.extend([r.radius, r.centre, r.xi]);
        }
        let l2 = p.l2;
        x.extend([l2.rho, l2.a, l2.b1, l2.b2, l2.nu, l2.rho1, l2.rho2]);
        x.extend(p.p_ref.iter());
        x.extend(p.q_ref.iter());
        let e = p.envelope;
        x.push(match p.design {
            Design::Robust => 0.0,
            Design::FrictionAware => 1.0,
        });
        // The synthesis reads these; the payload's offsets and inertia and
        // the lag only enter the sampled certification.
        x.extend([e.friction.0, e.friction.1, e.payload_mass]);
        x.push(p.resonator_range);
        Self(x.iter().map(|v| v.to_bits()).collect())
    }

    /// The key's words (the bits of its numbers).
    pub fn words(&self) -> &[u64] {
        &self.0
    }
}

/// The synthesized gains and what they achieve.
#[derive(Clone, Debug)]
pub struct Gains {
    /// Per axis x, y, z: `u_F,k = K_k [e_p, v, resonant..., integral]`.
    pub translation: [AxisDesign; 3],
    /// Per body axis: `u_tau2,k = K_rt,k [eps, w, resonant..., integral]`.
    pub rotation: [AxisDesign; 3],
    /// Largest mu over the three translational axes.
    pub mu: f64,
    /// Largest real part over all closed-loop poles (the slowest).
    pub slowest_pole: f64,
    pub solve_time: f64,
}

impl ControllerParams {
    /// Synthesizes every gain (Theorems 4.1 and 4.3), checking (4.39),
    /// within [`DESIGN_TIME_LIMIT`]; a design that needs longer is refused
    /// naming the limit and what the work grows with.
    pub fn synthesize(&self) -> Result<Gains, String> {
        crate::lmi::with_time_limit(DESIGN_TIME_LIMIT, || self.synthesize_unbounded()).map_err(|e| {
            if e.contains("time limit") {
                format!(
                    "the design did not finish within its time limit of {DESIGN_TIME_LIMIT} s (its work grows with n_harmonics, here {}, and with a scheduled resonator_range, here {}): {e}",
                    self.harmonics.len(),
                    self.resonator_range
                )
            } else {
                e
            }
        })
    }

    fn synthesize_unbounded(&self) -> Result<Gains, String> {
        let i_m = Matrix3::from_diagonal(&self.inertia);
        self.l2.check(&i_m)?;
        let home = Pose {
            p: self.p_ref,
            q: self.q_ref,
        };
        let damping = passive_damping(&self.geometry, &home, self.design_friction);
        let trans = |k: usize| -> Result<AxisDesign, String> {
            synthesize_axis(&AxisSpec {
                mass: self.mass,
                damping: damping[k],
                harmonics: self.harmonics.clone(),
                region: self.region_translation,
                margin: 1e-9,
            })
            .map_err(|e| format!("translational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
        };
        let rot = |k: usize| -> Result<AxisDesign, String> {
            synthesize_rotational(&RotationalSpec {
                l2: self.l2,
                inertia: self.inertia[k],
                damping: damping[3 + k],
                harmonics: self.harmonics.clone(),
                region: self.region_rotation,
                margin: 1e-9,
            })
            .map_err(|e| format!("rotational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
        };
        let robust = |k: usize| -> Result<(AxisDesign, AxisDesign), String> {
            let unit = passive_damping(&self.geometry, &home, 1.0);
            let axis = ["x", "y", "z"][k];
            Ok((
                super::robust::translation(self, &self.envelope, unit[k])
                    .map_err(|e| format!("robust translational synthesis, axis {axis}: {e}"))?,
                super::robust::rotation(self, &self.envelope, unit[3 + k])
                    .map_err(|e| format!("robust rotational synthesis, axis {axis}: {e}"))?,
            ))
        };
        let (translation, rotation) = if self.design_friction > 0.0 && self.design == Design::Robust
        {
            let [(t0, r0), (t1, r1), (t2, r2)] = [robust(0)?, robust(1)?, robust(2)?];
            ([t0, t1, t2], [r0, r1, r2])
        } else if self.design_friction > 0.0 {
            let t = |k| {
                self.reduced_translation(damping[k]).map_err(|e| {
                    format!("translational synthesis, axis {}: {e}", ["x", "y", "z"][k])
                })
            };
            let r = |k| {
                self.reduced_rotation(damping[3 + k])
                    .map_err(|e| format!("rotational synthesis, axis {}: {e}", ["x", "y", "z"][k]))
            };
            ([t(0)?, t(1)?, t(2)?], [r(0)?, r(1)?, r(2)?])
        } else {
            (
                [trans(0)?, trans(1)?, trans(2)?],
                [rot(0)?, rot(1)?, rot(2)?],
            )
        };
        let all = translation.iter().chain(rotation.iter());
        let slowest_pole = all
            .clone()
            .flat_map(|d| d.poles.iter().map(|p| p.re))
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(Gains {
            mu: translation.iter().map(|d| d.mu).fold(0.0, f64::max),
            slowest_pole,
            solve_time: all.map(|d| d.solve_time).sum(),
            translation,
            rotation,
        })
    }
}

/// Relative spread of the leg friction the friction-aware design is robust to.
pub const FRICTION_SPREAD: f64 = 0.5;

impl ControllerParams {
    /// Friction-aware translation: with leg friction the velocity mode is
    /// fast and well damped (about -d/m), so the design uses the reduced
    /// model `p' = u / d` (d the axis damping of `J^T C J`), robust over
    /// `d (1 +- FRICTION_SPREAD)` with one Lyapunov matrix (Theorem 4.1 at
    /// every vertex, one mu), and feeds back no velocity: the plant's own
    /// damping is used instead of cancelled. The input is normalized by d
    /// for conditioning, and the disk is twice Table 3's so that a gain
    /// spread of 3 fits in it.
    fn reduced_translation(&self, d: f64) -> Result<AxisDesign, String> {
        let tn = time_unit(Region::TABLE3_TRANSLATION, self.region_translation);
        let harmonics = frequencies_in(&self.harmonics, tn);
        let vertices: Vec<_> = VERTICES
            .iter()
            .map(|f| reduced_axis(1.0 / f, 0.0, &harmonics))
            .collect();
        let region = widened(faster(self.region_translation, tn), harmonics.len());
        let t = balancing(vertices[0].a.nrows(), 1, &harmonics, region.centre);
        let design = synthesize_robust(&vertices, &t, &region, 1e-9, Objective::HInfinity)?;
        let mut design = reduced_design_in_own_time(design, tn);
        design.k *= d;
        design.mu /= d; // from F_ext in N, as w = F / d in the normalized model
        Ok(with_zero_rate_gain(design))
    }

    /// Friction-aware rotation: `eps' = w/2` with the fast rate mode
    /// `w = (u - s eps) / d_r`, `s = 2 (b1 + b2)/rho^2`, `d_r = 2a/rho^2 +`
    /// the axis friction, robust over the friction as above (Theorem 4.3
    /// with the gain-bound objective at every vertex).
    fn reduced_rotation(&self, friction: f64) -> Result<AxisDesign, String> {
        let l = &self.l2;
        let r2 = l.rho * l.rho;
        let d_r = 2.0 * l.a / r2 + friction;
        let s = 2.0 * (l.b1 + l.b2) / r2;
        let tn = time_unit(Region::TABLE3_ROTATION, self.region_rotation);
        let harmonics = frequencies_in(&self.harmonics, tn);
        let vertices: Vec<_> = VERTICES
            .iter()
            .map(|f| reduced_axis(1.0 / f, tn * s / (2.0 * d_r), &harmonics))
            .collect();
        let region = widened(faster(self.region_rotation, tn), harmonics.len());
        let t = balancing(vertices[0].a.nrows(), 1, &harmonics, region.centre);
        let design = synthesize_robust(
            &vertices,
            &t,
            &region.shrunk(0.01),
            1e-9,
            Objective::GainBound,
        )?;
        let mut design = reduced_design_in_own_time(design, tn);
        design.k *= 2.0 * d_r;
        Ok(with_zero_rate_gain(design))
    }
}

/// Friction factors of the robust design's vertices (nominal first).
const VERTICES: [f64; 3] = [1.0, 1.0 - FRICTION_SPREAD, 1.0 + FRICTION_SPREAD];

/// The friction-aware designs' region: Table 3's disk scaled by
/// `max(2, n_harmonics)`. Twice the disk fits the pole spread of a gain that
/// varies by 3 over the friction vertices with two resonators; each further
/// resonator adds a pole pair that must fit at every vertex with one
/// Lyapunov matrix, and with the disk only doubled the problem becomes
/// infeasible (Clarabel stops with a numerical error) from three on.
fn widened(r: Region, harmonics: usize) -> Region {
    let f = (harmonics as f64).max(2.0);
    Region {
        radius: f * r.radius,
        centre: f * r.centre,
        xi: r.xi,
    }
}

/// A reduced-model gain `[k_y, k_c...]` in the controller's layout
/// `[k_y, k_rate = 0, k_c...]`.
fn with_zero_rate_gain(mut d: AxisDesign) -> AxisDesign {
    let k = &d.k;
    d.k = DVector::from_iterator(
        k.len() + 1,
        std::iter::once(k[0])
            .chain(std::iter::once(0.0))
            .chain(k.iter().skip(1).copied()),
    );
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A design is bounded in time: under a limit too short for it the
    /// synthesis stops at the limit and is refused naming it and
    /// n_harmonics; an outer limit shorter than the design's own holds.
    #[test]
    fn a_design_that_outlasts_its_time_limit_is_refused_by_name() {
        let p = ControllerParams {
            design_friction: 46.5,
            ..ControllerParams::reference()
        };
        let t = std::time::Instant::now();
        let e = crate::lmi::with_time_limit(0.05, || p.synthesize()).unwrap_err();
        assert!(t.elapsed().as_secs_f64() < 1.0, "{:?}", t.elapsed());
        assert!(
            e.contains("time limit of 120 s")
                && e.contains("n_harmonics, here 2")
                && e.contains("0.05 s ran out"),
            "{e}"
        );
        assert!(p.synthesize().is_ok(), "the limit ends with the call");
    }

    #[test]
    fn dissertation_design_synthesizes_on_every_axis() {
        let p = ControllerParams {
            design_friction: 0.0,
            ..ControllerParams::reference()
        };
        let g = p.synthesize().unwrap();
        println!(
            "dissertation design: mu {:.4}, slowest pole {:.3}, total solve {:.1} ms",
            g.mu,
            g.slowest_pole,
            g.solve_time * 1e3
        );
        assert!(g.slowest_pole < -p.region_rotation.xi.min(p.region_translation.xi));
        // Ideal actuators: x, y and z are the same problem (a direct sum).
        assert!(
            (&g.translation[0].k - &g.translation[2].k).norm() < 1e-6 * g.translation[0].k.norm()
        );
    }

    #[test]
    fn friction_aware_design_is_stable_on_the_full_order_model_over_the_spread() {
        assert_stable_over(
            &ControllerParams::reference(),
            &[0.5, 0.75, 1.0, 1.25, 1.5],
            -1.0,
        );
    }

    /// More resonators than Table 3's two (k sigma_r, k = 1..n): the widened
    /// disk and the rescaled gain-bound problem keep both syntheses solvable
    /// and the poles inside their regions; the full-order loop is stable from
    /// 0.75 to 1.5 times the design friction. Not at 0.5 times: with four
    /// harmonics translation x and y go unstable there (slowest pole +1.7),
    /// with three they slow to -0.17 (docs/controller.md, n_harmonics).
    #[test]
    fn dissertation_design_with_four_harmonics_keeps_its_poles_in_table_3s_regions() {
        let sigma = 0.4 * PI;
        let p = ControllerParams {
            design_friction: 0.0,
            harmonics: (1..=4).map(|k| k as f64 * sigma).collect(),
            ..ControllerParams::reference()
        };
        let g = p.synthesize().unwrap();
        for d in g.translation.iter().chain(g.rotation.iter()) {
            assert_eq!(d.k.len(), 11);
            assert!(
                d.poles.iter().all(|z| d.region.contains(*z)),
                "{:?}",
                d.poles
            );
        }
    }

    #[test]
    fn friction_aware_design_with_three_and_four_harmonics() {
        for n in [3, 4] {
            let sigma = 0.4 * PI;
            let p = ControllerParams {
                harmonics: (1..=n).map(|k| k as f64 * sigma).collect(),
                ..ControllerParams::reference()
            };
            let g = assert_stable_over(&p, &[0.75, 1.0, 1.25, 1.5], -0.5);
            for d in g.translation.iter().chain(g.rotation.iter()) {
                assert_eq!(d.k.len(), 3 + 2 * n);
                assert!(
                    d.poles.iter().all(|z| d.region.contains(*z)),
                    "{n} harmonics: poles {:?} outside {:?}",
                    d.poles,
                    d.region
                );
            }
        }
    }

    /// The full-order loops (velocity state included) with the design's gains
    /// have every pole left of `bound` at each friction factor of `spread`.
    fn assert_stable_over(p: &ControllerParams, spread: &[f64], bound: f64) -> Gains {
        use crate::control::translational::axis_model;
        let p = ControllerParams {
            design: Design::FrictionAware,
            ..p.clone()
        };
        let g = p.synthesize().unwrap();
        let home = Pose {
            p: p.p_ref,
            q: p.q_ref,
        };
        let d = passive_damping(&p.geometry, &home, p.design_friction);
        println!(
            "friction-aware: mu {:.3e}, slowest reduced-model pole {:.3}, solve {:.0} ms",
            g.mu,
            g.slowest_pole,
            g.solve_time * 1e3
        );
        for k in 0..3 {
            for &f in spread {
                // Full order, with the velocity state the design neglected.
                let spec = AxisSpec {
                    mass: p.mass,
                    damping: d[k] * f,
                    harmonics: p.harmonics.clone(),
                    region: p.region_translation,
                    margin: 0.0,
                };
                let m = axis_model(&spec);
                let worst = m.slowest_closed_loop_pole(&g.translation[k].k);
                assert!(
                    worst < bound,
                    "translation axis {k}, friction x{f}: slowest pole {worst}"
                );
                let rs = RotationalSpec {
                    l2: p.l2,
                    inertia: p.inertia[k],
                    damping: d[3 + k] * f,
                    harmonics: p.harmonics.clone(),
                    region: p.region_rotation,
                    margin: 0.0,
                };
                let m = crate::control::rotational::rotational_axis(&rs);
                let worst = m.slowest_closed_loop_pole(&g.rotation[k].k);
                assert!(
                    worst < bound,
                    "rotation axis {k}, friction x{f}: slowest pole {worst}"
                );
            }
        }
        g
    }
}
