//! Physics of the plant: plain Rust, no FMI.

pub mod actuator;
pub mod exponential;
pub mod forward;
pub mod geometry;
pub mod kinematics;
pub mod lagrange;
pub mod plant;
pub mod rigid_body;
pub mod sensor;
pub mod stepping;
pub mod watch;
