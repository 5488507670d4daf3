//! What a model provides to the generic FMI layer. Models know nothing of
//! the C ABI: they read and write [`Values`] and return messages that name
//! the variable and the reason.

use crate::description::{ModelInfo, VarType};
use crate::values::Values;

pub trait Model {
    /// Validates parameters and inputs, sets the initial state and writes the
    /// outputs and calculated parameters. Called when initialization values
    /// are read and at `fmi2ExitInitializationMode`.
    fn initialize(&mut self, t: f64, v: &mut Values) -> Result<(), String>;

    /// Recomputes the outputs from the state and the current inputs.
    fn update_outputs(&mut self, t: f64, v: &mut Values);

    /// Brings up to date, just before they are read, outputs the model
    /// computes only when asked for (a costly output few masters read);
    /// `vrs` are the Real value references about to be read. The default
    /// defers nothing.
    fn before_read(&mut self, _vrs: &[u32], _v: &mut Values) -> Result<(), String> {
        Ok(())
    }

    /// Told which values the master has just set (checked and stored), in
    /// any state: a model that must know how old its inputs are counts from
    /// here. The default ignores it.
    fn values_set(&mut self, _ty: VarType, _vrs: &[u32]) {}

    /// Advances from `t` by `h` with the inputs in `v`; writes the outputs.
    fn do_step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), StepError>;

    /// Warnings raised by the last initialization or step, taken once: the
    /// instance logs each with fmi2Warning and returns fmi2Warning.
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// The model's dynamic state, exactly, as bytes (empty before
    /// initialization): a struct through [`crate::saved::to_bytes`].
    fn save_state(&self) -> Vec<u8>;

    /// Restores an initialized model at time `t` from [`Model::save_state`];
    /// `v` holds the values (parameters included) current when it was saved.
    fn restore_state(&mut self, t: f64, saved: &[u8], v: &mut Values) -> Result<(), String>;
}

/// Why a step did not happen.
#[derive(Debug)]
pub enum StepError {
    /// Refused before anything changed (a step the model cannot take within
    /// its bounds): the instance keeps its state, nothing is lost.
    Refused(String),
    /// The computation failed: the instance enters the Error state.
    Failed(String),
}

impl From<String> for StepError {
    fn from(message: String) -> Self {
        Self::Failed(message)
    }
}

impl From<&str> for StepError {
    fn from(message: &str) -> Self {
        Self::Failed(message.to_string())
    }
}

/// One model the library can instantiate.
pub struct ModelEntry {
    pub info: &'static ModelInfo,
    pub create: fn() -> Box<dyn Model>,
}
