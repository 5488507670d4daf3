//! LMI regions of the complex plane (Definition 2.11, eqs. 4.14-4.16).

use nalgebra::{Complex, DMatrix};

/// `D = D_c ∩ D_p`: the disk of radius `radius` centred at `-centre`, and
/// the half-plane `Re(s) < -xi` (4.10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    pub radius: f64,
    pub centre: f64,
    pub xi: f64,
}

impl Region {
    /// Table 3, translational: r = 7, c = 7, xi = 1.4.
    pub const TABLE3_TRANSLATION: Region = Region {
        radius: 7.0,
        centre: 7.0,
        xi: 1.4,
    };
    /// Table 3, rotational: r = 10, c = 10, xi = 1.2.
    pub const TABLE3_ROTATION: Region = Region {
        radius: 10.0,
        centre: 10.0,
        xi: 1.2,
    };

    /// (4.15): the disk, `L_c = [[-r, c], [c, -r]]`, `M_c = [[0, 1], [0, 0]]`.
    pub fn disk(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        (
            DMatrix::from_row_slice(
                2,
                2,
                &[-self.radius, self.centre, self.centre, -self.radius],
            ),
            DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]),
        )
    }

    /// (4.16): the half-plane, `L_p = 2 xi`, `M_p = 1`.
    pub fn half_plane(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        (
            DMatrix::from_element(1, 1, 2.0 * self.xi),
            DMatrix::from_element(1, 1, 1.0),
        )
    }

    /// The region with its boundary pulled in by the fraction `f`: a
    /// feasibility design solved on it lands strictly inside `self`.
    pub fn shrunk(&self, f: f64) -> Region {
        Region {
            radius: self.radius * (1.0 - f),
            centre: self.centre,
            xi: self.xi * (1.0 + f),
        }
    }

    pub fn contains(&self, s: Complex<f64>) -> bool {
        (s + self.centre).norm() < self.radius && s.re < -self.xi
    }

    /// Checks the region's own parameters.
    pub fn validate(&self, name: &str) -> Result<(), String> {
        if !(self.radius > 0.0 && self.centre > 0.0 && self.xi > 0.0) {
            return Err(format!(
                "{name}: radius, centre and xi must be positive, got {self:?}"
            ));
        }
        if self.centre - self.radius >= -self.xi && self.xi >= self.centre + self.radius {
            return Err(format!(
                "{name}: the disk and the half-plane do not intersect"
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lmi_characteristic_function_matches_the_region() {
        // L + s M + conj(s) M^T < 0 (2.23) exactly on the region's interior.
        let r = Region::TABLE3_TRANSLATION;
        for (re, im) in [
            (-5.0, 1.0),
            (-1.0, 0.0),
            (-13.5, 0.5),
            (-7.0, 6.9),
            (-2.0, 5.0),
            (-0.5, 0.0),
        ] {
            let s = Complex::new(re, im);
            let inside = |(l, m): (DMatrix<f64>, DMatrix<f64>)| {
                let lc = l.map(|x| Complex::new(x, 0.0));
                let mc = m.map(|x| Complex::new(x, 0.0));
                let f = &lc + mc.clone() * s + mc.transpose() * s.conj();
                // Hermitian: negative definite iff all eigenvalues of the real
                // symmetric embedding are negative.
                let n = f.nrows();
                let mut e = DMatrix::zeros(2 * n, 2 * n);
                for i in 0..n {
                    for j in 0..n {
                        e[(i, j)] = f[(i, j)].re;
                        e[(i + n, j + n)] = f[(i, j)].re;
                        e[(i, j + n)] = -f[(i, j)].im;
                        e[(i + n, j)] = f[(i, j)].im;
                    }
                }
                e.symmetric_eigenvalues().max() < 0.0
            };
            let lmi = inside(r.disk()) && inside(r.half_plane());
            assert_eq!(lmi, r.contains(s), "{s}");
        }
    }
}
