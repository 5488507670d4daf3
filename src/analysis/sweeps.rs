//! What a sweep (scripts/sweep.py) leaves: its `results.csv`, one row per
//! case with the settings that vary, the variant (controlled or the
//! uncontrolled twin), the status and the figures of `stewart case`.

use std::collections::BTreeMap;
use std::path::Path;

/// One finished case of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepCase {
    pub variant: String,
    /// Every setting of the case that is a number, by its sweep key
    /// (`ship.hs`, `plant.leg_friction`).
    pub settings: BTreeMap<String, f64>,
    /// "ok", or "failed" (an FMU's refusal, a stopped run) with `reason`.
    pub status: String,
    pub reason: String,
    /// The figures of [`crate::master::case::CaseFigures`] by name.
    pub figures: BTreeMap<String, f64>,
}

impl SweepCase {
    pub fn setting(&self, key: &str) -> Option<f64> {
        self.settings.get(key).copied()
    }

    pub fn figure(&self, name: &str) -> f64 {
        self.figures.get(name).copied().unwrap_or(f64::NAN)
    }

    pub fn ok(&self) -> bool {
        self.status == "ok"
    }
}

/// The figure columns of results.csv.
const FIGURES: [&str; 16] = [
    "position_rms",
    "attitude_rms",
    "position_max",
    "attitude_max",
    "max_force",
    "force_used",
    "stroke_used",
    "deck_position_rms",
    "deck_attitude_rms",
    "froude_scale",
    "gave_way_surge",
    "gave_way_sway",
    "gave_way_heave",
    "gave_way_roll",
    "gave_way_pitch",
    "gave_way_yaw",
];

/// The cases in `dir/results.csv`; `Ok(None)` when the sweep has not run.
pub fn read(dir: &Path) -> Result<Option<Vec<SweepCase>>, String> {
    let path = dir.join("results.csv");
    if !path.exists() {
        return Ok(None);
    }
    let what = |e: csv::Error| format!("{}: {e}", path.display());
    let mut reader = csv::Reader::from_path(&path).map_err(what)?;
    let header: Vec<String> = reader
        .headers()
        .map_err(what)?
        .iter()
        .map(String::from)
        .collect();
    let column = |name: &str| header.iter().position(|h| h == name);
    let (Some(first), Some(status)) = (column("sample"), column("status")) else {
        return Err(format!("{}: no sample and status columns", path.display()));
    };
    let mut cases = Vec::new();
    for row in reader.records() {
        let row = row.map_err(what)?;
        let get = |i: usize| row.get(i).unwrap_or("");
        let number = |i: usize| get(i).parse::<f64>().ok();
        let settings = (first + 1..status)
            .filter_map(|i| number(i).map(|x| (header[i].clone(), x)))
            .collect();
        let figures = FIGURES
            .iter()
            .filter_map(|f| column(f).and_then(number).map(|x| (f.to_string(), x)))
            .collect();
        cases.push(SweepCase {
            variant: column("variant").map(get).unwrap_or("").to_string(),
            settings,
            status: get(status).to_string(),
            reason: column("reason").map(get).unwrap_or("").to_string(),
            figures,
        });
    }
    Ok(Some(cases))
}

/// The distinct values of `key` over the cases, ascending.
pub fn values(cases: &[SweepCase], key: &str) -> Vec<f64> {
    let mut v: Vec<f64> = cases.iter().filter_map(|c| c.setting(key)).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The case of `variant` whose settings match every (key, value).
pub fn find<'a>(
    cases: &'a [SweepCase],
    variant: &str,
    at: &[(&str, f64)],
) -> Option<&'a SweepCase> {
    cases
        .iter()
        .find(|c| c.variant == variant && at.iter().all(|(k, v)| c.setting(k) == Some(*v)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_results_table_reads_back_with_its_settings_figures_and_failures() {
        let dir = std::env::temp_dir().join(format!("sweep_read_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(read(&dir).unwrap(), None);
        std::fs::write(
            dir.join("results.csv"),
            "id,variant,sample,plant.leg_friction,ship.hs,status,position_rms,attitude_rms,position_max,attitude_max,max_force,force_used,stroke_used,deck_position_rms,deck_attitude_rms,froude_scale,wall_time,reason\n\
             a,controlled,,50.0,1.0,ok,6.4e-05,0.001,1e-4,0.002,5.6,0.01,0.84,0.01,0.17,25.0,0.9,\n\
             b,uncontrolled,,10.0,2.0,failed,,,,,,,,,,,0.1,\"plant: 'm' outside [0.001, 1000000]\"\n",
        )
        .unwrap();
        let cases = read(&dir).unwrap().unwrap();
        assert_eq!(cases.len(), 2);
        assert!(cases[0].ok() && !cases[1].ok());
        assert_eq!(cases[0].figure("position_rms"), 6.4e-5);
        assert!(cases[1].figure("position_rms").is_nan());
        assert!(cases[1].reason.contains("'m'"));
        assert_eq!(values(&cases, "ship.hs"), vec![1.0, 2.0]);
        let b = find(&cases, "uncontrolled", &[("plant.leg_friction", 10.0)]).unwrap();
        assert_eq!(b.setting("ship.hs"), Some(2.0));
        assert!(find(&cases, "controlled", &[("plant.leg_friction", 10.0)]).is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
