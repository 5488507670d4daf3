//! Quaternion and rotation algebra of chapter 2 (eqs. 2.1-2.15).
//!
//! Quaternions are stored as `[eta, eps1, eps2, eps3]` (2.2): scalar first.
//! Rotations are active: `R(q) x` rotates the body-frame vector `x` into the
//! world frame (world z up).

use nalgebra::{Matrix3, Vector3, Vector4};

/// Attitude quaternion `[eta, eps]` (2.2).
pub type Quat = Vector4<f64>;

/// The identity attitude `[1, 0, 0, 0]`.
pub fn quat_identity() -> Quat {
    Vector4::new(1.0, 0.0, 0.0, 0.0)
}

/// Vector part `eps` of a quaternion.
pub fn quat_vec(q: &Quat) -> Vector3<f64> {
    Vector3::new(q[1], q[2], q[3])
}

/// Skew-symmetric cross-product matrix, `S(x) y = x × y` (2.5)-(2.6).
pub fn skew(x: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -x.z, x.y, x.z, 0.0, -x.x, -x.y, x.x, 0.0)
}

/// Quaternion conjugate `q^*` (2.4).
pub fn quat_conj(q: &Quat) -> Quat {
    Vector4::new(q[0], -q[1], -q[2], -q[3])
}

/// Hamilton product `a b = M(a) b` (2.7).
pub fn quat_mul(a: &Quat, b: &Quat) -> Quat {
    let (ea, va) = (a[0], quat_vec(a));
    let (eb, vb) = (b[0], quat_vec(b));
    let e = ea * eb - va.dot(&vb);
    let v = vb * ea + va * eb + va.cross(&vb);
    Vector4::new(e, v.x, v.y, v.z)
}

/// Rotation matrix `R(q) = I + 2 eta S(eps) + 2 S(eps)^2` (2.12), (3.7).
pub fn rotation(q: &Quat) -> Matrix3<f64> {
    let s = skew(&quat_vec(q));
    Matrix3::identity() + s * (2.0 * q[0]) + s * s * 2.0
}

/// Error quaternion `q_e = q_ref^* q` (2.15, docs/dissertation.md, note 4).
pub fn error_quat(q_ref: &Quat, q: &Quat) -> Quat {
    quat_mul(&quat_conj(q_ref), q)
}

/// Quaternion kinematics `q_dot = 1/2 [-eps^T; eta I + S(eps)] omega` with
/// body-frame `omega` (3.19).
pub fn quat_derivative(q: &Quat, omega_body: &Vector3<f64>) -> Quat {
    let eps = quat_vec(q);
    let e = -0.5 * eps.dot(omega_body);
    let v = (omega_body * q[0] + eps.cross(omega_body)) * 0.5;
    Vector4::new(e, v.x, v.y, v.z)
}

/// Roll, pitch, yaw `[alpha, beta, gamma]` of `q` (2.13, with the arcsin of
/// docs/dissertation.md, note 3): `R(q) = Rz(gamma) Ry(beta) Rx(alpha)`.
pub fn euler_from_quat(q: &Quat) -> Vector3<f64> {
    let (eta, e1, e2, e3) = (q[0], q[1], q[2], q[3]);
    let alpha = (2.0 * (eta * e1 + e2 * e3)).atan2(1.0 - 2.0 * (e1 * e1 + e2 * e2));
    let beta = (2.0 * (eta * e2 - e3 * e1)).clamp(-1.0, 1.0).asin();
    let gamma = (2.0 * (eta * e3 + e1 * e2)).atan2(1.0 - 2.0 * (e2 * e2 + e3 * e3));
    Vector3::new(alpha, beta, gamma)
}

/// Inverse of (2.13): `q = qz(gamma) qy(beta) qx(alpha)` (replaces the
/// misprinted 2.14, docs/dissertation.md, note 3).
pub fn quat_from_euler(rpy: &Vector3<f64>) -> Quat {
    let (sa, ca) = (0.5 * rpy.x).sin_cos();
    let (sb, cb) = (0.5 * rpy.y).sin_cos();
    let (sg, cg) = (0.5 * rpy.z).sin_cos();
    Vector4::new(
        ca * cb * cg + sa * sb * sg,
        sa * cb * cg - ca * sb * sg,
        ca * sb * cg + sa * cb * sg,
        ca * cb * sg - sa * sb * cg,
    )
}

/// `Rz(gamma) Ry(beta) Rx(alpha)` built from elementary rotations.
pub fn rotation_from_euler(rpy: &Vector3<f64>) -> Matrix3<f64> {
    let (sa, ca) = rpy.x.sin_cos();
    let (sb, cb) = rpy.y.sin_cos();
    let (sg, cg) = rpy.z.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
    let ry = Matrix3::new(cb, 0.0, sb, 0.0, 1.0, 0.0, -sb, 0.0, cb);
    let rz = Matrix3::new(cg, -sg, 0.0, sg, cg, 0.0, 0.0, 0.0, 1.0);
    rz * ry * rx
}

