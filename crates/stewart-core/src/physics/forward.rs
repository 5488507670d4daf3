//! Forward kinematics: the top platform's pose and twist from its six leg
//! lengths and rates and the deck's pose and twist, the inverse of (3.6) and
//! (3.12). The pose is found by Newton's method on the leg-length equations
//! `|R_T T_i + p_T - (R_B B_i + p_B)| = l_i`, each step solving
//! `J_T [dp; dtheta] = l - l(x)` with the top Jacobian of (3.4) (world-frame
//! translation and rotation increments), warm-started from the last
//! estimate. It is refused when it does not converge in a bounded number of
//! iterations or when the stance is near-singular (the legs then do not fix
//! the pose). The twist then solves (3.12) for the top's world twist.

use super::geometry::Geometry;
use super::kinematics::{singular_values, Legs, Pose, Twist};
use crate::math::{quat_from_rotation_vector, quat_mul, rotation};
use nalgebra::{Vector3, Vector6};

/// Newton iterations allowed before the solve is refused.
pub const MAX_ITERATIONS: usize = 25;
/// Largest leg-length residual of a converged solve (m).
pub const LENGTH_TOLERANCE: f64 = 1e-12;
/// Largest condition number of the top Jacobian at which the legs are
/// taken to fix the pose (the plant warns of a near-singular stance at
/// 1e3, see `watch.rs`; well past that, a millimetre of leg fixes
/// nothing).
pub const MAX_CONDITION: f64 = 1e6;

/// Why the legs gave no pose.
#[derive(Clone, Debug, PartialEq)]
pub enum ForwardError {
    /// A leg length or the deck's pose is not finite, or a length is not
    /// positive.
    Input(String),
    /// No convergence within [`MAX_ITERATIONS`]: the largest leg residual
    /// left (m).
    NotConverged { residual: f64 },
    /// The stance is near-singular: the top Jacobian's condition number.
    NearSingular { condition: f64 },
}

impl std::fmt::Display for ForwardError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Input(why) => write!(f, "forward kinematics: {why}"),
            Self::NotConverged { residual } => write!(
                f,
                "forward kinematics did not converge in {MAX_ITERATIONS} Newton iterations (a leg is {residual:.3e} m off): the leg lengths fit no stance near the last one"
            ),
            Self::NearSingular { condition } => write!(
                f,
                "forward kinematics: the stance is near-singular (top Jacobian condition number {condition:.3e}, above {MAX_CONDITION:e}): the leg lengths do not fix the pose"
            ),
        }
    }
}

/// A solved pose, and the Newton iterations it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solved {
    pub pose: Pose,
    pub iterations: usize,
}

fn check_inputs(base: &Pose, lengths: &[f64; 6], guess: &Pose) -> Result<(), ForwardError> {
    if let Some(i) = lengths.iter().position(|l| !(l.is_finite() && *l > 0.0)) {
        return Err(ForwardError::Input(format!(
            "leg {} length {} is not a positive number",
            i + 1,
            lengths[i]
        )));
    }
    let finite = |p: &Pose| p.p.iter().chain(p.q.iter()).all(|x| x.is_finite());
    if !finite(base) || !finite(guess) {
        return Err(ForwardError::Input(
            "the deck's pose or the starting stance is not finite".into(),
        ));
    }
    Ok(())
}

