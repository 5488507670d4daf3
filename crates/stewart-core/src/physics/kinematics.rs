//! Leg vectors, the Jacobian and the force mapping (eqs. 3.3-3.17).

use super::geometry::Geometry;
use crate::math::{rotation, Quat};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Pose of a rigid body: position in the world frame and attitude quaternion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub p: Vector3<f64>,
    pub q: Quat,
}

/// Velocity of a rigid body: linear and angular, both in the world frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Twist {
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
}

impl Twist {
    pub fn as_vector6(&self) -> Vector6<f64> {
        Vector6::new(self.v.x, self.v.y, self.v.z, self.w.x, self.w.y, self.w.z)
    }
}

/// The six legs at one pose of the top and base platforms.
#[derive(Clone, Debug)]
pub struct Legs {
    /// `R_T T_i`: top joint relative to the top reference point, world frame.
    pub top_arm: [Vector3<f64>; 6],
    /// `R_B B_i`: base joint relative to the deck reference point, world frame.
    pub base_arm: [Vector3<f64>; 6],
    /// Leg lengths `|L_i|`.
    pub length: [f64; 6],
    /// Unit leg directions `n_i` from base joint to top joint (3.5).
    pub dir: [Vector3<f64>; 6],
}

impl Legs {
    /// Leg vectors `L_i = R_T T_i + p_T - (R_B B_i + p_B)` (3.6).
    pub fn new(geom: &Geometry, top: &Pose, base: &Pose) -> Self {
        Self::with_rotations(geom, top.p, &rotation(&top.q), base.p, &rotation(&base.q))
    }

    /// As [`Legs::new`] with the rotation matrices already computed.
    pub fn with_rotations(
        geom: &Geometry,
        p_top: Vector3<f64>,
        r_top: &Matrix3<f64>,
        p_base: Vector3<f64>,
        r_base: &Matrix3<f64>,
    ) -> Self {
        let top_arm = geom.top.map(|t| r_top * t);
        let base_arm = geom.base.map(|b| r_base * b);
        let mut length = [0.0; 6];
        let mut dir = [Vector3::zeros(); 6];
        for i in 0..6 {
            let l = top_arm[i] + p_top - base_arm[i] - p_base;
            length[i] = l.norm();
            dir[i] = l / length[i];
        }
        Self {
            top_arm,
            base_arm,
            length,
            dir,
        }
    }

    /// Top-platform block of (3.4): row i is `[n_i^T, (R_T T_i × n_i)^T]`.
    /// Pairs with the world-frame twist of the top platform (docs/dissertation.md, note 6).
    pub fn jacobian_top(&self) -> Matrix6<f64> {
        Self::block(&self.top_arm, &self.dir)
    }

    /// Base block of (3.4), sign included: row i is `-[n_i^T, (R_B B_i × n_i)^T]`.
    pub fn jacobian_base(&self) -> Matrix6<f64> {
        -Self::block(&self.base_arm, &self.dir)
    }

    fn block(arm: &[Vector3<f64>; 6], dir: &[Vector3<f64>; 6]) -> Matrix6<f64> {
        let mut j = Matrix6::zeros();
        for i in 0..6 {
            let m = arm[i].cross(&dir[i]);
            j.fixed_view_mut::<1, 3>(i, 0)
                .copy_from(&dir[i].transpose());
            j.fixed_view_mut::<1, 3>(i, 3).copy_from(&m.transpose());
        }
        j
    }

    /// Leg extension rates `l_dot = J [v_T; w_T; v_B; w_B]` (3.12).
    pub fn rates(&self, top: &Twist, base: &Twist) -> Vector6<f64> {
        let mut r = Vector6::zeros();
        for i in 0..6 {
            let top_joint = top.v + top.w.cross(&self.top_arm[i]);
            let base_joint = base.v + base.w.cross(&self.base_arm[i]);
            r[i] = self.dir[i].dot(&(top_joint - base_joint));
        }
        r
    }

    /// World-frame force and torque (about the top reference point) that leg
    /// forces `f` exert on the top platform: `J_T^T f` (3.15).
    pub fn wrench_on_top(&self, f: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for i in 0..6 {
            force += self.dir[i] * f[i];
            torque += self.top_arm[i].cross(&self.dir[i]) * f[i];
        }
        (force, torque)
    }
}

impl Legs {
    /// World-frame force and torque (about the base reference point) that
    /// leg forces `f` exert on the deck: `J_B^T f`, the reaction of (3.15)
    /// at the base joints.
    pub fn wrench_on_base(&self, f: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for i in 0..6 {
            force -= self.dir[i] * f[i];
            torque -= self.base_arm[i].cross(&self.dir[i]) * f[i];
        }
        (force, torque)
    }
}

