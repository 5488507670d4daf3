//! Rotational controller (section 4.2): the nonlinear L2-gain law of
//! Theorem 4.2 (4.40) with its conditions (4.39), and the resonant LMI
//! feedback of Theorem 4.3 on the closed loop linearized at eta = 1
//! (4.73)-(4.82), sign fixed as in docs/dissertation.md, note 7.

use super::region::Region;
use super::translational::{
    augmented_axis, balancing, synthesize, AxisDesign, AxisModel, Objective,
};
use nalgebra::{Matrix3, Vector3};
use stewart_core::math::Quat;

/// Table 3's L2 constants: rho, a, b1, b2, the gain goal nu, and the output
/// weights rho1, rho2 of (4.37), which Table 3 does not list (docs/dissertation.md, note 11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L2Params {
    pub rho: f64,
    pub a: f64,
    pub b1: f64,
    pub b2: f64,
    pub nu: f64,
    pub rho1: f64,
    pub rho2: f64,
}

impl L2Params {
    /// Table 3 with rho1 = rho2 = 1 (inside the bounds of docs/dissertation.md, note 11).
    pub const TABLE3: L2Params = L2Params {
        rho: 20.0,
        a: 13.0,
        b1: 11.0,
        b2: 12.0,
        nu: 35.0,
        rho1: 1.0,
        rho2: 1.0,
    };

    fn k(&self) -> f64 {
        1.0 / (self.nu * self.nu) - 1.0 / (self.rho * self.rho)
    }

