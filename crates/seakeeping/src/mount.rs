//! From a ship's centre-of-gravity motion (Fossen: NED, body axes x forward,
//! y starboard, z down) to the deck motion at the platform's mount in the
//! platform's world frame (z up), with the slow motion removed.
//!
//! Frames. b: the ship's body frame at the CoG, R_nb = R(roll, pitch, yaw).
//! B: the platform's base frame at the mount, z up: R_bB = F R(mount_rpy),
//! F = diag(1, -1, -1) turning z-up platform axes (x forward, y port) into
//! ship axes; `mount_rpy` is the base's orientation on the deck in those
//! z-up axes. W: the platform's world frame, z up, following the slow motion
//! of the mount: its origin is the low-passed mount position, its axes
//! R_nW = Rz(psi_ref) F Rz(mount yaw) with psi_ref the low-passed heading, so
//! a ship at rest at its mean pose puts the base at W's origin with R_WB =
//! Rz(mount yaw)^T R(mount_rpy) (the identity for a level mount).
//! W rotates at omega_W = (0, 0, -psi_ref') in its own axes (heading grows
//! clockwise seen from above); its slow accelerations are kept in the
//! kinematics, so base_v is exactly the derivative of base_p.

use crate::vessel::ShipState;
use nalgebra::{Matrix3, Rotation3, Vector3};
use stewart_core::math::{euler_from_quat, rotation_from_euler, Quat};
use stewart_core::motion::DeckState;
use stewart_core::params::{check_nonnegative, fail, ParamError};

/// z-up platform axes (x forward, y port) to ship axes (x forward, y starboard, z down).
const FLIP: Matrix3<f64> = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);

/// Largest mount offset from the CoG accepted (m).
pub const MAX_MOUNT_OFFSET: f64 = 500.0;

/// Where and how the platform stands on the deck.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mount {
    /// The base origin O_B from the CoG, ship body axes (m).
    pub position: Vector3<f64>,
    /// The base's roll, pitch, yaw on the deck, z-up axes (rad).
    pub rpy: Vector3<f64>,
}

impl Mount {
    pub fn new(position: Vector3<f64>, rpy: Vector3<f64>) -> Result<Self, ParamError> {
        if position
            .iter()
            .any(|x| !x.is_finite() || x.abs() > MAX_MOUNT_OFFSET)
        {
            return fail(
                "mount_position_body",
                format!("each component must be within +-{MAX_MOUNT_OFFSET} m, got {position:?}"),
            );
        }
        if rpy.iter().any(|x| !x.is_finite()) || rpy.x.abs() > 0.5 || rpy.y.abs() > 0.5 {
            return fail(
                "mount_rpy",
                format!("roll and pitch within +-0.5 rad and a finite yaw, got {rpy:?}"),
            );
        }
        Ok(Self { position, rpy })
    }

    /// R_bB: base axes to ship body axes.
    fn base_to_body(&self) -> Matrix3<f64> {
        FLIP * rotation_from_euler(&self.rpy)
    }
}

/// The slowly moving reference: position (NED) and heading with their first
/// two derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Reference {
    pub position: [Vector3<f64>; 3],
    pub heading: [f64; 3],
}

/// The mount's position (NED) and the ship's heading, low-passed by a
/// third-order filter of corner period `period`, wc = 2 pi / period:
///
/// `H(s) = (3 wc^2 s + wc^3) / (s + wc)^3`,
///
/// type 2: a ship drifting or sailing at a constant speed and turning at a
/// constant rate is followed with no lasting offset (a second-order
/// low-pass lags a speed v by 2 v / wc: 32 m at 1 m/s for a 100 s period),
/// and it still rolls off at 40 dB per decade: waves of a tenth of the period
/// pass into the reference attenuated 34 times. Realized with the states
/// `z0' = wc z1`, `z1' = wc z2`, `z2' = wc (u - z0 - 3 z1 - 3 z2)` (all in
/// the input's units), output `z0 + 3 z1`. Period 0 holds the reference
/// where the mount was at the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlowMotion {
    pub period: f64,
    /// The filter states [z0, z1, z2] of each channel [n, e, d, heading].
    z: [[f64; 3]; 4],
    /// The last heading input, unwrapped (continuous through +-pi).
    heading: f64,
}

