//! Scaling Table 3's design constants from the dissertation's lab platform
//! (Table 2) to another one, so that a platform of another size needs no
//! hand tuning.
//!
//! Lengths scale by `lambda = r_B / r_B(Table 2)` and time by Froude's
//! `T = sqrt(lambda)`; the inertia by `s = max eig(I) / max eig(I(Table 2))`.
//! The pole regions (rad/s) scale by `1/T`. The L2 constants of (4.39)-(4.40)
//! scale as
//!
//! `a -> a T^2/s`, `b1, b2 -> b T/s`, `rho, nu -> rho T^1.5/s`,
//! `rho1 -> rho1/T`, `rho2 -> rho2 T`,
//!
//! the one map under which each of (4.39a)-(4.39c) is multiplied by a
//! positive factor (so it holds for the scaled platform exactly when it
//! holds for Table 2), and the L2 torque (4.40) on the scaled inertia is the
//! Froude image of the original: `tau'(eps, w) = s/T^2 tau(eps, T w)`.
//! Without it, (4.39a) `a > (b1 + 2 b2)^2 |I|` fails once the inertia is
//! more than 31 times Table 2's (a platform about twice as large), and the
//! attitude loop of a smaller or lighter platform is stiffer than designed.

use super::region::Region;
use super::rotational::L2Params;

/// Table 2's base radius (m) and largest principal inertia (kg m^2): the
/// platform Table 3's constants were chosen for.
pub const REFERENCE_BASE_RADIUS: f64 = 0.2;
pub const REFERENCE_INERTIA: f64 = 3.408e-4;

/// A platform's size against Table 2's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignScale {
    /// Length ratio lambda.
    pub length: f64,
    /// Inertia ratio s.
    pub inertia: f64,
}

impl DesignScale {
    /// Table 2 itself: every constant as printed.
    pub const UNIT: DesignScale = DesignScale {
        length: 1.0,
        inertia: 1.0,
    };

    /// The scale of a platform with base radius `r_b` (m) and largest
    /// principal inertia `inertia_max` (kg m^2); both must be positive.
    pub fn of(r_b: f64, inertia_max: f64) -> Self {
        Self {
            length: r_b / REFERENCE_BASE_RADIUS,
            inertia: inertia_max / REFERENCE_INERTIA,
        }
    }

    /// Froude's time ratio `T = sqrt(lambda)`.
    pub fn time(&self) -> f64 {
        self.length.sqrt()
    }

    /// A pole region (rad/s) for this platform: every bound divided by T.
    pub fn region(&self, r: Region) -> Region {
        let t = self.time();
        Region {
            radius: r.radius / t,
            centre: r.centre / t,
            xi: r.xi / t,
        }
    }

    /// Table-2-sized L2 constants for this platform (the module's map).
    pub fn l2(&self, l: L2Params) -> L2Params {
        let (t, s) = (self.time(), self.inertia);
        let r = t * t.sqrt() / s;
        L2Params {
            rho: l.rho * r,
            a: l.a * t * t / s,
            b1: l.b1 * t / s,
            b2: l.b2 * t / s,
            nu: l.nu * r,
            rho1: l.rho1 / t,
            rho2: l.rho2 * t,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};
    use stewart_core::math::quat_from_euler;

    fn table2_inertia() -> Matrix3<f64> {
        Matrix3::from_diagonal(&Vector3::new(1.705e-4, 1.705e-4, REFERENCE_INERTIA))
    }

    #[test]
    fn table2_is_its_own_scale() {
        let s = DesignScale::of(REFERENCE_BASE_RADIUS, REFERENCE_INERTIA);
        assert_eq!(s, DesignScale::UNIT);
        assert_eq!(s.l2(L2Params::TABLE3), L2Params::TABLE3);
        assert_eq!(
            s.region(Region::TABLE3_TRANSLATION),
            Region::TABLE3_TRANSLATION
        );
    }

    /// Table 3 fails (4.39a) on a large platform as printed, and holds
    /// scaled; a variant that fails (4.39a) on Table 2 fails it scaled too
    /// (each condition's margin is multiplied by one positive factor).
    #[test]
    fn conditions_4_39_hold_on_a_scaled_platform_only_when_scaled() {
        for (lambda, s) in [(10.0, 1e5), (25.0, 25f64.powi(5)), (0.5, 0.03), (1.0, 40.0)] {
            let i_m = table2_inertia() * s;
            let scale = DesignScale::of(REFERENCE_BASE_RADIUS * lambda, REFERENCE_INERTIA * s);
            if s > 31.0 {
                let err = L2Params::TABLE3.check(&i_m).unwrap_err();
                assert!(err.contains("(4.39a)"), "lambda {lambda}: {err}");
            }
            scale.l2(L2Params::TABLE3).check(&i_m).unwrap();
            let bad = L2Params {
                a: 0.4,
                ..L2Params::TABLE3
            };
            assert!(bad.check(&table2_inertia()).is_err());
            let err = scale.l2(bad).check(&i_m).unwrap_err();
            assert!(err.contains("(4.39a)"), "{err}");
        }
    }

    /// The scaled L2 torque is the Froude image of Table 3's:
    /// `tau'(eps, w) = s/T^2 tau(eps, T w)`.
    #[test]
    fn the_scaled_torque_is_the_froude_image_of_the_original() {
        let scale = DesignScale::of(REFERENCE_BASE_RADIUS * 16.0, REFERENCE_INERTIA * 3e4);
        let (t, s) = (scale.time(), scale.inertia);
        let scaled = scale.l2(L2Params::TABLE3);
        let q = quat_from_euler(&Vector3::new(0.1, -0.2, 0.3));
        let w = Vector3::new(0.3, 0.05, -0.7);
        let lab = L2Params::TABLE3.torque(&q, &(w * t));
        let big = scaled.torque(&q, &w);
        assert!((big - lab * (s / (t * t))).norm() < 1e-12 * big.norm());
    }
}
