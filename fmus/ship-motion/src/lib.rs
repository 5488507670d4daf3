//! ShipMotion FMU: maps modelDescription/ShipMotion.xml to [`seakeeping`].

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
pub use model_description::{Parameters, GUID, INFO, MODEL_IDENTIFIER, XML};

fmi2_export::export_model!(INFO, ShipMotionModel::default);

use fmi2_export::Values;
use fmi2_export::{Model, StepError};
use model_description::vr;
use nalgebra::Vector3;
use seakeeping::{FroudeScale, Jonswap, RaoTable, Sea, ShipMotion};
use std::path::Path;
use std::sync::OnceLock;

/// Share of the sea's energy above the RAO table's last frequency beyond
/// which initialization warns (the vessel is taken not to respond there).
pub const UNRESOLVED_ENERGY_WARNING: f64 = 0.05;

#[derive(Default)]
pub struct ShipMotionModel {
    motion: Option<ShipMotion>,
    warnings: Vec<String>,
}

fn generic_vessel() -> &'static RaoTable {
    static TABLE: OnceLock<RaoTable> = OnceLock::new();
    TABLE.get_or_init(RaoTable::generic_vessel)
}

/// The RAO table `rao_file` names, or the shipped one when it is empty.
fn rao_table(p: &Parameters) -> Result<RaoTable, String> {
    let file = &p.rao_file;
    if file.is_empty() {
        return Ok(generic_vessel().clone());
    }
    RaoTable::from_file(Path::new(file)).map_err(|e| format!("parameter 'rao_file': {e}"))
}

/// The sea the parameters select.
pub fn read_sea(p: &Parameters) -> Result<Sea, String> {
    let sea = match p.sea_kind {
        0 => {
            let s = Jonswap::new(p.hs, p.tp, p.gamma);
            let n = usize::try_from(p.n_components).unwrap_or(0);
            let seed = u64::try_from(p.seed).unwrap_or(0);
            s.and_then(|s| Sea::irregular(&s, n, seed))
        }
        1 => Sea::regular(p.wave_amplitude, p.wave_period, 0.0),
        k => {
            return Err(format!(
                "parameter 'sea_kind': {k} is not 0 (JONSWAP) or 1 (regular)"
            ))
        }
    };
    sea.map_err(|e| e.to_string())
}

/// The share of the sea's energy above the table's highest frequency.
fn unresolved_energy(sea: &Sea, table: &RaoTable) -> f64 {
    let top = *table.omegas.last().expect("a table has frequencies");
    let energy = |above: bool| -> f64 {
        sea.components
            .iter()
            .filter(|c| (c.omega > top) == above)
            .map(|c| c.amplitude * c.amplitude)
            .sum()
    };
    let above = energy(true);
    above / (above + energy(false))
}

/// The ship's motion the parameters describe, the warnings it comes with,
/// and the sea's significant wave height (m).
fn read_motion(p: &Parameters) -> Result<(ShipMotion, Vec<String>, f64), String> {
    let sea = read_sea(p)?;
    let table = rao_table(p)?;
    let mean = p.mean_position_ned;
    let scale = FroudeScale::new(p.froude_scale).map_err(|e| e.to_string())?;
    let motion = ShipMotion::new(
        &sea,
        &table,
        p.wave_heading.to_degrees(),
        Vector3::new(mean.x, mean.y, mean.z),
        p.mean_heading,
        scale,
    )
    .and_then(|m| m.with_ramp(p.ramp_duration))
    .map_err(|e| e.to_string())?;
    let share = unresolved_energy(&sea, &table);
    let mut warnings = Vec::new();
    if share > UNRESOLVED_ENERGY_WARNING {
        warnings.push(format!(
            "{:.1} % of the sea's energy lies above {} rad/s, the RAO table's highest frequency, where the vessel is taken not to respond",
            100.0 * share,
            table.omegas.last().expect("a table has frequencies")
        ));
    }
    Ok((motion, warnings, sea.significant_height()))
}

fn write_outputs(m: &ShipMotion, t: f64, v: &mut Values) {
    let s = m.sample(t);
    let three = |x: &nalgebra::Vector6<f64>, k: usize| Vector3::new(x[k], x[k + 1], x[k + 2]);
    v.set_array(vr::COG_POSITION_NED, &three(&s.eta, 0));
    v.set_array(vr::COG_RPY, &three(&s.eta, 3));
    v.set_array(vr::COG_VELOCITY_BODY, &three(&s.nu, 0));
    v.set_array(vr::COG_ANGULAR_VELOCITY_BODY, &three(&s.nu, 3));
    v.set_array(vr::COG_ACCELERATION_BODY, &three(&s.nu_dot, 0));
    v.set_array(vr::COG_ANGULAR_ACCELERATION_BODY, &three(&s.nu_dot, 3));
    v.set_real(vr::WAVE_ELEVATION, s.elevation);
}

impl Model for ShipMotionModel {
    fn initialize(&mut self, t: f64, v: &mut Values) -> Result<(), String> {
        let p = Parameters::from_values(v);
        let (m, warnings, hs) = read_motion(&p)?;
        v.set_real(vr::SEA_HS, hs);
        write_outputs(&m, t, v);
        self.motion = Some(m);
        self.warnings = warnings;
        Ok(())
    }

    fn update_outputs(&mut self, t: f64, v: &mut Values) {
        if let Some(m) = &self.motion {
            write_outputs(m, t, v);
        }
    }

    fn do_step(&mut self, t: f64, h: f64, v: &mut Values) -> Result<(), StepError> {
        let m = self
            .motion
            .as_ref()
            .ok_or("the ship motion is not initialized")?;
        write_outputs(m, t + h, v);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn save_state(&self) -> Vec<u8> {
        Vec::new()
    }

    fn restore_state(&mut self, _t: f64, _saved: &[u8], v: &mut Values) -> Result<(), String> {
        self.motion = Some(read_motion(&Parameters::from_values(v))?.0);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_values_give_the_documented_default_sea() {
        let p = Parameters::default();
        let sea = read_sea(&p).unwrap();
        assert_eq!(sea.components.len(), 300);
        assert!((sea.significant_height() / 2.5 - 1.0).abs() < 0.01);
        assert!((p.wave_heading.to_degrees() - 150.0).abs() < 1e-9);
        let (_, warnings, _) = read_motion(&p).unwrap();
        assert!(warnings.is_empty(), "{warnings:?}");
    }

    #[test]
    fn bad_parameters_and_files_are_named() {
        let p = Parameters {
            sea_kind: 2,
            ..Parameters::default()
        };
        assert!(read_sea(&p)
            .unwrap_err()
            .starts_with("parameter 'sea_kind'"));
        let p = Parameters {
            rao_file: "/nonexistent/rao.csv".into(),
            ..Parameters::default()
        };
        let e = read_motion(&p).unwrap_err();
        assert!(
            e.starts_with("parameter 'rao_file': cannot read /nonexistent/rao.csv"),
            "{e}"
        );
    }

    #[test]
    fn a_short_steep_sea_warns_of_energy_above_the_table() {
        let p = Parameters {
            tp: 2.0,
            hs: 0.3,
            ..Parameters::default()
        };
        let (_, warnings, _) = read_motion(&p).unwrap();
        assert!(
            warnings[0].contains("RAO table's highest frequency"),
            "{warnings:?}"
        );
    }
}
