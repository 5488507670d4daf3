//! Scenario files (`scenarios/*.toml`): which parameters of the three FMUs
//! differ from their start values, how long to run, and whether the
//! controller reads the plant's sensor outputs. Every name is checked
//! against the modelDescriptions, so a typo is an error, not a silent no-op.

use crate::master::sensors::{Sensors, Setting};
use crate::{base_motion, ship_deck, ship_motion, stewart_controller, stewart_platform};
use fmi2_export::description::{Causality, ModelInfo, VarType};

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    /// A String parameter (ShipMotion's `rao_file`): a file path, relative
    /// to the scenario file's directory when the scenario is loaded from one.
    Text(String),
}

impl Value {
    /// The FMI type name and the value as XML attribute text (OSP initial
    /// values, SSP parameter sets).
    pub fn xml(&self) -> (&'static str, String) {
        match self {
            Value::Real(x) => ("Real", format!("{x:?}")),
            Value::Integer(i) => ("Integer", i.to_string()),
            Value::Text(x) => ("String", x.clone()),
        }
    }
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
    /// How the master exchanges values at each communication point.
    pub exchange: Exchange,
    pub deck: Vec<(String, Value)>,
    /// The platform described once (`[platform]`, keys of [`PLATFORM`]):
    /// applied to the plant and the controller before their own sections,
    /// which may then set an off-design value for one of them.
    pub platform: Vec<(String, Value)>,
    pub plant: Vec<(String, Value)>,
    pub controller: Vec<(String, Value)>,
    /// A ship in the loop: ShipMotion's settings (`[ship]`) and ShipDeck's
    /// (`[ship_deck]`); ShipDeck then drives the platform in BaseMotion's place.
    pub ship: Option<Ship>,
    /// The controller's sensors (`sensors`, [`Sensors`]).
    pub sensors: Sensors,
}

/// The order in which a master moves values between the units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exchange {
    /// Gauss-Seidel: each unit's inputs are set from outputs read after the
    /// units before it got theirs (the deck, the plant, the controller, the
    /// leg forces back to the plant): the controller's direct feedthrough
    /// reaches the plant in the same communication point.
    Ordered,
    /// Every output read before any input is set (libcosim, Ecos): the leg
    /// forces the plant gets were computed from the previous point's
    /// measurement.
    Jacobi,
}

impl Exchange {
    fn parse(v: Option<&toml::Value>) -> Result<Self, String> {
        match v.map(|v| v.as_str()) {
            None | Some(Some("ordered")) => Ok(Self::Ordered),
            Some(Some("jacobi")) => Ok(Self::Jacobi),
            _ => Err(format!(
                "exchange must be \"ordered\" or \"jacobi\", got {}",
                v.map(|v| v.to_string()).unwrap_or_default()
            )),
        }
    }
}

/// The platform table: each key, the plant variables and the controller
/// variables it sets. Geometry, mass and inertia, gravity and the home
/// height go to both; the leg friction is the plant's and the controller's
/// design value; the actuators' stroke and force are the plant's alone.
pub const PLATFORM: [(&str, &[&str], &[&str]); 15] = [
    ("r_T", &["r_T"], &["r_T"]),
    ("r_B", &["r_B"], &["r_B"]),
    ("phi_T", &["phi_T"], &["phi_T"]),
    ("phi_B", &["phi_B"], &["phi_B"]),
    ("joint_layout", &["joint_layout"], &["joint_layout"]),
    ("m", &["m"], &["m"]),
    ("I_xx", &["I_xx"], &["I_xx"]),
    ("I_yy", &["I_yy"], &["I_yy"]),
    ("I_zz", &["I_zz"], &["I_zz"]),
    ("g", &["g"], &["g"]),
    ("home_height", &["p0[3]"], &["p_ref[3]"]),
    (
        "leg_friction",
        &["leg_friction"],
        &["design_friction", "feedforward_friction"],
    ),
    ("stroke_min", &["stroke_min"], &["stroke_min"]),
    ("stroke_max", &["stroke_max"], &["stroke_max"]),
    ("force_limit", &["force_limit"], &["force_limit"]),
];

/// `[platform]`: every key one of [`PLATFORM`]'s, typed as the plant's variable.
fn platform_settings(table: Option<&toml::Value>) -> Result<Vec<(String, Value)>, String> {
    let Some(table) = table else {
        return Ok(Vec::new());
    };
    let table = table.as_table().ok_or("[platform] must be a table")?;
    let mut out = Vec::new();
    for (key, value) in table {
        let (_, plant, _) = PLATFORM.iter().find(|(k, _, _)| k == key).ok_or_else(|| {
            let keys: Vec<&str> = PLATFORM.iter().map(|p| p.0).collect();
            format!(
                "[platform] {key}: not a platform key (one of {})",
                keys.join(", ")
            )
        })?;
        let var = stewart_platform::INFO
            .named(plant[0])
            .ok_or_else(|| format!("[platform] {key}: the plant has no {}", plant[0]))?;
        out.push((
            key.clone(),
            typed(var.ty, value, &format!("[platform] {key}"))?,
        ));
    }
    Ok(out)
}

