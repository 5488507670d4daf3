//! The `stewart` master: packages the three FMUs, couples them (in-process or,
//! from the `stewart` binary, through the FMI C ABI) and reads what a run
//! recorded. The models themselves live in their own crates: physics in
//! `stewart-core`, control in `stewart-control`, each FMU in `fmus/`, the
//! generic FMI layer in `fmi2-export`.

pub mod analysis;
pub mod cosim;
pub mod metrics;
pub mod package;
pub mod scenario;

pub use base_motion_fmu as base_motion;
pub use stewart_controller_fmu as stewart_controller;
pub use stewart_platform_fmu as stewart_platform;

use fmi2_export::ModelInfo;

/// The three models of the system, as their modelDescriptions describe them.
pub static MODELS: [&ModelInfo; 3] = [
    &stewart_platform::INFO,
    &base_motion::INFO,
    &stewart_controller::INFO,
];
