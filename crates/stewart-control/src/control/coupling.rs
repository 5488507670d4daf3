//! (4.83): the wrench the loop commands, as six leg forces through the
//! pseudo-inverse of `J^T` on the measured stance.

use super::signals::Measurement;
use nalgebra::{Matrix6, Vector3, Vector6};
use stewart_core::math::rotation;
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::Legs;

/// Iterations an SVD of a 6 x 6 matrix may take (it needs a few dozen).
const SVD_MAX_ITERATIONS: usize = 1000;

/// (4.83): leg forces `f` with `J_T^T f = [F; R tau]` (body torque rotated to
/// the world frame first, docs/dissertation.md, note 6), by the SVD pseudo-inverse; a stance
/// whose Jacobian has lost rank is an error, never NaN forces.
pub fn couple(
    geometry: &Geometry,
    m: &Measurement,
    force: &Vector3<f64>,
    torque_body: &Vector3<f64>,
) -> Result<Vector6<f64>, String> {
    let (_, jt, w) = wrench_map(geometry, m, force, torque_body)?;
    couple_wrench(&jt, &w)
}

/// The legs of the measured stance, `J^T` and the wrench `[F; R tau]` in
/// the world frame.
pub fn wrench_map(
    geometry: &Geometry,
    m: &Measurement,
    force: &Vector3<f64>,
    torque_body: &Vector3<f64>,
) -> Result<(Legs, Matrix6<f64>, Vector6<f64>), String> {
    let (top, base) = m.stance();
    let legs = Legs::new(geometry, &top, &base);
    let jt: Matrix6<f64> = legs.jacobian_top().transpose();
    let tw = rotation(&top.q) * torque_body;
    let w = Vector6::new(force.x, force.y, force.z, tw.x, tw.y, tw.z);
    if !jt.iter().all(|x| x.is_finite()) {
        return Err(format!(
            "the Jacobian of the measured stance is not finite (p = {:?}, base p = {:?})",
            m.p.as_slice(),
            m.base.p.as_slice()
        ));
    }
    Ok((legs, jt, w))
}

/// Largest `|J^T|_F |J^-T|_F` (an upper bound of the 2-norm condition
/// number) for which (4.83) is solved by LU: far below the rank threshold
/// of the SVD path (1e9), so LU then gives the pseudo-inverse's solution.
const LU_CONDITION_BOUND: f64 = 1e7;

/// (4.83) for a given `J^T` and wrench: by LU when the stance is certified
/// well conditioned (every stance of a working platform), else by the SVD
/// with its rank check.
pub fn couple_wrench(jt: &Matrix6<f64>, w: &Vector6<f64>) -> Result<Vector6<f64>, String> {
    let lu = jt.lu();
    if let (Some(inverse), Some(f)) = (lu.try_inverse(), lu.solve(w)) {
        if jt.norm() * inverse.norm() < LU_CONDITION_BOUND && f.iter().all(|x| x.is_finite()) {
            return Ok(f);
        }
    }
    couple_by_svd(jt, w)
}