/// The top pose whose legs have `lengths` on the deck at `base`, by Newton
/// from `guess`, to a leg residual of [`LENGTH_TOLERANCE`]. A Newton step
/// that does not reduce the residual is halved (down to a millionth)
/// before it is taken. Lengths read in counts near a singular stance may
/// fit no pose closer than about a count: when Newton does not reach
/// [`LENGTH_TOLERANCE`] (it stalls, runs out of iterations or slides
/// toward a singular stance), the first iterate that fit every leg within
/// `tolerance` is taken, if it is well conditioned; a caller reading counts
/// passes one.
pub fn pose_from_lengths(
    geom: &Geometry,
    base: &Pose,
    lengths: &[f64; 6],
    guess: &Pose,
    tolerance: f64,
) -> Result<Solved, ForwardError> {
    check_inputs(base, lengths, guess)?;
    let tolerance = tolerance.max(LENGTH_TOLERANCE);
    let r_base = rotation(&base.q);
    let residual_at = |top: &Pose| {
        let legs = Legs::with_rotations(geom, top.p, &rotation(&top.q), base.p, &r_base);
        let r = Vector6::from_fn(|i, _| lengths[i] - legs.length[i]);
        (legs, r)
    };
    let mut top = Pose {
        p: guess.p,
        q: guess.q.normalize(),
    };
    let (mut legs, mut residual) = residual_at(&top);
    let mut stalled = false;
    // The first iterate within `tolerance`, and the iterations it took.
    let mut fallback: Option<(Pose, Legs, usize)> = None;
    let fall_back = |fallback: Option<(Pose, Legs, usize)>, e: ForwardError| match fallback {
        Some((pose, legs, iterations)) if check_conditioning(&legs).is_ok() => {
            Ok(Solved { pose, iterations })
        }
        _ => Err(e),
    };
    for iteration in 0..=MAX_ITERATIONS {
        let largest = residual.amax();
        if !largest.is_finite() {
            break;
        }
        if largest <= LENGTH_TOLERANCE {
            return match check_conditioning(&legs) {
                Ok(()) => Ok(Solved {
                    pose: top,
                    iterations: iteration,
                }),
                Err(e) => fall_back(fallback, e),
            };
        }
        if largest <= tolerance && fallback.is_none() {
            fallback = Some((top, legs.clone(), iteration));
        }
        if stalled || iteration == MAX_ITERATIONS {
            return fall_back(fallback, ForwardError::NotConverged { residual: largest });
        }
        let Some(step) = legs.jacobian_top().lu().solve(&residual) else {
            let e = check_conditioning(&legs)
                .err()
                .unwrap_or(ForwardError::NotConverged { residual: largest });
            return fall_back(fallback, e);
        };
        let mut share = 1.0;
        loop {
            let moved = stepped(&top, &(step * share));
            let (l, r) = residual_at(&moved);
            if r.norm() < residual.norm() {
                (top, legs, residual) = (moved, l, r);
                break;
            }
            share *= 0.5;
            if share < 1e-6 {
                stalled = true;
                break;
            }
        }
    }
    fall_back(
        fallback,
        ForwardError::NotConverged {
            residual: f64::INFINITY,
        },
    )
}

/// `top` moved by `step` = [dp; dtheta] (world-frame translation and rotation).
fn stepped(top: &Pose, step: &Vector6<f64>) -> Pose {
    let turn = quat_from_rotation_vector(&step.fixed_rows::<3>(3).into_owned());
    Pose {
        p: top.p + step.fixed_rows::<3>(0),
        q: quat_mul(&turn, &top.q).normalize(),
    }
}

fn check_conditioning(legs: &Legs) -> Result<(), ForwardError> {
    let s = singular_values(&legs.jacobian_top());
    let condition = if s[0] > 0.0 {
        s[5] / s[0]
    } else {
        f64::INFINITY
    };
    if condition.is_finite() && condition <= MAX_CONDITION {
        Ok(())
    } else {
        Err(ForwardError::NearSingular { condition })
    }
}