/// The numeric parameter `name` as `settings` leave it (the last setting
/// wins), or its start value in `info`; NaN for a name with neither.
fn real_setting(settings: &[(String, Value)], info: &ModelInfo, name: &str) -> f64 {
    match settings
        .iter()
        .rev()
        .find(|(n, _)| n == name)
        .map(|(_, v)| v)
    {
        Some(Value::Real(x)) => *x,
        Some(Value::Integer(i)) => f64::from(*i),
        Some(Value::Text(_)) => f64::NAN,
        None => info.named(name).and_then(|v| v.start).unwrap_or(f64::NAN),
    }
}

/// The ShipMotion -> ShipDeck chain of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Ship {
    pub motion: Vec<(String, Value)>,
    pub deck: Vec<(String, Value)>,
    /// The master wires the ship's pose alone into ShipDeck
    /// (`ship_wiring = "pose"`), as a ship model that gives no velocities
    /// is wired; otherwise every same-name output (`"full"`, the default).
    pub pose_only: bool,
}

impl Ship {
    /// ShipMotion's Real parameter `name`: the scenario's value, or the
    /// modelDescription's start value.
    pub fn motion_real(&self, name: &str) -> f64 {
        real_setting(&self.motion, &ship_motion::INFO, name)
    }

    /// The Froude scale the ship's motion is seen at (1 = full scale).
    pub fn froude_scale(&self) -> f64 {
        self.motion_real("froude_scale")
    }
}

/// A TOML value as the variable type `ty` takes it; `at` names the setting
/// in the error.
fn typed(ty: VarType, value: &toml::Value, at: &str) -> Result<Value, String> {
    match (ty, value) {
        (VarType::Real, toml::Value::Float(x)) => Ok(Value::Real(*x)),
        (VarType::Real, toml::Value::Integer(i)) => Ok(Value::Real(*i as f64)),
        (VarType::Integer, toml::Value::Integer(i)) => i32::try_from(*i)
            .map(Value::Integer)
            .map_err(|_| format!("{at}: {i} is out of range")),
        (VarType::String, toml::Value::String(x)) => Ok(Value::Text(x.clone())),
        _ => Err(format!("{at}: expected a {ty:?} value, got {value}")),
    }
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
        out.push((
            key.clone(),
            typed(var.ty, value, &format!("[{section}] {key}"))?,
        ));
    }
    Ok(out)
}