/// (4.83) by the SVD pseudo-inverse, refusing a stance of rank < 6.
fn couple_by_svd(jt: &Matrix6<f64>, w: &Vector6<f64>) -> Result<Vector6<f64>, String> {
    // Bounded iterations: nalgebra's plain svd() iterates until convergence.
    let svd = jt
        .try_svd(true, true, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or("the SVD of J^T did not converge")?;
    let (smax, smin) = (svd.singular_values.max(), svd.singular_values.min());
    if smin.is_nan() || smin <= 1e-9 * smax {
        return Err(format!(
            "singular stance: J^T has rank < 6 (sigma_min/sigma_max = {:.2e}); no leg forces produce the commanded wrench",
            smin / smax
        ));
    }
    svd.solve(w, 1e-12 * smax)
        .map_err(|e| format!("pseudo-inverse of J^T failed: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use std::f64::consts::PI;
    use stewart_core::math::{quat_mul, Quat};
    use stewart_core::physics::kinematics::{Pose, Twist};

    #[test]
    fn coupling_reproduces_the_wrench() {
        let m = Measurement {
            q: stewart_core::math::quat_from_euler(&Vector3::new(0.1, -0.05, 0.2)),
            ..Measurement::at_rest(0.18)
        };
        let (f, t) = (
            Vector3::new(1.0, -2.0, 13.4),
            Vector3::new(0.01, 0.02, -0.03),
        );
        let legs = couple(&Geometry::table2(), &m, &f, &t).unwrap();
        let l = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        let (fw, tw) = l.wrench_on_top(&legs);
        assert!((fw - f).norm() < 1e-9 && (tw - rotation(&m.q) * t).norm() < 1e-9);
    }

    /// A measurement `age` old maps the wrench through the stance moved
    /// forward by it: the top with its body-frame rate, the deck with its
    /// world-frame rate, against fine RK4 of `q' = q [0, w] / 2` and `q' =
    /// [0, w_B] q_B / 2`; the leg forces reproduce the wrench on that
    /// stance, and not on the measured one.
    #[test]
    fn an_aged_measurement_is_coupled_on_the_stance_moved_forward_by_its_age() {
        use stewart_core::math::{quat_derivative, quat_from_euler};
        let age = 0.04;
        let m = Measurement {
            p: Vector3::new(0.01, -0.02, 0.18),
            v: Vector3::new(0.05, 0.02, -0.03),
            q: quat_from_euler(&Vector3::new(0.1, -0.05, 0.2)),
            w: Vector3::new(0.4, -0.3, 0.2),
            base: Pose {
                p: Vector3::new(0.0, 0.01, 0.02),
                q: quat_from_euler(&Vector3::new(-0.05, 0.08, 0.1)),
            },
            base_twist: Twist {
                v: Vector3::new(-0.02, 0.04, 0.01),
                w: Vector3::new(-0.2, 0.3, 0.5),
            },
            age,
            ..Measurement::at_rest(0.18)
        };
        let rk4 = |q0: Quat, rate: &dyn Fn(&Quat) -> Quat| {
            let (n, mut q) = (1000, q0);
            let dt = age / n as f64;
            for _ in 0..n {
                let k1 = rate(&q);
                let k2 = rate(&(q + k1 * (dt / 2.0)));
                let k3 = rate(&(q + k2 * (dt / 2.0)));
                let k4 = rate(&(q + k3 * dt));
                q += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            }
            q
        };
        let top = rk4(m.q, &|q| quat_derivative(q, &m.w));
        let world = |q: &Quat| {
            let w = m.base_twist.w;
            quat_mul(&nalgebra::Vector4::new(0.0, w.x, w.y, w.z), q) * 0.5
        };
        let base = rk4(m.base.q, &world);
        let (t, b) = m.stance();
        assert!((t.q - top).norm() < 1e-12 && (b.q - base).norm() < 1e-12);
        assert_eq!(t.p, m.p + m.v * age);
        assert_eq!(b.p, m.base.p + m.base_twist.v * age);

        let (f, tau) = (
            Vector3::new(1.0, -2.0, 13.4),
            Vector3::new(0.01, 0.02, -0.03),
        );
        let legs = couple(&Geometry::table2(), &m, &f, &tau).unwrap();
        let (fw, tw) = Legs::new(&Geometry::table2(), &t, &b).wrench_on_top(&legs);
        assert!((fw - f).norm() < 1e-9 && (tw - rotation(&t.q) * tau).norm() < 1e-9);
        let measured = Legs::new(&Geometry::table2(), &Pose { p: m.p, q: m.q }, &m.base);
        assert!((measured.wrench_on_top(&legs).0 - f).norm() > 1e-3);
    }

    /// The LU path of (4.83) gives the SVD pseudo-inverse's forces on
    /// well-conditioned stances, and hands a nearly singular one to the SVD
    /// (whose rank check then decides).
    #[test]
    fn lu_coupling_equals_the_pseudo_inverse_where_it_is_used() {
        let g = Geometry::table2();
        let w = Vector6::new(1.0, -2.0, 13.4, 0.01, 0.02, -0.03);
        for (rpy, dz) in [
            ((0.0, 0.0, 0.0), 0.0),
            ((0.1, -0.05, 0.2), 0.01),
            ((-0.3, 0.2, -0.4), -0.03),
        ] {
            let m = Measurement {
                p: Vector3::new(0.01, -0.02, 0.18 + dz),
                q: stewart_core::math::quat_from_euler(&Vector3::new(rpy.0, rpy.1, rpy.2)),
                ..Measurement::at_rest(0.18)
            };
            let (_, jt, _) = wrench_map(&g, &m, &Vector3::zeros(), &Vector3::zeros()).unwrap();
            let by_lu = couple_wrench(&jt, &w).unwrap();
            let by_svd = couple_by_svd(&jt, &w).unwrap();
            assert!(
                (by_lu - by_svd).norm() < 1e-12 * by_svd.norm(),
                "{by_lu:?} vs {by_svd:?}"
            );
        }
        // Rank 5 up to 1e-10: beyond the LU bound, refused by the SVD.
        let mut jt = Matrix6::identity();
        jt[(5, 5)] = 1e-10;
        let e = couple_wrench(&jt, &w).unwrap_err();
        assert!(e.contains("singular stance"), "{e}");
        // Badly but not singularly conditioned (1e8): the SVD serves it.
        jt[(5, 5)] = 1e-8;
        let f = couple_wrench(&jt, &w).unwrap();
        assert!((jt * f - w).norm() < 1e-9 * w.norm());
    }

    #[test]
    fn singular_stance_is_an_error() {
        let g = Geometry::new(
            0.2,
            0.2,
            PI / 4.0,
            PI / 4.0,
            stewart_core::physics::geometry::JointLayout::Symmetric,
        );
        let err = couple(
            &g,
            &Measurement::at_rest(0.18),
            &Vector3::new(0.0, 0.0, 13.4),
            &Vector3::zeros(),
        )
        .unwrap_err();
        assert!(err.contains("singular stance"), "{err}");
    }
}
