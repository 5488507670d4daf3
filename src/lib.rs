//! The `stewart` master: packages the FMUs, couples them (in-process or,
//! from the `stewart` binary, through the FMI C ABI) and reads what a run
//! recorded. The models themselves live in their own crates: physics in
//! `stewart-core`, control in `stewart-control`, each FMU in `fmus/`, the
//! generic FMI layer in `fmi2-export`.

/// What a run's records say: errors, figures, spectra, sweeps' results.
pub mod analysis;
/// The master: the coupled system and its one loop, scenarios, cases,
/// records, and the FMUs over the FMI C ABI.
pub mod master;
/// The FMU archives, the SSP and OSP files, and the variables page.
pub mod package;

pub use base_motion_fmu as base_motion;
pub use ship_deck_fmu as ship_deck;
pub use ship_motion_fmu as ship_motion;
pub use stewart_controller_fmu as stewart_controller;
pub use stewart_platform_fmu as stewart_platform;

use fmi2_export::ModelInfo;

/// The models of the system, as their modelDescriptions describe them.
pub static MODELS: [&ModelInfo; 5] = [
    &stewart_platform::INFO,
    &base_motion::INFO,
    &stewart_controller::INFO,
    &ship_motion::INFO,
    &ship_deck::INFO,
];

/// The model of `model_identifier` among [`MODELS`].
pub fn model_info(model_identifier: &str) -> &'static ModelInfo {
    MODELS
        .iter()
        .find(|i| i.model_identifier == model_identifier)
        .expect("one of the models")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The master links the three FMU crates: each registered itself with
    /// the FMI layer exactly once, under its GUID and model identifier.
    #[test]
    fn every_model_is_registered_once() {
        assert_eq!(fmi2_export::MODELS.len(), MODELS.len());
        for info in MODELS {
            let entry = fmi2_export::model_for_guid(info.guid).expect("registered");
            assert_eq!(entry.info.model_identifier, info.model_identifier);
            assert!(fmi2_export::model_named(info.model_identifier).is_some());
        }
        assert!(fmi2_export::model_for_guid("{not-a-guid}").is_none());
    }
}