/// Applies `KEY=VALUE` settings to a scenario's TOML: `KEY` is a top-level
/// key (`stop_time`) or `section.variable` (`plant.leg_friction`,
/// `ship_deck.mount_position_body[1]`); `VALUE` is a TOML value (`30`,
/// `0.5`, `true`, `"text"`). A section that is not there is created.
pub fn apply_settings(doc: &mut toml::Table, settings: &[String]) -> Result<(), String> {
    for s in settings {
        let (key, text) = s
            .split_once('=')
            .ok_or_else(|| format!("setting '{s}' is not KEY=VALUE"))?;
        let value: toml::Value = format!("v = {}", text.trim())
            .parse::<toml::Table>()
            .ok()
            .and_then(|mut t| t.remove("v"))
            .ok_or_else(|| format!("setting '{s}': '{}' is not a TOML value", text.trim()))?;
        match key.trim().split_once('.') {
            None => {
                doc.insert(key.trim().to_string(), value);
            }
            Some((section, name)) => {
                let table = doc
                    .entry(section.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
                    .as_table_mut()
                    .ok_or_else(|| format!("setting '{s}': '{section}' is not a section"))?;
                table.insert(name.trim().trim_matches('"').to_string(), value);
            }
        }
    }
    Ok(())
}

impl Scenario {
    pub fn parse(text: &str) -> Result<Self, String> {
        let doc: toml::Table = text.parse().map_err(|e| format!("not valid TOML: {e}"))?;
        Self::from_table(doc)
    }

    fn from_table(doc: toml::Table) -> Result<Self, String> {
        for key in doc.keys() {
            if ![
                "name",
                "stop_time",
                "step",
                "record_interval",
                "measured",
                "exchange",
                "deck",
                "platform",
                "plant",
                "controller",
                "ship",
                "ship_deck",
                "ship_wiring",
                "sensors",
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
                    pose_only: match doc.get("ship_wiring").map(|v| v.as_str()) {
                        None | Some(Some("full")) => false,
                        Some(Some("pose")) => true,
                        Some(_) => {
                            return Err(format!(
                                "ship_wiring must be \"full\" or \"pose\", got {}",
                                doc["ship_wiring"]
                            ))
                        }
                    },
                })
            }
        };
        if ship.is_none() && doc.contains_key("ship_wiring") {
            return Err("ship_wiring needs a [ship] section".into());
        }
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
            exchange: Exchange::parse(doc.get("exchange"))?,
            deck: settings(doc.get("deck"), &base_motion::INFO, "deck")?,
            platform: platform_settings(doc.get("platform"))?,
            plant: settings(doc.get("plant"), &stewart_platform::INFO, "plant")?,
            controller: settings(
                doc.get("controller"),
                &stewart_controller::INFO,
                "controller",
            )?,
            sensors: Sensors::parse(doc.get("sensors"))?,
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

    /// The same scenario on a still sea with its sensors: the ship's waves
    /// replaced by one regular wave of 1 mm (full scale, the smallest
    /// ShipMotion takes) at the peak period, so what is left is what the
    /// sensors' errors alone make the platform do (its sensing floor).
    /// `None` without a ship.
    pub fn still_twin(&self) -> Option<Self> {
        let ship = self.ship.as_ref()?;
        let mut motion = ship.motion.clone();
        let tp = ship.motion_real("tp");
        motion.retain(|(n, _)| n != "sea_kind" && n != "wave_amplitude" && n != "wave_period");
        motion.extend([
            ("sea_kind".to_string(), Value::Integer(1)),
            ("wave_amplitude".to_string(), Value::Real(0.001)),
            ("wave_period".to_string(), Value::Real(tp)),
        ]);
        let base = self.name.split(", ").next().unwrap_or(&self.name);
        Some(Self {
            name: format!("{base}, still sea (sensing floor)"),
            ship: Some(Ship {
                motion,
                ..ship.clone()
            }),
            ..self.clone()
        })
    }

    /// The platform table for one side: (variable, value) for every key set.
    fn platform_for(&self, plant: bool) -> Vec<(String, Value)> {
        let mut out = Vec::new();
        for (key, value) in &self.platform {
            let (_, p, c) = PLATFORM
                .iter()
                .find(|(k, _, _)| k == key)
                .expect("checked at parse");
            for name in if plant { *p } else { *c } {
                out.push((name.to_string(), value.clone()));
            }
        }
        out
    }

    /// What the master sets on the plant: the platform table, then `[plant]`.
    pub fn plant_settings(&self) -> Vec<(String, Value)> {
        let mut out = self.platform_for(true);
        out.extend(self.plant.iter().cloned());
        out
    }

    /// The controller's settings: its design certified at the scenario's
    /// step, the platform table, the sensors at the ship's Froude scale
    /// (full scale without a ship), then `[controller]`.
    pub fn controller_settings(&self) -> Vec<(String, Value)> {
        let mut out = vec![("communication_step".to_string(), Value::Real(self.step))];
        out.extend(self.platform_for(false));
        let scale = self.ship.as_ref().map_or(1.0, Ship::froude_scale);
        out.extend(
            self.sensors
                .controller_settings(scale, self.step)
                .into_iter()
                .map(|(name, value)| {
                    let value = match value {
                        Setting::Real(x) => Value::Real(x),
                        Setting::Integer(i) => Value::Integer(i),
                    };
                    (name, value)
                }),
        );
        out.extend(self.controller.iter().cloned());
        out
    }

    /// The controller's reference stance, `p_ref` (m) and `rpy_ref` (rad):
    /// the platform's home height if the scenario gives one, otherwise the
    /// modelDescription's start values.
    pub fn reference(&self) -> ([f64; 3], [f64; 3]) {
        let set = self.controller_settings();
        let start = |name: String| match set.iter().rev().find(|(n, _)| *n == name) {
            Some((_, Value::Real(x))) => *x,
            _ => stewart_controller::INFO
                .named(&name)
                .and_then(|v| v.start)
                .unwrap_or(0.0),
        };
        (
            std::array::from_fn(|i| start(format!("p_ref[{}]", i + 1))),
            std::array::from_fn(|i| start(format!("rpy_ref[{}]", i + 1))),
        )
    }

    /// The plant's Real parameter `name`: the scenario's value, or the
    /// modelDescription's start value.
    pub fn plant_real(&self, name: &str) -> f64 {
        real_setting(&self.plant_settings(), &stewart_platform::INFO, name)
    }

    pub fn load(path: &std::path::Path) -> Result<Self, String> {
        Self::load_with(path, &[])
    }

    /// [`Self::load`] with `settings` applied first ([`apply_settings`]),
    /// as a sweep varies one scenario.
    pub fn load_with(path: &std::path::Path, settings: &[String]) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut doc: toml::Table = text
            .parse()
            .map_err(|e| format!("{}: not valid TOML: {e}", path.display()))?;
        apply_settings(&mut doc, settings)?;
        let mut sc = Self::from_table(doc).map_err(|e| format!("{}: {e}", path.display()))?;
        let dir = path.parent().unwrap_or(std::path::Path::new("."));
        sc.resolve_files(dir);
        Ok(sc)
    }

    /// Makes every relative, non-empty file path of a String parameter
    /// relative to `dir` (where the scenario file is).
    fn resolve_files(&mut self, dir: &std::path::Path) {
        let ship = self
            .ship
            .iter_mut()
            .flat_map(|s| s.motion.iter_mut().chain(s.deck.iter_mut()));
        let all = ship
            .chain(self.deck.iter_mut())
            .chain(self.plant.iter_mut())
            .chain(self.controller.iter_mut());
        for (_, value) in all {
            if let Value::Text(path) = value {
                if !path.is_empty() && std::path::Path::new(path.as_str()).is_relative() {
                    *path = dir.join(path.as_str()).to_string_lossy().into_owned();
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn settings_override_and_extend_a_scenario_and_bad_ones_are_named() {
        let mut doc: toml::Table = "stop_time = 20.0\n[plant]\nleg_friction = 50.0\n"
            .parse()
            .unwrap();
        let sets = [
            "stop_time=2".to_string(),
            "plant.leg_friction = 30.5".to_string(),
            "controller.mode=1".to_string(),
            "ship_deck.mount_position_body[1]=0.8".to_string(),
        ];
        apply_settings(&mut doc, &sets[..3]).unwrap();
        let sc = Scenario::from_table(doc.clone()).unwrap();
        assert_eq!(sc.stop_time, 2.0);
        assert_eq!(sc.plant_real("leg_friction"), 30.5);
        assert!(sc
            .controller
            .iter()
            .any(|(k, v)| k == "mode" && *v == Value::Integer(1)));
        for (bad, why) in [
            ("plant.leg_friction", "KEY=VALUE"),
            ("plant.leg_friction=fast", "not a TOML value"),
            ("stop_time.x=1", "not a section"),
        ] {
            let e = apply_settings(&mut doc.clone(), &[bad.to_string()]).unwrap_err();
            assert!(e.contains(why), "{bad}: {e}");
        }
        apply_settings(&mut doc, &["plant.frobnicate=1".to_string()]).unwrap();
        let e = Scenario::from_table(doc).unwrap_err();
        assert!(e.contains("frobnicate"), "{e}");
        // An array element's name as the modelDescription writes it.
        let mut d = toml::Table::new();
        apply_settings(&mut d, &sets[3..]).unwrap();
        assert_eq!(
            d["ship_deck"]["mount_position_body[1]"].as_float(),
            Some(0.8)
        );
    }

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
        assert!(Scenario::parse("[ship]\nrao_file = 3")
            .unwrap_err()
            .contains("String"));
        let s = Scenario::parse("[ship]\nrao_file = \"my.csv\"").unwrap();
        assert_eq!(
            s.ship.unwrap().motion,
            vec![("rao_file".to_string(), Value::Text("my.csv".into()))]
        );
    }

    /// `[platform]` sets both sides once (home height: the plant's p0 and
    /// the controller's p_ref), `[plant]` then overrides; unknown keys fail.
    #[test]
    fn the_platform_table_sets_plant_and_controller_once() {
        let s = Scenario::parse(
            "[platform]\nr_B = 0.4\nhome_height = 0.36\nleg_friction = 80.0\nforce_limit = 900.0\n[plant]\nleg_friction = 60.0\n",
        )
        .unwrap();
        let plant = s.plant_settings();
        let ctrl = s.controller_settings();
        let has =
            |v: &[(String, Value)], n: &str, x: f64| v.contains(&(n.to_string(), Value::Real(x)));
        assert!(has(&plant, "r_B", 0.4) && has(&ctrl, "r_B", 0.4));
        assert!(has(&plant, "p0[3]", 0.36) && has(&ctrl, "p_ref[3]", 0.36));
        assert!(has(&ctrl, "design_friction", 80.0));
        assert!(ctrl
            .iter()
            .any(|(n, v)| n == "force_limit" && *v == Value::Real(900.0)));
        assert_eq!(s.plant_real("leg_friction"), 60.0, "[plant] comes last");
        assert_eq!(s.plant_real("force_limit"), 900.0);
        assert_eq!(s.reference().0, [0.0, 0.0, 0.36]);
        let u = s.uncontrolled();
        assert!(
            has(&u.controller_settings(), "r_B", 0.4),
            "the twin keeps the platform"
        );
        assert!(Scenario::parse("[platform]\nstroke = 1.0")
            .unwrap_err()
            .contains("not a platform key"));
        assert!(Scenario::parse("[platform]\njoint_layout = 0.5")
            .unwrap_err()
            .contains("Integer"));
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
