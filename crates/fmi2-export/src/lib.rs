//! The generic FMI 2.0 Co-Simulation export layer. It knows no model: a
//! model crate implements [`Model`], generates its variable table from its
//! modelDescription with `fmi2-codegen`, and registers itself with
//! [`export_model!`]. Built as a cdylib, that crate is one FMU binary whose
//! only exported symbols are the FMI 2.0 functions of [`export`].
//!
//! - [`state`]: the one table of allowed calls per state;
//! - [`export`]: the C functions, the one entry guard (state check, panic
//!   containment, logging, status escalation); the only `unsafe` code;
//! - [`instance`]: lifecycle, value access with range checks, logging;
//! - [`snapshot`]: FMU states and their serialization.

pub mod description;
pub mod export;
pub mod instance;
pub mod model;
pub mod saved;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod values;

pub use description::{ModelInfo, VarType};
pub use model::{Model, ModelEntry, StepError};
pub use values::Values;

#[doc(hidden)]
pub use linkme;

/// Every model linked into this binary, gathered by the linker from the
/// [`export_model!`] of each model crate: one in an FMU library, all of them
/// in a master that links the model crates for in-process runs.
#[linkme::distributed_slice]
pub static MODELS: [ModelEntry];

/// The registered model whose modelDescription has this GUID.
pub fn model_for_guid(guid: &str) -> Option<&'static ModelEntry> {
    MODELS.iter().find(|e| e.info.guid == guid)
}

/// The registered model with this model identifier.
pub fn model_named(model_identifier: &str) -> Option<&'static ModelEntry> {
    MODELS
        .iter()
        .find(|e| e.info.model_identifier == model_identifier)
}

/// Registers a model with the FMI layer: `export_model!(INFO, MyModel::default)`
/// where `INFO` is the generated [`ModelInfo`] and the second argument makes a
/// fresh instance of a type implementing [`Model`].
#[macro_export]
macro_rules! export_model {
    ($info:expr, $create:expr) => {
        #[$crate::linkme::distributed_slice($crate::MODELS)]
        #[linkme(crate = $crate::linkme)]
        static FMI2_EXPORT_MODEL: $crate::ModelEntry = $crate::ModelEntry {
            info: &$info,
            create: || ::std::boxed::Box::new(($create)()),
        };
    };
}
