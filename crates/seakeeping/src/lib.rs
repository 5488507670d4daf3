//! The sea and the ship that carries the platform: an irregular long-crested
//! sea from a JONSWAP spectrum, the vessel's wave-frequency motion at its
//! centre of gravity through RAO tables, in ship conventions (Fossen: NED,
//! roll-pitch-yaw, body-frame velocities), Froude-scaled on request.

pub mod mount;
pub mod rao;
pub mod spectrum;
pub mod vessel;
pub mod waves;

pub use mount::{Mount, SlowMotion};
pub use rao::RaoTable;
pub use spectrum::Jonswap;
pub use vessel::{FroudeScale, ShipMotion, ShipState};
pub use waves::{Sea, WaveComponent};

/// Gravity used for wave dispersion and Froude scaling (m/s^2).
pub const GRAVITY: f64 = 9.81;
