//! Scenario files (`scenarios/*.toml`): which parameters of the three FMUs
//! differ from their start values, how long to run, and whether the
//! controller reads the plant's sensor outputs. Every name is checked
//! against the modelDescriptions, so a typo is an error, not a silent no-op.

use crate::{base_motion, ship_deck, ship_motion, stewart_controller, stewart_platform};
use fmi2_export::description::{Causality, ModelInfo, VarType};

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub stop_time: f64,
    pub step: f64,
    /// Points are recorded every this many steps (`record_interval` in the
    /// file, seconds, a multiple of `step`; default every step): long sea
    /// runs keep their records small.
    pub record_every: usize,
    /// The controller reads `p_meas`, `q_meas`, `v_meas`, `w_meas`.
    pub measured: bool,
    pub deck: Vec<(String, Value)>,
    pub plant: Vec<(String, Value)>,
    pub controller: Vec<(String, Value)>,
    /// A ship in the loop: ShipMotion's settings (`[ship]`) and ShipDeck's
    /// (`[ship_deck]`); ShipDeck then drives the platform in BaseMotion's place.
    pub ship: Option<Ship>,
}

/// The ShipMotion -> ShipDeck chain of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Ship {
    pub motion: Vec<(String, Value)>,
    pub deck: Vec<(String, Value)>,
}

fn settings(
    table: Option<&toml::Value>,
    info: &ModelInfo,
    section: &str,
) -> Result<Vec<(String, Value)>, String> {
    let Some(table) = table else {
        return Ok(Vec::new());
    };
    let table = table
        .as_table()
        .ok_or_else(|| format!("[{section}] must be a table"))?;
    let mut out = Vec::new();
    for (key, value) in table {
        let var = info.named(key).ok_or_else(|| {
            format!(
                "[{section}] {key}: {} has no such variable",
                info.model_identifier
            )
        })?;
        if var.causality != Causality::Parameter {
            return Err(format!(
                "[{section}] {key}: not a parameter of {}",
                info.model_identifier
            ));
        }
        let v = match (var.ty, value) {
            (VarType::Real, toml::Value::Float(x)) => Value::Real(*x),
            (VarType::Real, toml::Value::Integer(i)) => Value::Real(*i as f64),
            (VarType::Integer, toml::Value::Integer(i)) => Value::Integer(
                i32::try_from(*i).map_err(|_| format!("[{section}] {key}: {i} is out of range"))?,
            ),
            _ => {
                return Err(format!(
                    "[{section}] {key}: expected a {:?} value, got {value}",
                    var.ty
                ))
            }
        };
        out.push((key.clone(), v));
    }
    Ok(out)
}

impl Scenario {
    pub fn parse(text: &str) -> Result<Self, String> {
        let doc: toml::Table = text.parse().map_err(|e| format!("not valid TOML: {e}"))?;
        for key in doc.keys() {
            if ![
                "name",
                "stop_time",
                "step",
                "record_interval",
                "measured",
                "deck",
                "plant",
                "controller",
                "ship",
                "ship_deck",
            ]
            .contains(&key.as_str())
            {
                return Err(format!("unknown key '{key}'"));
            }
        }
        let num = |k: &str, default: f64| -> Result<f64, String> {
            match doc.get(k) {
                None => Ok(default),
                Some(toml::Value::Float(x)) => Ok(*x),
                Some(toml::Value::Integer(i)) => Ok(*i as f64),
                Some(v) => Err(format!("{k} must be a number, got {v}")),
            }
        };
        let (stop_time, step) = (num("stop_time", 20.0)?, num("step", 1e-3)?);
        if !(stop_time > 0.0 && step > 0.0 && step <= stop_time) {
            return Err(format!(
                "need 0 < step <= stop_time, got step {step}, stop_time {stop_time}"
            ));
        }
        let ship = match (doc.get("ship"), doc.get("ship_deck")) {
            (None, None) => None,
            (None, Some(_)) => return Err("[ship_deck] needs a [ship] section".into()),
            (Some(m), d) => {
                if doc.contains_key("deck") {
                    return Err("[deck] (BaseMotion) and [ship] exclude each other: with a ship in the loop ShipDeck drives the platform".into());
                }
                Some(Ship {
                    motion: settings(Some(m), &ship_motion::INFO, "ship")?,
                    deck: settings(d, &ship_deck::INFO, "ship_deck")?,
                })
            }
        };
        let interval = num("record_interval", step)?;
        let every = (interval / step).round();
        if !(every >= 1.0
            && (every * step - interval).abs() <= 1e-9 * interval
            && interval <= stop_time)
        {
            return Err(format!(
                "record_interval must be a whole multiple of step ({step} s) up to stop_time, got {interval}"
            ));
        }
        Ok(Self {
            ship,
            record_every: every as usize,
            name: doc
                .get("name")
                .and_then(|v| v.as_str())
                .unwrap_or("unnamed")
                .to_string(),
            stop_time,
            step,
            measured: doc
                .get("measured")
                .and_then(|v| v.as_bool())
                .unwrap_or(false),
            deck: settings(doc.get("deck"), &base_motion::INFO, "deck")?,
            plant: settings(doc.get("plant"), &stewart_platform::INFO, "plant")?,
            controller: settings(
                doc.get("controller"),
                &stewart_controller::INFO,
                "controller",
            )?,
        })
    }