/// `a - b` wrapped into (-pi, pi].
pub fn angle_difference(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// Accepted filter periods (s), besides 0.
pub const PERIOD_RANGE: (f64, f64) = (0.01, 1e5);

/// The most RK4 substeps one [`SlowMotion::step`] takes.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// The rates of one channel's states for the input `u`.
fn rates(z: &[f64; 3], u: f64, w: f64) -> [f64; 3] {
    [w * z[1], w * z[2], w * (u - z[0] - 3.0 * z[1] - 3.0 * z[2])]
}

impl SlowMotion {
    /// A filter at rest on the mount position `p` and heading `psi`.
    pub fn new(period: f64, p: Vector3<f64>, psi: f64) -> Result<Self, ParamError> {
        check_nonnegative("slow_motion_period", period)?;
        if period != 0.0 && !(PERIOD_RANGE.0..=PERIOD_RANGE.1).contains(&period) {
            return fail(
                "slow_motion_period",
                format!(
                    "must be 0 (hold W) or within [{}, {}] s, got {period}",
                    PERIOD_RANGE.0, PERIOD_RANGE.1
                ),
            );
        }
        Ok(Self {
            period,
            z: [p.x, p.y, p.z, psi].map(|x| [x, 0.0, 0.0]),
            heading: psi,
        })
    }

    fn corner(&self) -> f64 {
        std::f64::consts::TAU / self.period
    }

    /// The longest RK4 substep of [`SlowMotion::step`]: a fiftieth of the
    /// period, accurate far past the filter's corner.
    fn substep(&self) -> f64 {
        self.period / 50.0
    }

    /// The longest step [`SlowMotion::step`] takes at its accuracy, in at
    /// most [`MAX_SUBSTEPS`] substeps (unbounded when the filter holds W).
    pub fn largest_step(&self) -> f64 {
        if self.period == 0.0 {
            f64::INFINITY
        } else {
            MAX_SUBSTEPS as f64 * self.substep()
        }
    }

    fn input(&self, p: &Vector3<f64>) -> [f64; 4] {
        [p.x, p.y, p.z, self.heading]
    }

    /// Sets the filter moving at the steady rates `v` (m/s, NED) and
    /// `heading_rate` (rad/s) from where its output is now, with no
    /// acceleration: the state a filter reaches after following a steady
    /// ramp, `z1 = rate / wc`, `z2 = 0`, `z0 = output - 3 z1`. A ship under
    /// way is then followed from the start with no transient (a filter
    /// started at rest lags a speed u by up to about u / wc). A filter that
    /// holds W stays still.
    pub fn set_rates(&mut self, v: &Vector3<f64>, heading_rate: f64) {
        if self.period == 0.0 {
            return;
        }
        let w = self.corner();
        for (z, rate) in self.z.iter_mut().zip([v.x, v.y, v.z, heading_rate]) {
            let output = z[0] + 3.0 * z[1];
            *z = [output - 3.0 * rate / w, rate / w, 0.0];
        }
    }

    /// Takes the heading input `psi`, unwrapping it against the last one.
    pub fn observe_heading(&mut self, psi: f64) {
        self.heading += angle_difference(psi, self.heading);
    }

    /// The unwrapped heading last observed.
    pub fn heading(&self) -> f64 {
        self.heading
    }

    /// The reference for the mount position `p` now: the output `z0 + 3 z1`
    /// and its first two derivatives.
    pub fn reference(&self, p: &Vector3<f64>) -> Reference {
        let u = self.input(p);
        let w = if self.period == 0.0 {
            0.0
        } else {
            self.corner()
        };
        let out: [[f64; 3]; 4] = std::array::from_fn(|k| {
            let z = &self.z[k];
            let dz = rates(z, u[k], w);
            [
                z[0] + 3.0 * z[1],
                dz[0] + 3.0 * dz[1],
                w * (dz[1] + 3.0 * dz[2]),
            ]
        });
        let v = |i: usize| Vector3::new(out[0][i], out[1][i], out[2][i]);
        Reference {
            position: [v(0), v(1), v(2)],
            heading: [out[3][0], out[3][1], out[3][2]],
        }
    }

    /// Advances by `h` with the input held (the co-simulation step), by RK4
    /// in substeps of at most a fiftieth of the period.
    pub fn step(&mut self, h: f64, p: &Vector3<f64>) {
        if self.period == 0.0 {
            return;
        }
        let u = self.input(p);
        let w = self.corner();
        let n = (h / self.substep()).ceil().clamp(1.0, MAX_SUBSTEPS as f64) as usize;
        let dt = h / n as f64;
        let add = |z: &[f64; 3], d: &[f64; 3], s: f64| std::array::from_fn(|i| z[i] + s * d[i]);
        for _ in 0..n {
            for (z, uk) in self.z.iter_mut().zip(u) {
                let k1 = rates(z, uk, w);
                let k2 = rates(&add(z, &k1, 0.5 * dt), uk, w);
                let k3 = rates(&add(z, &k2, 0.5 * dt), uk, w);
                let k4 = rates(&add(z, &k3, dt), uk, w);
                *z = std::array::from_fn(|i| {
                    z[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
            }
        }
    }

    /// The filter's state, for FMU snapshots: 12 filter states, then the
    /// unwrapped heading.
    /// The filter's memory, for a saved state: the states [z0, z1, z2] of
    /// each channel [n, e, d, heading], and the last heading, unwrapped.
    pub fn memory(&self) -> ([[f64; 3]; 4], f64) {
        (self.z, self.heading)
    }

    /// This filter with the memory [`Self::memory`] gave; an error when a
    /// number is not finite.
    pub fn with_memory(mut self, z: [[f64; 3]; 4], heading: f64) -> Result<Self, String> {
        if z.iter().flatten().any(|x| !x.is_finite()) || !heading.is_finite() {
            return Err("the slow-motion filter's saved memory must be finite numbers".into());
        }
        self.z = z;
        self.heading = heading;
        Ok(self)
    }
}

/// The mount's position, velocity and acceleration in NED.
pub fn mount_point(ship: &ShipState, mount: &Mount) -> [Vector3<f64>; 3] {
    let r_nb = Rotation3::from_euler_angles(ship.eta[3], ship.eta[4], ship.eta[5]);
    let lin = |v: &nalgebra::Vector6<f64>| Vector3::new(v[0], v[1], v[2]);
    let ang = |v: &nalgebra::Vector6<f64>| Vector3::new(v[3], v[4], v[5]);
    let (nu1, nu2) = (lin(&ship.nu), ang(&ship.nu));
    let (dnu1, dnu2) = (lin(&ship.nu_dot), ang(&ship.nu_dot));
    let r = mount.position;
    let u = nu1 + nu2.cross(&r);
    let du = dnu1 + dnu2.cross(&r);
    [
        lin(&ship.eta) + r_nb * r,
        r_nb * u,
        r_nb * (du + nu2.cross(&u)),
    ]
}

/// Heading rotation in NED (about z down).
fn rz(psi: f64) -> Matrix3<f64> {
    *Rotation3::from_axis_angle(&Vector3::z_axis(), psi).matrix()
}

/// Euler-angle rates of `rpy` for the world-frame angular velocity `w`
/// (the inverse of `world_rate_from_euler_rates`); zero at gimbal lock.
fn euler_rates(rpy: &Vector3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
    let (sb, cb) = rpy.y.sin_cos();
    let (sg, cg) = rpy.z.sin_cos();
    let m = Matrix3::from_columns(&[
        Vector3::new(cg * cb, sg * cb, -sb),
        Vector3::new(-sg, cg, 0.0),
        Vector3::z(),
    ]);
    m.lu().solve(w).unwrap_or_else(Vector3::zeros)
}

/// R_nW: W's axes to NED, for the reference heading `psi`.
fn world_to_ned(psi: f64, mount: &Mount) -> Matrix3<f64> {
    rz(psi) * FLIP * rotation_from_euler(&Vector3::new(0.0, 0.0, mount.rpy.z))
}

/// The platform's load on the ship at its CoG, ship body axes (Fossen's
/// external force and moment on the hull): `force_w` and `torque_w` are
/// what the legs exert on the deck at the mount O_B (about O_B), in W, the
/// plant's `deck_force` and `deck_torque`. With R_bW = R_nb^T R_nW,
/// `f_b = R_bW f_W` and `m_b = R_bW tau_W + r x f_b`, r the mount from the
/// CoG (body axes).
pub fn load_at_cog(
    ship: &ShipState,
    mount: &Mount,
    reference: &Reference,
    force_w: &Vector3<f64>,
    torque_w: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let r_nb = *Rotation3::from_euler_angles(ship.eta[3], ship.eta[4], ship.eta[5]).matrix();
    let r_bw = r_nb.transpose() * world_to_ned(reference.heading[0], mount);
    let f = r_bw * force_w;
    (f, r_bw * torque_w + mount.position.cross(&f))
}

/// The deck motion at the mount in W (section docs above).
pub fn deck_state(ship: &ShipState, mount: &Mount, reference: &Reference) -> DeckState {
    let [p_m, v_m, a_m] = mount_point(ship, mount);
    let [p_r, v_r, a_r] = reference.position;
    let [psi, dpsi, ddpsi] = reference.heading;
    let r_nw = world_to_ned(psi, mount);
    let r_wn = r_nw.transpose();
    let (omega, domega) = (
        Vector3::new(0.0, 0.0, -dpsi),
        Vector3::new(0.0, 0.0, -ddpsi),
    );
    // Relative kinematics in the rotating frame W.
    let p = r_wn * (p_m - p_r);
    let v = r_wn * (v_m - v_r) - omega.cross(&p);
    let a = r_wn * (a_m - a_r)
        - 2.0 * omega.cross(&v)
        - omega.cross(&omega.cross(&p))
        - domega.cross(&p);
    let r_nb = *Rotation3::from_euler_angles(ship.eta[3], ship.eta[4], ship.eta[5]).matrix();
    let r_wb = r_wn * r_nb * mount.base_to_body();
    let q: Quat = quat_from_rotation_matrix(&r_wb);
    let rpy = euler_from_quat(&q);
    let nu2 = Vector3::new(ship.nu[3], ship.nu[4], ship.nu[5]);
    let w = r_wn * (r_nb * nu2) - omega;
    DeckState {
        p,
        rpy,
        q,
        v,
        rpy_rate: euler_rates(&rpy, &w),
        w,
        a,
    }
}

/// The unit quaternion [eta, eps] of a rotation matrix (scalar part >= 0).
fn quat_from_rotation_matrix(r: &Matrix3<f64>) -> Quat {
    let uq = nalgebra::UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let q = uq.quaternion();
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    Quat::new(s * q.w, s * q.i, s * q.j, s * q.k)
}
