//! Joint layout of the Stewart platform (eqs. 3.1-3.2).

use crate::params::{check_positive, fail, ParamError};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// How the second joint of each pair is placed (docs/dissertation.md, note 16).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointLayout {
    /// `lambda_i = lambda_(i-1) + phi`: every pair centred at `i pi / 3` on
    /// both platforms; all six legs equal at home. The project's default.
    Symmetric,
    /// `lambda_i = lambda_(i-1) - phi`, as printed in (3.2).
    AsPrinted,
}

impl JointLayout {
    /// 0 = symmetric, 1 = as printed (the `joint_layout` FMI parameter).
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::Symmetric),
            1 => Some(Self::AsPrinted),
            _ => None,
        }
    }
}

/// Joint positions in the platforms' own frames: `T_i` (top) and `B_i`
/// (base), eq. (3.1).
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    pub top: [Vector3<f64>; 6],
    pub base: [Vector3<f64>; 6],
}

/// Joint angles of (3.2) for one platform with pair gap `phi`.
pub fn joint_angles(phi: f64, layout: JointLayout) -> [f64; 6] {
    let mut a = [0.0; 6];
    for i in 1..=6 {
        a[i - 1] = if i % 2 == 1 {
            i as f64 * PI / 3.0 - phi / 2.0
        } else {
            match layout {
                JointLayout::Symmetric => a[i - 2] + phi,
                JointLayout::AsPrinted => a[i - 2] - phi,
            }
        };
    }
    a
}

fn circle_points(radius: f64, angles: [f64; 6]) -> [Vector3<f64>; 6] {
    angles.map(|a| Vector3::new(radius * a.cos(), radius * a.sin(), 0.0))
}

impl Geometry {
    /// Joints on circles of radius `r_t`, `r_b` with pair gaps `phi_t`, `phi_b` (3.1).
    pub fn new(r_t: f64, r_b: f64, phi_t: f64, phi_b: f64, layout: JointLayout) -> Self {
        Self {
            top: circle_points(r_t, joint_angles(phi_t, layout)),
            base: circle_points(r_b, joint_angles(phi_b, layout)),
        }
    }

    /// [`Geometry::new`] after checking the parameters (named as in the
    /// modelDescriptions): positive radii, pair gaps in [0, 2 pi/3) so that
    /// the pairs do not overlap. Plant and controller build theirs with it.
    pub fn checked(
        r_t: f64,
        r_b: f64,
        phi_t: f64,
        phi_b: f64,
        layout: JointLayout,
    ) -> Result<Self, ParamError> {
        check_positive("r_T", r_t)?;
        check_positive("r_B", r_b)?;
        for (name, phi) in [("phi_T", phi_t), ("phi_B", phi_b)] {
            if !(0.0..2.0 * PI / 3.0).contains(&phi) {
                return fail(name, format!("pair gap must lie in [0, 2 pi/3) rad so that pairs do not overlap, got {phi}"));
            }
        }
        Ok(Self::new(r_t, r_b, phi_t, phi_b, layout))
    }

    /// Table 2 of the dissertation in SI units, symmetric layout.
    pub fn table2() -> Self {
        Self::new(0.125, 0.2, PI / 2.0, PI / 4.0, JointLayout::Symmetric)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_pairs_are_centred_120_degrees_apart() {
        let a = joint_angles(0.5, JointLayout::Symmetric);
        for k in 0..3 {
            let centre = 0.5 * (a[2 * k] + a[2 * k + 1]);
            assert!((centre - (2 * k + 1) as f64 * PI / 3.0).abs() < 1e-12);
            assert!((a[2 * k + 1] - a[2 * k] - 0.5).abs() < 1e-12);
        }
    }

    #[test]
    fn printed_layout_shifts_pairs_by_phi() {
        let a = joint_angles(0.5, JointLayout::AsPrinted);
        let centre = 0.5 * (a[0] + a[1]);
        assert!((centre - (PI / 3.0 - 0.5)).abs() < 1e-12);
    }

    #[test]
    fn joints_lie_on_their_circles() {
        let g = Geometry::table2();
        for i in 0..6 {
            assert!((g.top[i].norm() - 0.125).abs() < 1e-12);
            assert!((g.base[i].norm() - 0.2).abs() < 1e-12);
            assert_eq!(g.top[i].z, 0.0);
        }
    }
}
