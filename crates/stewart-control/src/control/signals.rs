//! What the loop reads and writes: the measurement (the top's and the
//! deck's pose and twist, the legs' sensors) and the command, and the
//! check that the plant and the controller describe one platform.

use super::allocation::Allocation;
use super::friction::LegSensors;
use nalgebra::{Vector3, Vector6};
use stewart_core::math::{quat_from_rotation_vector, quat_mul, rotation, Quat};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose, Twist};

/// Largest relative disagreement between a received leg length and the
/// length the controller's geometry gives at the received pose: 0.5 %, a
/// millimetre on the lab platform. Measurement noise at 60 dB is a
/// thousandth of that; a base radius off by 1 % is several times it.
pub const LEG_LENGTH_TOLERANCE: f64 = 0.005;

/// How far a base joint moved between two deck poses: a bound on how much
/// any leg length changed with it (a length is 1-Lipschitz in its joints).
pub fn base_joint_travel(geometry: &Geometry, before: &Pose, after: &Pose) -> f64 {
    let (r0, r1) = (rotation(&before.q), rotation(&after.q));
    geometry
        .base
        .iter()
        .map(|b| ((r1 * b + after.p) - (r0 * b + before.p)).norm())
        .fold(0.0, f64::max)
}

/// Checks the plant's leg lengths against the controller's own geometry at
/// the measured pose: `Ok(false)` when none was received (all zero: not
/// connected), `Ok(true)` when all six agree within
/// [`LEG_LENGTH_TOLERANCE`] plus `slack` (m), an error naming the first
/// that does not. `slack` is the base joints' travel over the last
/// exchange: under a Jacobi master the plant's lengths are computed from
/// the deck pose of one exchange before the controller's.
pub fn check_leg_lengths(
    geometry: &Geometry,
    m: &Measurement,
    received: &[f64; 6],
    slack: f64,
) -> Result<bool, String> {
    if received.iter().all(|l| *l == 0.0) {
        return Ok(false);
    }
    let own = Legs::new(geometry, &Pose { p: m.p, q: m.q }, &m.base).length;
    for (k, (got, want)) in received.iter().zip(own.iter()).enumerate() {
        let agrees = (got - want).abs() <= LEG_LENGTH_TOLERANCE * want + slack;
        if !agrees {
            return Err(format!(
                "leg_length[{}] is {got:.6} m, but the controller's geometry (r_T, r_B, phi_T, phi_B, joint_layout) gives {want:.6} m at the received pose and deck pose: the plant and the controller describe different platforms (tolerance {:.1} % plus the deck's {:.2} mm of travel over the last exchange)",
                k + 1,
                LEG_LENGTH_TOLERANCE * 100.0,
                slack * 1e3
            ));
        }
    }
    Ok(true)
}

/// Measured top pose and velocities, and the deck pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    pub p: Vector3<f64>,
    pub v: Vector3<f64>,
    pub q: Quat,
    /// Body-frame angular velocity.
    pub w: Vector3<f64>,
    pub base: Pose,
    /// The deck's velocity and angular velocity, world frame (a motion
    /// reference unit's), for the feedforward.
    pub base_twist: Twist,
    /// The legs' own sensors, for the friction estimate.
    pub legs: LegSensors,
    /// How long before the command's instant the measurement was taken (s):
    /// 0 when the master set it at this communication point; one step when
    /// the master reads the command before it sets the new measurement (a
    /// Jacobi master). The stance the wrench is mapped through is moved
    /// forward by it ([`Measurement::stance`]).
    pub age: f64,
}

impl Measurement {
    /// The platform level and at rest `height` (m) above a deck at rest at
    /// the origin, the legs' sensors unread.
    pub fn at_rest(height: f64) -> Measurement {
        Self {
            p: Vector3::new(0.0, 0.0, height),
            v: Vector3::zeros(),
            q: stewart_core::math::quat_identity(),
            w: Vector3::zeros(),
            base: Pose {
                p: Vector3::zeros(),
                q: stewart_core::math::quat_identity(),
            },
            base_twist: Default::default(),
            legs: Default::default(),
            age: 0.0,
        }
    }

    /// The top and base poses `age` later, each moved with its measured
    /// twist (top: body-frame rate, `q exp(w age)`; deck: world-frame rate,
    /// `exp(w_B age) q_B`): the stance the legs hold when the command
    /// starts to act. Leg forces computed with the Jacobian of a stance one
    /// exchange old would add, with the forces that hold the weight, a
    /// wrench proportional to the platform's rate (docs/controller.md, "The stance the
    /// forces are computed on").
    pub fn stance(&self) -> (Pose, Pose) {
        if self.age == 0.0 {
            return (
                Pose {
                    p: self.p,
                    q: self.q,
                },
                self.base,
            );
        }
        let a = self.age;
        let top = Pose {
            p: self.p + self.v * a,
            q: quat_mul(&self.q, &quat_from_rotation_vector(&(self.w * a))),
        };
        let base = Pose {
            p: self.base.p + self.base_twist.v * a,
            q: quat_mul(
                &quat_from_rotation_vector(&(self.base_twist.w * a)),
                &self.base.q,
            ),
        };
        (top, base)
    }
}

/// What the controller outputs at one instant.
#[derive(Clone, Debug, Default)]
pub struct Command {
    pub leg_force: Vector6<f64>,
    /// Translational control force, world frame, gravity compensation included.
    pub force: Vector3<f64>,
    /// Rotational control torque, body frame.
    pub torque: Vector3<f64>,
    pub position_error: Vector3<f64>,
    /// Vector part of the error quaternion (2.15).
    pub attitude_error: Vector3<f64>,
    /// How the leg forces were kept within the force limit.
    pub allocation: Allocation,
    /// The feedback's wrench before the disturbance estimate and the
    /// feedforward, gravity compensation excluded (world force, body
    /// torque): what the disturbance observer compares the motion with.
    pub feedback: Vector6<f64>,
    /// The disturbance observer's estimate (world force, body torque)
    /// the command subtracted; 0 without an observer.
    pub disturbance: Vector6<f64>,
}