    /// The same scenario with the controller in its uncontrolled mode
    /// (mode 2: gravity compensated through the current Jacobian with the
    /// nominal mass, docs/dissertation.md, note 19) and its other settings dropped: the
    /// baseline every controlled case is measured against.
    pub fn uncontrolled(&self) -> Self {
        let base = self.name.split(", ").next().unwrap_or(&self.name);
        Self {
            name: format!("{base}, uncontrolled"),
            controller: vec![("mode".to_string(), Value::Integer(2))],
            ..self.clone()
        }
    }

    /// The controller's reference stance, `p_ref` (m) and `rpy_ref` (rad):
    /// inputs no scenario sets, so their modelDescription start values.
    pub fn reference(&self) -> ([f64; 3], [f64; 3]) {
        let start = |name: String| {
            stewart_controller::INFO
                .named(&name)
                .and_then(|v| v.start)
                .unwrap_or(0.0)
        };
        (
            std::array::from_fn(|i| start(format!("p_ref[{}]", i + 1))),
            std::array::from_fn(|i| start(format!("rpy_ref[{}]", i + 1))),
        )
    }

    /// The plant's Real parameter `name`: the scenario's value, or the
    /// modelDescription's start value.
    pub fn plant_real(&self, name: &str) -> f64 {
        let set = self.plant.iter().find(|(n, _)| n == name).map(|(_, v)| v);
        match set {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(i)) => f64::from(*i),
            None => stewart_platform::INFO
                .named(name)
                .and_then(|v| v.start)
                .unwrap_or(f64::NAN),
        }
    }

    pub fn load(path: &std::path::Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_scenario_parses() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        let mut n = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                Scenario::load(&path).unwrap();
                n += 1;
            }
        }
        assert!(n >= 8);
    }

    #[test]
    fn typos_and_wrong_types_are_errors() {
        assert!(Scenario::parse("[plant]\nleg_fricton = 3.0")
            .unwrap_err()
            .contains("no such variable"));
        assert!(Scenario::parse("[controller]\nmode = 0.5")
            .unwrap_err()
            .contains("Integer"));
        assert!(Scenario::parse("[plant]\n\"p[1]\" = 0.5")
            .unwrap_err()
            .contains("not a parameter"));
        assert!(Scenario::parse("stop = 1")
            .unwrap_err()
            .contains("unknown key"));
        let s = Scenario::parse("measured = true\n[plant]\nleg_friction = 25\n").unwrap();
        assert_eq!(
            s.plant,
            vec![("leg_friction".to_string(), Value::Real(25.0))]
        );
        assert!(s.measured && s.stop_time == 20.0 && s.record_every == 1);
        assert_eq!(
            Scenario::parse("record_interval = 0.01")
                .unwrap()
                .record_every,
            10
        );
        assert!(Scenario::parse("record_interval = 0.0015")
            .unwrap_err()
            .contains("whole multiple"));
        assert!(Scenario::parse("[ship]\nhs = 1.0\n[deck]\npreset = 1")
            .unwrap_err()
            .contains("exclude each other"));
        assert!(Scenario::parse("[ship_deck]\nslow_motion_period = 5.0")
            .unwrap_err()
            .contains("needs a [ship]"));
    }

    #[test]
    fn the_uncontrolled_twin_keeps_deck_and_plant() {
        let s = Scenario::parse("name = \"X: payload, IDC\"\n[deck]\npreset = 2\n[plant]\npayload_m = 1.5\n[controller]\nmode = 1\nKp = 3.0\n").unwrap();
        let u = s.uncontrolled();
        assert_eq!(u.name, "X: payload, uncontrolled");
        assert_eq!((u.deck.clone(), u.plant.clone()), (s.deck, s.plant));
        assert_eq!(u.controller, vec![("mode".to_string(), Value::Integer(2))]);
        assert_eq!(u.reference(), ([0.0, 0.0, 0.18], [0.0; 3]));
    }
}