/// World-frame angular velocity of `Rz(gamma) Ry(beta) Rx(alpha)` for the
/// angle rates `rpy_rate`: `omega = gamma' z + beta' Rz y + alpha' Rz Ry x`.
pub fn world_rate_from_euler_rates(rpy: &Vector3<f64>, rpy_rate: &Vector3<f64>) -> Vector3<f64> {
    let (sb, cb) = rpy.y.sin_cos();
    let (sg, cg) = rpy.z.sin_cos();
    let x_axis = Vector3::new(cg * cb, sg * cb, -sb);
    let y_axis = Vector3::new(-sg, cg, 0.0);
    x_axis * rpy_rate.x + y_axis * rpy_rate.y + Vector3::z() * rpy_rate.z
}

/// Exponential map: the quaternion of a rotation by `|phi|` about `phi`.
pub fn quat_from_rotation_vector(phi: &Vector3<f64>) -> Quat {
    let angle = phi.norm();
    if angle < 1e-12 {
        let v = phi * 0.5;
        return Vector4::new(1.0, v.x, v.y, v.z).normalize();
    }
    let (s, c) = (0.5 * angle).sin_cos();
    let v = phi * (s / angle);
    Vector4::new(c, v.x, v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{UnitQuaternion, Vector3};

    fn sample_quats() -> Vec<Quat> {
        let mut out = Vec::new();
        for i in 0..40 {
            let t = i as f64 * 0.37;
            let q = Vector4::new(
                t.cos() + 0.3,
                (1.3 * t).sin(),
                (0.7 * t).cos(),
                0.4 * t.sin(),
            );
            out.push(q.normalize());
        }
        out
    }

    #[test]
    fn rotation_matches_sandwich_product_and_nalgebra() {
        let x = Vector3::new(0.3, -1.2, 0.7);
        for q in sample_quats() {
            let xq = Vector4::new(0.0, x.x, x.y, x.z);
            let y = quat_mul(&quat_mul(&q, &xq), &quat_conj(&q)); // (2.11)
            let r = rotation(&q);
            assert!((r * x - quat_vec(&y)).norm() < 1e-12);
            let uq =
                UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
            assert!((uq.to_rotation_matrix().matrix() - r).norm() < 1e-12);
            assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-12);
            assert!((r.determinant() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn euler_round_trips() {
        for q in sample_quats() {
            let rpy = euler_from_quat(&q);
            let back = quat_from_euler(&rpy);
            // q and -q are the same attitude.
            let d = (back - q).norm().min((back + q).norm());
            assert!(d < 1e-10, "q={q:?} back={back:?}");
            assert!((rotation_from_euler(&rpy) - rotation(&q)).norm() < 1e-10);
        }
        let rpy = Vector3::new(0.3, -0.5, 2.0);
        assert!((euler_from_quat(&quat_from_euler(&rpy)) - rpy).norm() < 1e-12);
    }

    #[test]
    fn error_quaternion_is_relative_rotation() {
        let qs = sample_quats();
        for w in qs.windows(2) {
            let qe = error_quat(&w[0], &w[1]);
            let expect = rotation(&w[0]).transpose() * rotation(&w[1]);
            assert!((rotation(&qe) - expect).norm() < 1e-12);
            let same = error_quat(&w[1], &w[1]);
            assert!((same - quat_identity()).norm() < 1e-12);
        }
    }

    #[test]
    fn quaternion_kinematics_match_finite_difference() {
        let w = Vector3::new(0.4, -1.1, 0.8);
        for q in sample_quats() {
            let h = 1e-6;
            let q1 = quat_mul(&q, &quat_from_rotation_vector(&(w * h)));
            let q0 = quat_mul(&q, &quat_from_rotation_vector(&(-w * h)));
            let fd = (q1 - q0) / (2.0 * h);
            assert!((fd - quat_derivative(&q, &w)).norm() < 1e-8);
        }
    }

    #[test]
    fn world_rate_matches_rotation_derivative() {
        let rpy = Vector3::new(0.2, -0.4, 1.1);
        let rate = Vector3::new(0.7, -0.3, 0.5);
        let h = 1e-6;
        let rdot = (rotation_from_euler(&(rpy + rate * h))
            - rotation_from_euler(&(rpy - rate * h)))
            / (2.0 * h);
        let s = rdot * rotation_from_euler(&rpy).transpose();
        let w = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]);
        assert!((w - world_rate_from_euler_rates(&rpy, &rate)).norm() < 1e-8);
    }
}
