//! One case of a sweep: a scenario with settings applied, run once, and
//! the figures a map is drawn from, as one JSON object (`stewart case`).
//! A case that an FMU refuses or that stops is a result too: it carries
//! the FMU's reason.

use crate::analysis::{Errors, SeaFigures, Summary};
use crate::master::cosim::Recording;
use crate::master::scenario::Scenario;
use serde::Serialize;

/// What one run leaves, over its steady-state window (the second half).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseFigures {
    /// RMS of |e_p| (m) and of the attitude error (rad).
    pub position_rms: f64,
    pub attitude_rms: f64,
    /// Largest |e_p| (m) and attitude error (rad).
    pub position_max: f64,
    pub attitude_max: f64,
    /// Largest |commanded leg force| over the whole run (N) and as a
    /// fraction of the force limit.
    pub max_force: f64,
    pub force_used: f64,
    /// Largest excursion from mid-stroke over half the stroke (1: an end stop).
    pub stroke_used: f64,
    /// RMS of the deck's position (m) and attitude (rad) at the mount.
    pub deck_position_rms: f64,
    pub deck_attitude_rms: f64,
    /// 1 in the lab, the model scale of a Froude-scaled ship run.
    pub froude_scale: f64,
    /// The largest share of each degree of freedom's compensation the
    /// reference governor gave up over the window (0: held throughout).
    pub gave_way_surge: f64,
    pub gave_way_sway: f64,
    pub gave_way_heave: f64,
    pub gave_way_roll: f64,
    pub gave_way_pitch: f64,
    pub gave_way_yaw: f64,
}

impl CaseFigures {
    pub fn of(sc: &Scenario, rec: &Recording) -> Result<Self, String> {
        let errors = Errors::of(rec, sc.reference())?;
        let summary = Summary::of(&errors);
        let stroke = (sc.plant_real("stroke_min"), sc.plant_real("stroke_max"));
        let scale = sc.ship.as_ref().map_or(1.0, |s| s.froude_scale());
        let sea = SeaFigures::of(rec, &summary, stroke, sc.plant_real("force_limit"), scale)?;
        Ok(Self {
            position_rms: summary.position_rms,
            attitude_rms: summary.attitude_rms,
            position_max: sea.residual_position_max,
            attitude_max: sea.residual_attitude_max,
            max_force: summary.max_force,
            force_used: sea.force_used,
            stroke_used: sea.stroke_used,
            deck_position_rms: sea.deck_position_rms,
            deck_attitude_rms: sea.deck_attitude_rms,
            froude_scale: scale,
            gave_way_surge: sea.given_way[0],
            gave_way_sway: sea.given_way[1],
            gave_way_heave: sea.given_way[2],
            gave_way_roll: sea.given_way[3],
            gave_way_pitch: sea.given_way[4],
            gave_way_yaw: sea.given_way[5],
        })
    }
}

/// The JSON line `stewart case` prints: `status` "ok" with the figures, or
/// "failed" with the reason (an FMU's refusal, a stopped run, a setting
/// the scenario does not have).
pub fn json_line(outcome: &Result<CaseFigures, String>, wall_time: f64) -> String {
    let mut map = match outcome {
        Ok(f) => match serde_json::to_value(f) {
            Ok(serde_json::Value::Object(m)) => m,
            _ => serde_json::Map::new(),
        },
        Err(why) => {
            let mut m = serde_json::Map::new();
            m.insert("reason".into(), why.clone().into());
            m
        }
    };
    let status = if outcome.is_ok() { "ok" } else { "failed" };
    map.insert("status".into(), status.into());
    map.insert("wall_time".into(), wall_time.into());
    serde_json::Value::Object(map).to_string()
}
