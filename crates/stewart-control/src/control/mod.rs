//! The dissertation's controllers (chapter 4): plain Rust, no FMI.

pub mod allocation;
pub mod controller;
pub mod coupling;
pub mod design_cache;
pub mod design_store;
pub mod encoders;
pub mod envelope;
pub mod frequency;
pub mod friction;
pub mod internal_model;
pub mod mru;
pub mod mru_pose;
pub mod observer;
pub mod params;
pub mod region;
pub mod robust;
pub mod rotational;
pub mod sampled;
pub mod scaling;
pub mod signals;
pub mod stroke;
pub mod synthesis;
pub mod time_unit;
pub mod translational;