    /// Conditions (4.39) a-c for inertia `i_m`; the error names the first
    /// that fails and by how much.
    pub fn check(&self, i_m: &Matrix3<f64>) -> Result<(), String> {
        let vals = [
            self.rho, self.a, self.b1, self.b2, self.nu, self.rho1, self.rho2,
        ];
        if vals.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(format!(
                "the L2 constants rho, a, b1, b2, nu, rho1, rho2 must be positive, got {vals:?}"
            ));
        }
        let s = self.b1 + 2.0 * self.b2;
        let e_max = i_m.symmetric_eigenvalues().max();
        let ca = self.a - s * s * e_max;
        if ca <= 0.0 {
            return Err(format!("condition (4.39a) a I - (b1 + 2 b2)^2 I_m > 0 fails: a - (b1 + 2 b2)^2 |I_m| = {ca:.4}"));
        }
        let cb = 0.5 * self.rho1 + 2.0 * (self.b1 - 2.0 * self.b2).powi(2) * self.k();
        if cb >= 0.0 {
            return Err(format!("condition (4.39b) rho1/2 + 2 (b1 - 2 b2)^2 (1/nu^2 - 1/rho^2) < 0 fails: it is {cb:.4}"));
        }
        let cc = s * e_max + 0.5 * self.rho2 + 2.0 * self.a * self.a * self.k();
        if cc >= 0.0 {
            return Err(format!("condition (4.39c) (b1 + 2 b2)|I_m| + rho2/2 + 2 a^2 (1/nu^2 - 1/rho^2) < 0 fails: it is {cc:.4}"));
        }
        Ok(())
    }

    /// The L2 law (4.40): `zeta = -2/rho^2 (a w + b1 eps + b2 eta eps)`, body frame.
    pub fn torque(&self, q_err: &Quat, w: &Vector3<f64>) -> Vector3<f64> {
        let eps = Vector3::new(q_err[1], q_err[2], q_err[3]);
        -(w * self.a + eps * (self.b1 + self.b2 * q_err[0])) * (2.0 / (self.rho * self.rho))
    }

    /// The range of eta around 1 on which the eps-eps coefficient of the
    /// Hamilton-Jacobi inequality (4.53), `rho1/2 + 2 (b1 + 2 b2 eta)^2
    /// (1/nu^2 - 1/rho^2)`, is negative (docs/dissertation.md, note 17: the proof's worst
    /// case eta = -1 is not the worst case). `None` if it fails at eta = 1.
    pub fn certified_eta_range(&self) -> Option<(f64, f64)> {
        let coeff =
            |eta: f64| 0.5 * self.rho1 + 2.0 * (self.b1 + 2.0 * self.b2 * eta).powi(2) * self.k();
        if coeff(1.0) >= 0.0 {
            return None;
        }
        let bisect = |mut good: f64, mut bad: f64| {
            for _ in 0..200 {
                let mid = 0.5 * (good + bad);
                if coeff(mid) < 0.0 {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
            good
        };
        let lo = if coeff(-1.0) < 0.0 && coeff(-self.b1 / (2.0 * self.b2)) < 0.0 {
            -1.0
        } else {
            bisect(1.0, -self.b1 / (2.0 * self.b2))
        };
        Some((lo, 1.0))
    }
}

/// Design inputs of Theorem 4.3 for one body axis.
#[derive(Clone, Debug)]
pub struct RotationalSpec {
    pub l2: L2Params,
    /// Principal inertia of this axis (kg m^2).
    pub inertia: f64,
    /// Nominal passive rotational damping of this axis (N m s); 0 ideal.
    pub damping: f64,
    pub harmonics: Vec<f64>,
    pub region: Region,
    pub margin: f64,
}

impl RotationalSpec {
    /// Table 3 on the x axis of Table 2's inertia, ideal actuators.
    pub fn dissertation(inertia: f64) -> Self {
        let sigma = 0.4 * std::f64::consts::PI;
        Self {
            l2: L2Params::TABLE3,
            inertia,
            damping: 0.0,
            harmonics: vec![sigma, 2.0 * sigma],
            region: Region::TABLE3_ROTATION,
            margin: 1e-9,
        }
    }
}

/// (4.75) per axis, augmented (4.77): `eps' = w/2`, `I w' = -2(b1 + b2)/rho^2
/// eps - (2a/rho^2 + damping) w + u_tau2 + tau_ext`.
pub fn rotational_axis(spec: &RotationalSpec) -> AxisModel {
    let l = &spec.l2;
    let r2 = l.rho * l.rho;
    augmented_axis(
        0.5,
        2.0 * (l.b1 + l.b2) / r2,
        2.0 * l.a / r2 + spec.damping,
        spec.inertia,
        &spec.harmonics,
    )
}

/// Theorem 4.3 for one axis with the gain-bound objective. The objective
/// pushes poles onto the region's boundary, so the LMI uses the region
/// pulled in by 1 %: the poles then lie strictly inside the stated region.
pub fn synthesize_rotational(spec: &RotationalSpec) -> Result<AxisDesign, String> {
    let model = rotational_axis(spec);
    let t = balancing(model.a.nrows(), 2, &spec.harmonics, spec.region.centre);
    synthesize(
        &model,
        &t,
        &spec.region.shrunk(0.01),
        spec.margin,
        Objective::GainBound,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    const I_X: f64 = 1.705e-4;

    #[test]
    fn table3_satisfies_conditions_and_bad_constants_are_named() {
        let i_m = Matrix3::from_diagonal(&Vector3::new(I_X, I_X, 3.408e-4));
        L2Params::TABLE3.check(&i_m).unwrap();
        let big_rho1 = L2Params {
            rho1: 1.2,
            ..L2Params::TABLE3
        };
        assert!(big_rho1.check(&i_m).unwrap_err().contains("(4.39b)"));
        let big_rho2 = L2Params {
            rho2: 1.2,
            ..L2Params::TABLE3
        };
        assert!(big_rho2.check(&i_m).unwrap_err().contains("(4.39c)"));
        let heavy = Matrix3::identity() * 0.02;
        assert!(L2Params::TABLE3
            .check(&heavy)
            .unwrap_err()
            .contains("(4.39a)"));
    }

    #[test]
    fn certificate_holds_only_near_eta_one() {
        let (lo, hi) = L2Params::TABLE3.certified_eta_range().unwrap();
        println!("Theorem 4.2 certificate (eps-eps term of 4.53) holds for eta in [{lo:.4}, {hi}]");
        assert!(lo > -11.0 / 24.0 && lo < 1.0 && hi == 1.0);
    }

    #[test]
    fn l2_law_matches_4_40() {
        let q = nalgebra::Vector4::new(0.9, 0.1, -0.2, 0.3).normalize();
        let w = Vector3::new(0.5, -1.0, 2.0);
        let l = L2Params::TABLE3;
        let t = l.torque(&q, &w);
        let eps = Vector3::new(q[1], q[2], q[3]);
        let expect = -(2.0 / 400.0) * (13.0 * w + 11.0 * eps + 12.0 * q[0] * eps);
        assert!((t - expect).norm() < 1e-15);
    }

    #[test]
    fn dissertation_design_is_in_its_region_and_so_is_the_printed_gain() {
        let spec = RotationalSpec::dissertation(I_X);
        let d = synthesize_rotational(&spec).unwrap();
        println!("K_rt x axis = {:?}", d.k.as_slice());
        for p in &d.poles {
            assert!(spec.region.contains(*p), "pole {p}");
        }
        // The printed x column of K_rt (5.2): eps, w, A_r (2), A_h (2), integrator.
        let printed = DMatrix::from_row_slice(
            1,
            7,
            &[-0.01, 0.0596, 0.6509, 0.4183, 0.8994, -0.1596, 0.3733],
        );
        let m = rotational_axis(&spec);
        let poles = (&m.a + &m.b_u * printed).complex_eigenvalues();
        println!("printed K_rt poles: {poles:?}");
        for p in poles.iter() {
            assert!(
                spec.region.contains(*p),
                "printed K_rt pole {p} outside the region"
            );
        }
    }
}
