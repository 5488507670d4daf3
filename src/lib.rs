//! Ship-mounted Stewart platform, its deck motion and its controller as FMI
//! 2.0 co-simulation units.
//!
//! The physics ([`physics`], [`motion`], [`math`]) is plain Rust with no FMI
//! in it. [`fmi`] is the one generic FMI 2.0 layer every model in [`models`]
//! plugs into. [`package`] writes the `.fmu` archives. [`cosim`] couples the
//! three units (in-process or, from the `stewart` binary, through the C ABI)
//! and [`analysis`] reads what a run recorded.

pub mod analysis;
pub mod control;
pub mod cosim;
pub mod fmi;
pub mod lmi;
pub mod math;
pub mod metrics;
pub mod models;
pub mod motion;
pub mod package;
pub mod physics;
pub mod scenario;
