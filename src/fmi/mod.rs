//! The generic FMI 2.0 co-simulation layer: every model plugs into it
//! through [`model::Model`].

pub mod description;
pub mod export;
pub mod instance;
pub mod model;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod values;
