//! The models as FMUs: each maps its variables (generated from its
//! modelDescription) to a physics module and implements [`Model`].

mod base_motion_fmu;
mod controller_fmu;
mod plant_fmu;

use crate::fmi::model::ModelEntry;

// Start values are the XML's literal numbers (pi/4 and the like among them).
#[allow(clippy::approx_constant)]
mod generated {
    include!(concat!(env!("OUT_DIR"), "/model_descriptions.rs"));
}
pub use generated::*;

pub use base_motion_fmu::BaseMotionModel;
pub use controller_fmu::ControllerModel;
pub use plant_fmu::PlantModel;

pub static ENTRIES: &[ModelEntry] = &[
    ModelEntry {
        info: &stewart_platform::INFO,
        create: || Box::new(PlantModel::default()),
    },
    ModelEntry {
        info: &base_motion::INFO,
        create: || Box::new(BaseMotionModel::default()),
    },
    ModelEntry {
        info: &stewart_controller::INFO,
        create: || Box::new(ControllerModel::default()),
    },
];

/// The model a GUID names (fmi2Instantiate dispatches on it).
pub fn entry_for_guid(guid: &str) -> Option<&'static ModelEntry> {
    ENTRIES.iter().find(|e| e.info.guid == guid)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_described_model_has_an_entry() {
        assert_eq!(ALL.len(), ENTRIES.len());
        for info in ALL {
            assert!(
                entry_for_guid(info.guid).is_some(),
                "{}",
                info.model_identifier
            );
        }
    }
}