/// The top's world twist whose legs extend at `rates` (3.12) at the stance
/// (`top`, `base`), the deck moving with `base_twist`.
pub fn twist_from_rates(
    geom: &Geometry,
    top: &Pose,
    base: &Pose,
    base_twist: &Twist,
    rates: &[f64; 6],
) -> Result<Twist, ForwardError> {
    let legs = Legs::new(geom, top, base);
    let deck_part = legs.jacobian_base() * base_twist.as_vector6();
    let relative = Vector6::from_fn(|i, _| rates[i]) - deck_part;
    let t = legs
        .jacobian_top()
        .lu()
        .solve(&relative)
        .filter(|t| t.iter().all(|x| x.is_finite()))
        .ok_or(ForwardError::NearSingular {
            condition: f64::INFINITY,
        })?;
    Ok(Twist {
        v: Vector3::new(t[0], t[1], t[2]),
        w: Vector3::new(t[3], t[4], t[5]),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{quat_from_euler, quat_identity};
    use crate::physics::geometry::JointLayout;

    /// The reference plant's platforms (radii 0.125 and 0.2 m).
    fn geometry() -> Geometry {
        use std::f64::consts::PI;
        Geometry::new(0.125, 0.2, PI / 2.0, PI / 4.0, JointLayout::Symmetric)
    }

    /// A reproducible stream in [-1, 1) (xorshift64*).
    fn uniform(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        let x = state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (x as f64 / (1u64 << 53) as f64) - 1.0
    }

    fn random_pose(s: &mut u64, centre: Vector3<f64>, reach: f64, tilt: f64) -> Pose {
        Pose {
            p: centre + Vector3::new(uniform(s), uniform(s), uniform(s)) * reach,
            q: quat_from_euler(&(Vector3::new(uniform(s), uniform(s), uniform(s)) * tilt)),
        }
    }

    #[test]
    fn the_legs_of_random_poses_give_the_poses_back_within_1e_10_m() {
        let g = geometry();
        let mut s = 0x1234_5678_9abc_def1;
        let mut worst = (0.0f64, 0usize);
        for _ in 0..2000 {
            let base = random_pose(&mut s, Vector3::zeros(), 0.5, 0.3);
            let offset = random_pose(&mut s, Vector3::new(0.0, 0.0, 0.18), 0.03, 0.15);
            let top = Pose {
                p: base.p + rotation(&base.q) * offset.p,
                q: quat_mul(&base.q, &offset.q),
            };
            let lengths = Legs::new(&g, &top, &base).length;
            // Warm start from the home stance on this deck, a step away.
            let guess = Pose {
                p: base.p + rotation(&base.q) * Vector3::new(0.0, 0.0, 0.18),
                q: base.q,
            };
            let got = pose_from_lengths(&g, &base, &lengths, &guess, 0.0).unwrap();
            // The same rotation: q and -q alike.
            let dq = (got.pose.q - top.q).norm().min((got.pose.q + top.q).norm());
            let error = (got.pose.p - top.p).norm().max(dq * 0.25);
            worst = (worst.0.max(error), worst.1.max(got.iterations));
        }
        assert!(worst.0 < 1e-10, "worst pose error {:e} m", worst.0);
        assert!(worst.1 <= 8, "at most {} iterations", worst.1);
    }

    #[test]
    fn a_warm_start_at_the_answer_takes_no_iteration() {
        let g = geometry();
        let base = Pose {
            p: Vector3::zeros(),
            q: quat_identity(),
        };
        let top = Pose {
            p: Vector3::new(0.004, -0.002, 0.187),
            q: quat_from_euler(&Vector3::new(0.02, -0.01, 0.03)),
        };
        let lengths = Legs::new(&g, &top, &base).length;
        let got = pose_from_lengths(&g, &base, &lengths, &top, 0.0).unwrap();
        assert_eq!(got.iterations, 0);
    }

    #[test]
    fn lengths_that_fit_no_stance_and_singular_stances_are_refused() {
        let g = geometry();
        let base = Pose {
            p: Vector3::zeros(),
            q: quat_identity(),
        };
        let home = Pose {
            p: Vector3::new(0.0, 0.0, 0.19),
            q: quat_identity(),
        };
        // One leg far longer than the others can follow: no stance.
        let mut lengths = Legs::new(&g, &home, &base).length;
        lengths[0] += 1.0;
        let e = pose_from_lengths(&g, &base, &lengths, &home, 0.0).unwrap_err();
        let refused = matches!(
            e,
            ForwardError::NotConverged { .. } | ForwardError::NearSingular { .. }
        );
        assert!(refused, "{e}");
        // The top in the base plane with equal radii: every leg lies in the
        // plane, the Jacobian loses rank.
        let flat = Geometry::new(0.2, 0.2, 0.4, 0.8, JointLayout::Symmetric);
        let level = Pose {
            p: Vector3::zeros(),
            q: quat_identity(),
        };
        let lengths = Legs::new(&flat, &level, &base).length;
        let e = pose_from_lengths(&flat, &base, &lengths, &level, 0.0).unwrap_err();
        assert!(matches!(e, ForwardError::NearSingular { .. }), "{e}");
        let e = pose_from_lengths(&g, &base, &[0.2, 0.2, -0.1, 0.2, 0.2, 0.2], &home, 0.0);
        assert!(matches!(e, Err(ForwardError::Input(_))));
        let e = pose_from_lengths(&g, &base, &[f64::NAN; 6], &home, 0.0);
        assert!(matches!(e, Err(ForwardError::Input(_))));
    }

    #[test]
    fn the_twist_from_leg_rates_inverts_the_rates_of_a_twist() {
        let g = geometry();
        let mut s = 99;
        for _ in 0..200 {
            let base = random_pose(&mut s, Vector3::zeros(), 0.5, 0.3);
            let top = Pose {
                p: base.p + rotation(&base.q) * Vector3::new(0.01, 0.0, 0.19),
                q: quat_mul(&base.q, &quat_from_euler(&Vector3::new(0.05, 0.0, 0.1))),
            };
            let twist = |s: &mut u64| Twist {
                v: Vector3::new(uniform(s), uniform(s), uniform(s)) * 0.2,
                w: Vector3::new(uniform(s), uniform(s), uniform(s)) * 0.5,
            };
            let (t_top, t_base) = (twist(&mut s), twist(&mut s));
            let rates: [f64; 6] = Legs::new(&g, &top, &base).rates(&t_top, &t_base).into();
            let got = twist_from_rates(&g, &top, &base, &t_base, &rates).unwrap();
            assert!((got.v - t_top.v).norm() < 1e-12 && (got.w - t_top.w).norm() < 1e-12);
        }
    }
}
