//! The vessel's wave-frequency motion at its centre of gravity, in ship
//! conventions (Fossen 2011, ch. 2): eta = NED position and roll, pitch, yaw
//! (R = Rz(yaw) Ry(pitch) Rx(roll)); nu = body-frame linear and angular
//! velocity (x forward, y starboard, z down); nu_dot its time derivative.
//!
//! The first-order motions xi_j (surge, sway, heave, roll, pitch, yaw) of
//! the RAO table are taken about the mean position and heading: the NED
//! position is the mean position plus Rz(mean heading) (surge, sway, heave),
//! the Euler angles are (roll, pitch, mean heading + yaw). Velocities follow
//! from the exact kinematics nu_1 = R^T p_dot and nu_2 = T(Theta)^-1 Theta_dot
//! (Fossen eq. 2.40), so the outputs stay consistent at any angle.

use crate::rao::RaoTable;
use crate::waves::Sea;
use crate::GRAVITY;
use nalgebra::{Complex, Matrix3, Rotation3, Vector3, Vector6};
use stewart_core::params::{check_finite, fail, ParamError};

/// Froude scaling: a model `ratio` times smaller than the ship (ratio >= 1;
/// 1 is full scale). Lengths scale by 1/ratio, times by 1/sqrt(ratio),
/// angles not at all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FroudeScale {
    pub ratio: f64,
}

/// Largest accepted scale ratio.
pub const MAX_SCALE: f64 = 1000.0;

impl FroudeScale {
    pub fn new(ratio: f64) -> Result<Self, ParamError> {
        if ratio.is_nan() || !(1.0..=MAX_SCALE).contains(&ratio) {
            return fail(
                "froude_scale",
                format!("must be within [1, {MAX_SCALE}] (full size / model size), got {ratio}"),
            );
        }
        Ok(Self { ratio })
    }

    /// The full-scale time of model time `t`.
    pub fn full_time(&self, t: f64) -> f64 {
        t * self.ratio.sqrt()
    }

    /// A full-scale state seen at model scale.
    fn model_state(&self, s: ShipState) -> ShipState {
        let (l, r) = (self.ratio, self.ratio.sqrt());
        let scale = |v: Vector6<f64>, lin: f64, ang: f64| {
            Vector6::new(
                v[0] * lin,
                v[1] * lin,
                v[2] * lin,
                v[3] * ang,
                v[4] * ang,
                v[5] * ang,
            )
        };
        ShipState {
            eta: scale(s.eta, 1.0 / l, 1.0),
            nu: scale(s.nu, 1.0 / r, r),
            nu_dot: scale(s.nu_dot, 1.0, l),
            elevation: s.elevation / l,
        }
    }
}

/// The vessel's state at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShipState {
    /// NED position (m) and roll, pitch, yaw (rad).
    pub eta: Vector6<f64>,
    /// Body-frame velocity u, v, w (m/s) and p, q, r (rad/s).
    pub nu: Vector6<f64>,
    /// d(nu)/dt (m/s^2, rad/s^2).
    pub nu_dot: Vector6<f64>,
    /// Wave elevation (m, up) at the mean position of the centre of gravity.
    pub elevation: f64,
}

/// One wave component and the vessel's complex response to it,
/// a H_j(omega, heading) exp(i phase).
#[derive(Clone, Debug, PartialEq)]
struct Forced {
    omega: f64,
    elevation: Complex<f64>,
    response: [Complex<f64>; 6],
}

#[derive(Clone, Debug, PartialEq)]
pub struct ShipMotion {
    forced: Vec<Forced>,
    mean_position: Vector3<f64>,
    mean_heading: f64,
    scale: FroudeScale,
    /// Full-scale duration of the start-up ramp (0: none).
    ramp: f64,
}