/// Singular values of the top Jacobian, smallest first: the singularity
/// measure of section 3.2.1 (square roots of the eigenvalues of `J^T J`,
/// cheaper than an SVD and accurate to about 1e-8 of the largest).
/// A non-finite `j`, or an eigen-solver that does not converge in a bounded
/// number of iterations, gives NaN values.
pub fn singular_values(j: &Matrix6<f64>) -> Vector6<f64> {
    const MAX_ITERATIONS: usize = 1000;
    let jtj = j.transpose() * j;
    if !jtj.iter().all(|x| x.is_finite()) {
        return Vector6::repeat(f64::NAN);
    }
    let Some(eigen) = jtj.try_symmetric_eigen(f64::EPSILON, MAX_ITERATIONS) else {
        return Vector6::repeat(f64::NAN);
    };
    let mut s = eigen.eigenvalues.map(|e| e.max(0.0).sqrt());
    s.as_mut_slice().sort_by(f64::total_cmp);
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{quat_from_euler, quat_from_rotation_vector, quat_mul};
    use crate::physics::geometry::{Geometry, JointLayout};
    use std::f64::consts::PI;

    fn top_pose() -> Pose {
        Pose {
            p: Vector3::new(0.01, -0.02, 0.19),
            q: quat_from_euler(&Vector3::new(0.1, -0.15, 0.2)),
        }
    }

    fn base_pose() -> Pose {
        Pose {
            p: Vector3::new(-0.005, 0.003, 0.01),
            q: quat_from_euler(&Vector3::new(-0.05, 0.12, -0.03)),
        }
    }

    /// Massless legs pass their forces through: what they push on the top
    /// they push back on the deck, force and moment about the world origin.
    #[test]
    fn the_deck_feels_the_reaction_of_the_top_platform() {
        let geom = Geometry::new(0.1, 0.12, 0.2, 0.25, JointLayout::Symmetric);
        let (top, base) = (top_pose(), base_pose());
        let legs = Legs::new(&geom, &top, &base);
        let f = Vector6::new(3.0, -1.5, 2.2, 0.7, -4.1, 1.3);
        let (ft, tt) = legs.wrench_on_top(&f);
        let (fb, tb) = legs.wrench_on_base(&f);
        assert!((ft + fb).norm() < 1e-14, "{ft:?} {fb:?}");
        let moment = tt + top.p.cross(&ft) + tb + base.p.cross(&fb);
        assert!(moment.norm() < 1e-14, "{moment:?}");
        // and J_B^T f, the base Jacobian's transpose, is that wrench.
        let w = legs.jacobian_base().transpose() * f;
        assert!((Vector3::new(w[0], w[1], w[2]) - fb).norm() < 1e-14);
        assert!((Vector3::new(w[3], w[4], w[5]) - tb).norm() < 1e-14);
    }

    /// Advance a pose by a world-frame twist over `h`.
    fn advance(pose: &Pose, tw: &Twist, h: f64) -> Pose {
        Pose {
            p: pose.p + tw.v * h,
            q: quat_mul(&quat_from_rotation_vector(&(tw.w * h)), &pose.q),
        }
    }

    #[test]
    fn jacobian_matches_finite_differences_with_moving_base() {
        let g = Geometry::table2();
        let (top, base) = (top_pose(), base_pose());
        let tt = Twist {
            v: Vector3::new(0.1, -0.3, 0.2),
            w: Vector3::new(0.5, 0.2, -0.7),
        };
        let tb = Twist {
            v: Vector3::new(-0.2, 0.1, 0.05),
            w: Vector3::new(-0.3, 0.4, 0.1),
        };
        let legs = Legs::new(&g, &top, &base);
        let h = 1e-6;
        let plus = Legs::new(&g, &advance(&top, &tt, h), &advance(&base, &tb, h));
        let minus = Legs::new(&g, &advance(&top, &tt, -h), &advance(&base, &tb, -h));
        let jac = legs.jacobian_top() * tt.as_vector6() + legs.jacobian_base() * tb.as_vector6();
        let rates = legs.rates(&tt, &tb);
        for i in 0..6 {
            let fd = (plus.length[i] - minus.length[i]) / (2.0 * h);
            assert!(
                (fd - jac[i]).abs() < 1e-8,
                "leg {i}: fd {fd} vs J {}",
                jac[i]
            );
            assert!((rates[i] - jac[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn transpose_jacobian_gives_summed_wrench() {
        let g = Geometry::table2();
        let legs = Legs::new(&g, &top_pose(), &base_pose());
        let f = Vector6::new(3.0, -1.0, 2.5, 0.7, -4.0, 1.2);
        let w = legs.jacobian_top().transpose() * f;
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        let top = top_pose();
        let r = rotation(&top.q);
        for i in 0..6 {
            let joint = top.p + r * g.top[i];
            let leg = joint - (base_pose().p + rotation(&base_pose().q) * g.base[i]);
            let fi = leg.normalize() * f[i];
            force += fi;
            torque += (joint - top.p).cross(&fi);
        }
        let (fw, tw) = legs.wrench_on_top(&f);
        assert!((w.fixed_rows::<3>(0) - force).norm() < 1e-12);
        assert!((w.fixed_rows::<3>(3) - torque).norm() < 1e-12);
        assert!((fw - force).norm() < 1e-12 && (tw - torque).norm() < 1e-12);
    }

    #[test]
    fn symmetric_home_has_equal_legs_and_full_rank() {
        let g = Geometry::table2();
        let home = Pose {
            p: Vector3::new(0.0, 0.0, 0.18),
            q: crate::math::quat_identity(),
        };
        let base = Pose {
            p: Vector3::zeros(),
            q: crate::math::quat_identity(),
        };
        let legs = Legs::new(&g, &home, &base);
        for i in 1..6 {
            assert!((legs.length[i] - legs.length[0]).abs() < 1e-12);
        }
        let j = legs.jacobian_top();
        let s = singular_values(&j);
        assert!(s[0] > 1e-3);
        let mut svd = j.singular_values();
        svd.as_mut_slice().sort_by(f64::total_cmp);
        assert!((s - svd).norm() < 1e-10, "{s} vs {svd}");
    }

    #[test]
    fn equal_platforms_are_singular() {
        // Section 3.2.1, case 2: r_T = r_B and phi_T = phi_B.
        let g = Geometry::new(0.2, 0.2, PI / 4.0, PI / 4.0, JointLayout::Symmetric);
        let home = Pose {
            p: Vector3::new(0.0, 0.0, 0.18),
            q: crate::math::quat_identity(),
        };
        let base = Pose {
            p: Vector3::zeros(),
            q: crate::math::quat_identity(),
        };
        let legs = Legs::new(&g, &home, &base);
        assert!(singular_values(&legs.jacobian_top())[0] < 1e-7);
    }
}
