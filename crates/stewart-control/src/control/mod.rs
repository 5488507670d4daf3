//! The dissertation's controllers (chapter 4): plain Rust, no FMI.

pub mod allocation;
pub mod controller;
pub mod design_cache;
pub mod design_store;
pub mod frequency;
pub mod friction;
pub mod mru;
pub mod observer;
pub mod region;
pub mod robust;
pub mod rotational;
pub mod sampled;
pub mod scaling;
pub mod stroke;
pub mod translational;