/// The half-cosine ramp r(t) = (1 - cos(pi t / d)) / 2 for t < d, 1 after,
/// with its first two derivatives.
fn ramp(t: f64, d: f64) -> [f64; 3] {
    if d <= 0.0 || t >= d {
        return [1.0, 0.0, 0.0];
    }
    if t <= 0.0 {
        return [0.0; 3];
    }
    let w = std::f64::consts::PI / d;
    let (s, c) = (w * t).sin_cos();
    [(1.0 - c) / 2.0, w * s / 2.0, w * w * c / 2.0]
}

/// Fossen (2.40): the body-frame velocity nu of a vessel at `eta` whose
/// NED position and Euler angles change at `eta_rate`.
pub fn nu_from_eta_rate(eta: &Vector6<f64>, eta_rate: &Vector6<f64>) -> Vector6<f64> {
    let r = Rotation3::from_euler_angles(eta[3], eta[4], eta[5]);
    let v = r.transpose() * Vector3::new(eta_rate[0], eta_rate[1], eta_rate[2]);
    let w = t_inverse(eta[3], eta[4]) * Vector3::new(eta_rate[3], eta_rate[4], eta_rate[5]);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// Fossen (2.40): the rate of change of `eta` (NED position, Euler angles)
/// of a vessel moving at the body-frame velocity `nu`; the inverse of
/// [`nu_from_eta_rate`] (Euler rates are unbounded at pitch +-pi/2).
pub fn eta_rate_from_nu(eta: &Vector6<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
    let r = Rotation3::from_euler_angles(eta[3], eta[4], eta[5]);
    let v = r * Vector3::new(nu[0], nu[1], nu[2]);
    let w = t_inverse(eta[3], eta[4])
        .try_inverse()
        .unwrap_or_else(Matrix3::zeros)
        * Vector3::new(nu[3], nu[4], nu[5]);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// T(Theta)^-1 of Fossen (2.41): nu_2 = T^-1 Theta_dot.
fn t_inverse(roll: f64, pitch: f64) -> Matrix3<f64> {
    let (sf, cf) = roll.sin_cos();
    let (st, ct) = pitch.sin_cos();
    Matrix3::new(1.0, 0.0, -st, 0.0, cf, ct * sf, 0.0, -sf, ct * cf)
}

/// d/dt T(Theta)^-1 for the angle rates `rate`.
fn t_inverse_rate(roll: f64, pitch: f64, rate: &Vector3<f64>) -> Matrix3<f64> {
    let (sf, cf) = roll.sin_cos();
    let (st, ct) = pitch.sin_cos();
    let (df, dt) = (rate.x, rate.y);
    Matrix3::new(
        0.0,
        0.0,
        -ct * dt,
        0.0,
        -sf * df,
        -st * sf * dt + ct * cf * df,
        0.0,
        -cf * df,
        -st * cf * dt - ct * sf * df,
    )
}

impl ShipMotion {
    /// The motion of a vessel with RAOs `rao` in `sea`, the waves travelling
    /// toward `wave_heading_deg` relative to the bow, the vessel at
    /// `mean_position` (NED, m, full scale) heading `mean_heading` (rad).
    pub fn new(
        sea: &Sea,
        rao: &RaoTable,
        wave_heading_deg: f64,
        mean_position: Vector3<f64>,
        mean_heading: f64,
        scale: FroudeScale,
    ) -> Result<Self, ParamError> {
        check_finite("wave_heading", wave_heading_deg)?;
        check_finite("mean_heading", mean_heading)?;
        for k in 0..3 {
            check_finite("mean_position", mean_position[k])?;
        }
        let forced = sea
            .components
            .iter()
            .map(|c| {
                let elevation = Complex::from_polar(c.amplitude, c.phase);
                let h = rao.at(c.omega, wave_heading_deg);
                Forced {
                    omega: c.omega,
                    elevation,
                    response: h.map(|x| x * elevation),
                }
            })
            .collect();
        Ok(Self {
            forced,
            mean_position,
            mean_heading,
            scale,
            ramp: 0.0,
        })
    }

    /// The motion grows from rest over `duration` seconds of model time
    /// (velocities and accelerations include the ramp's derivatives).
    pub fn with_ramp(mut self, duration: f64) -> Result<Self, ParamError> {
        if duration.is_nan() || !(0.0..=3600.0).contains(&duration) {
            return fail(
                "ramp_duration",
                format!("must be within [0, 3600] s, got {duration}"),
            );
        }
        self.ramp = self.scale.full_time(duration);
        Ok(self)
    }

    /// Full-scale first-order motions xi, their rates and accelerations,
    /// and the wave elevation, at full-scale time `t`.
    fn first_order(&self, t: f64) -> ([Vector6<f64>; 3], f64) {
        let mut x = [Vector6::zeros(); 3];
        let mut eta = 0.0;
        for f in &self.forced {
            let (s, c) = (f.omega * t).sin_cos();
            let e = Complex::new(c, s);
            eta += (f.elevation * e).re;
            for (j, h) in f.response.iter().enumerate() {
                let z = h * e;
                x[0][j] += z.re;
                x[1][j] -= f.omega * z.im;
                x[2][j] -= f.omega * f.omega * z.re;
            }
        }
        (x, eta)
    }

    /// The state at model time `t` (at full scale when the ratio is 1).
    pub fn sample(&self, t: f64) -> ShipState {
        let tf = self.scale.full_time(t);
        let ([x, xd, xdd], eta) = self.first_order(tf);
        // The ramped motion r xi and its derivatives (product rule).
        let [r0, r1, r2] = ramp(tf, self.ramp);
        let (xi, xi_dot, xi_ddot) = (r0 * x, r0 * xd + r1 * x, r0 * xdd + 2.0 * r1 * xd + r2 * x);
        let elevation = r0 * eta;
        let heading = Rotation3::from_axis_angle(&Vector3::z_axis(), self.mean_heading);
        let lin = |v: &Vector6<f64>| heading * Vector3::new(v[0], v[1], v[2]);
        let ang = |v: &Vector6<f64>| Vector3::new(v[3], v[4], v[5]);
        let p = self.mean_position + lin(&xi);
        let (p_dot, p_ddot) = (lin(&xi_dot), lin(&xi_ddot));
        let theta = ang(&xi) + Vector3::new(0.0, 0.0, self.mean_heading);
        let (theta_dot, theta_ddot) = (ang(&xi_dot), ang(&xi_ddot));
        let r = Rotation3::from_euler_angles(theta.x, theta.y, theta.z);
        let nu1 = r.transpose() * p_dot;
        let t_inv = t_inverse(theta.x, theta.y);
        let nu2 = t_inv * theta_dot;
        let nu1_dot = r.transpose() * p_ddot - nu2.cross(&nu1);
        let nu2_dot = t_inv * theta_ddot + t_inverse_rate(theta.x, theta.y, &theta_dot) * theta_dot;
        let six = |a: Vector3<f64>, b: Vector3<f64>| Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z);
        self.scale.model_state(ShipState {
            eta: six(p, theta),
            nu: six(nu1, nu2),
            nu_dot: six(nu1_dot, nu2_dot),
            elevation,
        })
    }

    /// Deep-water wave number of frequency `omega`.
    pub fn wave_number(omega: f64) -> f64 {
        omega * omega / GRAVITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fossen (2.40) both ways: the body velocity of an Euler-angle rate and
    /// back, at an attitude where every term of T(Theta) counts.
    #[test]
    fn eta_rates_and_body_velocities_round_trip() {
        let eta = Vector6::new(3.0, -2.0, 1.0, 0.3, -0.4, 2.5);
        let nu = Vector6::new(1.5, -0.2, 0.3, 0.05, -0.07, 0.11);
        let rate = eta_rate_from_nu(&eta, &nu);
        let back = nu_from_eta_rate(&eta, &rate);
        assert!((back - nu).norm() < 1e-14, "{back} {nu}");
        // A yaw rate alone on a level ship is the heading's rate.
        let level = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
        let turn = eta_rate_from_nu(&level, &Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.2));
        assert!((turn[5] - 0.2).abs() < 1e-15 && turn.rows(0, 5).norm() < 1e-15);
    }
}
