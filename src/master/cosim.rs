//! The coupled system, independent of how its units are reached: BaseMotion,
//! StewartPlatform and StewartController wired by name (an output feeds the
//! input of the same name), stepped at a fixed communication step in one
//! documented order, every step recorded.
//!
//! A [`Unit`] is one co-simulation slave. The `stewart` binary's master
//! implements it over the real FMI C ABI (the packaged `.fmu` loaded by the
//! `fmi` crate); [`Direct`] implements it in-process over the crate's own
//! Rust-level instance, with no C ABI, no shared library and no importer, so
//! that a benchmark can measure what the ABI costs on the same computation.

use crate::master::scenario::{Exchange, Scenario, Value};
use crate::{base_motion, ship_deck, stewart_controller, stewart_platform};
use fmi2_export::description::{Causality, ModelInfo, VarType};
use fmi2_export::instance::{FmiError, Instance, Logger};
use fmi2_export::ModelEntry;

pub type Result<T> = std::result::Result<T, String>;

/// One co-simulation slave as the master sees it.
pub trait Unit {
    fn info(&self) -> &'static ModelInfo;
    /// fmi2SetupExperiment(t0, t1) and fmi2EnterInitializationMode.
    fn start(&mut self, t0: f64, t1: f64) -> Result<()>;
    fn set_real(&mut self, vrs: &[u32], xs: &[f64]) -> Result<()>;
    fn set_integer(&mut self, vrs: &[u32], xs: &[i32]) -> Result<()>;
    fn set_string(&mut self, vrs: &[u32], xs: &[&str]) -> Result<()>;
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()>;
    fn exit_init(&mut self) -> Result<()>;
    fn step(&mut self, t: f64, h: f64) -> Result<()>;

    fn vr(&self, name: &str) -> Result<u32> {
        self.info()
            .named(name)
            .map(|v| v.vr)
            .ok_or_else(|| format!("{} has no variable '{name}'", self.info().model_identifier))
    }

    /// Value references of `base[1..n]`.
    fn vrs(&self, base: &str, n: usize) -> Result<Vec<u32>> {
        (1..=n).map(|k| self.vr(&format!("{base}[{k}]"))).collect()
    }

    fn get(&mut self, vrs: &[u32]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; vrs.len()];
        self.get_real(vrs, &mut out)?;
        Ok(out)
    }
}

/// A unit in this process: the model behind the crate's Rust-level FMI
/// instance (state guard and value checks included), called directly.
pub struct Direct {
    inst: Instance,
}

impl Direct {
    pub fn new(entry: &'static ModelEntry, name: &str) -> Self {
        Self {
            inst: Instance::new(entry, Logger::silent(name)),
        }
    }

    /// The unit for a model identifier (`StewartPlatform`, ...).
    pub fn of(model_identifier: &str, name: &str) -> Result<Self> {
        fmi2_export::model_named(model_identifier)
            .map(|e| Self::new(e, name))
            .ok_or_else(|| format!("no model '{model_identifier}'"))
    }
}

fn direct<T>(what: &str, r: std::result::Result<T, FmiError>) -> Result<T> {
    r.map_err(|e| format!("{what}: {}", e.message))
}

impl Unit for Direct {
    fn info(&self) -> &'static ModelInfo {
        self.inst.info()
    }
    fn start(&mut self, t0: f64, _t1: f64) -> Result<()> {
        direct("setup_experiment", self.inst.setup_experiment(t0))?;
        direct(
            "enter_initialization_mode",
            self.inst.enter_initialization_mode(),
        )
        .map(|_| ())
    }
    fn set_real(&mut self, vrs: &[u32], xs: &[f64]) -> Result<()> {
        direct("set_real", self.inst.set(VarType::Real, vrs, xs)).map(|_| ())
    }
    fn set_integer(&mut self, vrs: &[u32], xs: &[i32]) -> Result<()> {
        let xs: Vec<f64> = xs.iter().map(|&i| i as f64).collect();
        direct("set_integer", self.inst.set(VarType::Integer, vrs, &xs)).map(|_| ())
    }
    fn set_string(&mut self, vrs: &[u32], xs: &[&str]) -> Result<()> {
        let bytes: Vec<&[u8]> = xs.iter().map(|x| x.as_bytes()).collect();
        direct("set_string", self.inst.set_text(vrs, &bytes)).map(|_| ())
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        direct("get_real", self.inst.get(VarType::Real, vrs, out)).map(|_| ())
    }
    fn exit_init(&mut self) -> Result<()> {
        direct(
            "exit_initialization_mode",
            self.inst.exit_initialization_mode(),
        )
        .map(|_| ())
    }
    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        direct("do_step", self.inst.do_step(t, h)).map(|_| ())
    }
}

/// Sets a scenario's parameters on one unit.
pub fn apply(unit: &mut dyn Unit, settings: &[(String, Value)]) -> Result<()> {
    for (name, value) in settings {
        let vr = unit.vr(name)?;
        match value {
            Value::Real(x) => unit.set_real(&[vr], &[*x])?,
            Value::Integer(i) => unit.set_integer(&[vr], &[*i])?,
            Value::Text(x) => unit.set_string(&[vr], &[x.as_str()])?,
        }
    }
    Ok(())
}

/// Connections by name: (output vrs of `src`, input vrs of `dst`) for every
/// input of `dst` that `src` has as an output.
/// Whether the Real output `vr` of a ship model is part of its pose
/// (`cog_position_ned`, `cog_rpy`).
fn is_pose(info: &ModelInfo, vr: u32) -> bool {
    info.variable(VarType::Real, vr)
        .is_some_and(|v| v.name.starts_with("cog_position_ned[") || v.name.starts_with("cog_rpy["))
}

pub fn wires(src: &ModelInfo, dst: &ModelInfo) -> (Vec<u32>, Vec<u32>) {
    dst.variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .filter_map(|v| {
            src.variables
                .iter()
                .find(|o| o.name == v.name && o.causality == Causality::Output)
                .map(|o| (o.vr, v.vr))
        })
        .unzip()
}

/// The controller's measurement inputs from the plant's sensor outputs
/// (`p[1]` from `p_meas[1]` and so on), and the legs' lengths, rates and
/// forces (the actuators' own sensors, not noisy in this model).
fn measured_wires(plant: &dyn Unit, ctrl: &dyn Unit) -> Result<(Vec<u32>, Vec<u32>)> {
    let (mut from, mut to) = (Vec::new(), Vec::new());
    for base in [
        "leg_length",
        "leg_rate",
        "leg_force_applied",
        "leg_force_total",
    ] {
        from.extend(plant.vrs(base, 6)?);
        to.extend(ctrl.vrs(base, 6)?);
    }
    for (base, n) in [("p", 3), ("q", 4), ("v", 3), ("w", 3)] {
        from.extend(plant.vrs(&format!("{base}_meas"), n)?);
        to.extend(ctrl.vrs(base, n)?);
    }
    Ok((from, to))
}

/// Trajectories sampled at the recorded communication points: `time`, then
/// the recorded outputs (by default every Real output of every unit).
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    pub names: Vec<String>,
    /// What each column is: its unit and description from the
    /// modelDescription it came from, and that model (`time` is the master's).
    pub columns: Vec<ColumnInfo>,
    pub rows: Vec<Vec<f64>>,
}

/// The modelDescription's words for one recorded column.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ColumnInfo {
    pub name: String,
    pub model: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
}

impl ColumnInfo {
    fn time() -> Self {
        Self {
            name: "time".into(),
            model: "master",
            unit: "s",
            description: "Communication point",
        }
    }
}

impl Recording {
    pub fn column(&self, name: &str) -> Result<Vec<f64>> {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| format!("no column '{name}' in the recording"))?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }

    /// Columns `base[1..N]` as one `[f64; N]` per row.
    pub fn array<const N: usize>(&self, base: &str) -> Result<Vec<[f64; N]>> {
        let cols: Vec<Vec<f64>> = (1..=N)
            .map(|k| self.column(&format!("{base}[{k}]")))
            .collect::<Result<_>>()?;
        Ok((0..self.rows.len())
            .map(|r| std::array::from_fn(|k| cols[k][r]))
            .collect())
    }

    /// CSV (the `csv` crate): a header of names, then one row per
    /// communication point; time to the microsecond, values to 10
    /// significant digits.
    pub fn write_csv(&self, w: impl std::io::Write) -> csv::Result<()> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(&self.names)?;
        for row in &self.rows {
            let time = format!("{:.6}", row[0]);
            let values = row[1..].iter().map(|x| format!("{x:.9e}"));
            out.write_record(std::iter::once(time).chain(values))?;
        }
        out.flush()?;
        Ok(())
    }
}

/// The units of one system: the deck (BaseMotion, or ShipDeck fed by a
/// ShipMotion or any unit with its outputs), the plant, the controller.
pub struct System<'a> {
    pub ship: Option<&'a mut dyn Unit>,
    pub deck: &'a mut dyn Unit,
    pub plant: &'a mut dyn Unit,
    pub controller: &'a mut dyn Unit,
}

fn check_models(s: &System) -> Result<()> {
    let deck = if s.ship.is_some() {
        &ship_deck::INFO
    } else {
        &base_motion::INFO
    };
    let want = [
        (s.deck.info(), deck),
        (s.plant.info(), &stewart_platform::INFO),
        (s.controller.info(), &stewart_controller::INFO),
    ];
    for (got, expected) in want {
        if got.guid != expected.guid {
            return Err(format!(
                "expected {} but got {}",
                expected.model_identifier, got.model_identifier
            ));
        }
    }
    Ok(())
}

/// The units of a system set up, wired and out of initialization: the one
/// master loop. [`run`] records every communication point of it; the
/// benches step it bare. Order at every communication point: ship outputs
/// to the deck adapter (with a ship), deck outputs to the plant and the
/// controller, plant outputs (true or measured) to the controller, the
/// controller's leg forces (direct feedthrough) to the plant, with a ship
/// the plant's deck wrench to the adapter (its load outputs at the CoG); at
/// t = 0 every unit then leaves initialization mode. A step is doStep on
/// every unit (ship, deck, plant, controller), then the exchange, in that
/// order or, under Jacobi exchange, with every output read before any input
/// is set.
pub struct Session<'a> {
    /// Deck 0, plant 1, controller 2, ship 3 (with a ship).
    units: Vec<&'a mut dyn Unit>,
    links: Vec<Link>,
    jacobi: bool,
    t0: f64,
    h: f64,
    /// Communication steps taken.
    k: usize,
}

/// A unit's place in a [`Session`].
const DECK: usize = 0;
const PLANT: usize = 1;
const CONTROLLER: usize = 2;
const SHIP: usize = 3;

impl<'a> Session<'a> {
    /// fmi2SetupExperiment and initialization mode on every unit, the
    /// scenario's settings, the wires, the first exchange (in order, as
    /// libcosim iterates its initial values), initialization left.
    pub fn start(sc: &Scenario, s: System<'a>) -> Result<Self> {
        check_models(&s)?;
        if s.ship.is_some() != sc.ship.is_some() {
            return Err("the scenario and the system disagree on a ship in the loop".into());
        }
        let System {
            ship,
            deck,
            plant,
            controller,
        } = s;
        let (t0, t1) = (0.0, sc.stop_time);
        let mut units: Vec<&'a mut dyn Unit> = vec![deck, plant, controller];
        units.extend(ship);
        for u in units.iter_mut() {
            u.start(t0, t1)?;
        }
        match &sc.ship {
            Some(settings) => {
                apply(&mut *units[SHIP], &settings.motion)?;
                apply(&mut *units[DECK], &settings.deck)?;
            }
            None => apply(&mut *units[DECK], &sc.deck)?,
        }
        apply(&mut *units[PLANT], &sc.plant_settings())?;
        apply(&mut *units[CONTROLLER], &sc.controller_settings())?;
        let links = links(sc, &units)?;
        let mut session = Self {
            units,
            links,
            jacobi: sc.exchange == Exchange::Jacobi,
            t0,
            h: sc.step,
            k: 0,
        };
        session.exchange(false)?;
        for i in session.order() {
            session.units[i].exit_init()?;
        }
        Ok(session)
    }

    /// The units in the order they leave initialization and step.
    fn order(&self) -> impl Iterator<Item = usize> {
        let n = self.units.len();
        [SHIP, DECK, PLANT, CONTROLLER]
            .into_iter()
            .filter(move |&i| i < n)
    }

    /// The communication point the units are at.
    pub fn time(&self) -> f64 {
        self.t0 + self.k as f64 * self.h
    }

    /// One communication step: doStep on every unit, then the exchange.
    pub fn advance(&mut self) -> Result<()> {
        let t = self.time();
        for i in self.order() {
            self.units[i]
                .step(t, self.h)
                .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        }
        self.k += 1;
        self.exchange(self.jacobi)
    }

    /// The exchange over every link, through buffers kept between steps.
    fn exchange(&mut self, jacobi: bool) -> Result<()> {
        let Self { units, links, .. } = self;
        if jacobi {
            for l in links.iter_mut() {
                units[l.from].get_real(&l.wires.0, &mut l.buffer)?;
            }
            for l in links.iter() {
                units[l.to].set_real(&l.wires.1, &l.buffer)?;
            }
        } else {
            for l in links.iter_mut() {
                units[l.from].get_real(&l.wires.0, &mut l.buffer)?;
                units[l.to].set_real(&l.wires.1, &l.buffer)?;
            }
        }
        Ok(())
    }
}

/// Every link of a scenario's system, in Gauss-Seidel order.
fn links(sc: &Scenario, units: &[&mut dyn Unit]) -> Result<Vec<Link>> {
    let (deck, plant, ctrl) = (&*units[DECK], &*units[PLANT], &*units[CONTROLLER]);
    let mut links = Vec::with_capacity(6);
    if let Some(ship) = units.get(SHIP) {
        let pose_only = sc.ship.as_ref().is_some_and(|s| s.pose_only);
        let (from, to) = wires(ship.info(), deck.info());
        let kept = from
            .into_iter()
            .zip(to)
            .filter(|&(f, _)| !pose_only || is_pose(ship.info(), f))
            .unzip();
        links.push(Link::new(SHIP, DECK, kept));
    }
    let p2c = if sc.measured {
        measured_wires(plant, ctrl)?
    } else {
        wires(plant.info(), ctrl.info())
    };
    links.extend([
        Link::new(DECK, PLANT, wires(deck.info(), plant.info())),
        Link::new(DECK, CONTROLLER, wires(deck.info(), ctrl.info())),
        Link::new(PLANT, CONTROLLER, p2c),
        Link::new(CONTROLLER, PLANT, wires(ctrl.info(), plant.info())),
    ]);
    // With a ship: the plant's load on the deck back to the adapter, which
    // carries it to the ship's CoG (two-way coupling for a ship model).
    let p2d = wires(plant.info(), deck.info());
    if !p2d.0.is_empty() {
        links.push(Link::new(PLANT, DECK, p2d));
    }
    Ok(links)
}

/// What a run records at its recorded communication points: the hook
/// [`run_with`] calls. [`Columns`] (every Real output of every unit) is the
/// default that [`run`] uses.
pub trait Recorder {
    /// Called once, when the session has started.
    fn begin(&mut self, session: &Session) -> Result<()>;
    /// Called at t = 0 and at every recorded communication point after it.
    fn record(&mut self, session: &mut Session) -> Result<()>;
}

/// Records `time` and every Real output of every unit (ship, deck, plant,
/// controller, in that order), each column named as its variable: no two
/// units of a system have an output of the same name. The units and
/// descriptions come from the modelDescriptions.
#[derive(Default)]
pub struct Columns {
    info: Vec<ColumnInfo>,
    /// Value references per unit, in the session's order of units.
    recorded: Vec<Vec<u32>>,
    rows: Vec<Vec<f64>>,
}

impl Recorder for Columns {
    fn begin(&mut self, session: &Session) -> Result<()> {
        self.info = vec![ColumnInfo::time()];
        self.recorded = vec![Vec::new(); session.units.len()];
        for i in session.order() {
            let (columns, vrs) = real_outputs(&*session.units[i]);
            self.info.extend(columns);
            self.recorded[i] = vrs;
        }
        let mut seen = std::collections::HashSet::new();
        if let Some(twice) = self.info.iter().find(|c| !seen.insert(&c.name)) {
            return Err(format!(
                "two units of the system have an output named '{}'",
                twice.name
            ));
        }
        Ok(())
    }

    fn record(&mut self, session: &mut Session) -> Result<()> {
        let mut row = Vec::with_capacity(self.info.len());
        row.push(session.time());
        for i in session.order() {
            row.extend(session.units[i].get(&self.recorded[i])?);
        }
        self.rows.push(row);
        Ok(())
    }
}

impl Columns {
    /// The recording made.
    pub fn into_recording(self) -> Recording {
        Recording {
            names: self.info.iter().map(|c| c.name.clone()).collect(),
            columns: self.info,
            rows: self.rows,
        }
    }
}

/// Runs a scenario from t = 0 to its stop time at its step in a
/// [`Session`], recording every Real output of every unit ([`Columns`]) at
/// every `record_every`-th communication point. `progress` is called with
/// the fraction done.
pub fn run(sc: &Scenario, s: System, progress: &mut dyn FnMut(f64)) -> Result<Recording> {
    let mut columns = Columns::default();
    run_with(sc, s, &mut columns, progress)?;
    Ok(columns.into_recording())
}

/// [`run`] with another recorder.
pub fn run_with(
    sc: &Scenario,
    s: System,
    recorder: &mut dyn Recorder,
    progress: &mut dyn FnMut(f64),
) -> Result<()> {
    let mut session = Session::start(sc, s)?;
    recorder.begin(&session)?;
    let n = (sc.stop_time / sc.step).round() as usize;
    for k in 0..=n {
        if k > 0 {
            session.advance()?;
        }
        if k % (n / 50).max(1) == 0 {
            progress(k as f64 / n as f64);
        }
        if k % sc.record_every == 0 {
            recorder.record(&mut session)?;
        }
    }
    progress(1.0);
    Ok(())
}

/// Outputs of unit `from` wired to inputs of unit `to` (value references),
/// with the buffer their values pass through.
struct Link {
    from: usize,
    to: usize,
    wires: (Vec<u32>, Vec<u32>),
    buffer: Vec<f64>,
}

impl Link {
    fn new(from: usize, to: usize, wires: (Vec<u32>, Vec<u32>)) -> Self {
        let buffer = vec![0.0; wires.0.len()];
        Self {
            from,
            to,
            wires,
            buffer,
        }
    }
}

/// The columns and value references of `u`'s Real outputs.
fn real_outputs(u: &dyn Unit) -> (Vec<ColumnInfo>, Vec<u32>) {
    let info = u.info();
    info.variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output)
        .map(|v| {
            let column = ColumnInfo {
                name: v.name.to_string(),
                model: info.model_identifier,
                unit: v.unit.unwrap_or(""),
                description: v.description,
            };
            (column, v.vr)
        })
        .unzip()
}

/// [`run`] with in-process units.
pub fn run_direct(sc: &Scenario) -> Result<Recording> {
    let mut ship = match sc.ship {
        Some(_) => Some(Direct::of("ShipMotion", "ship")?),
        None => None,
    };
    let deck_model = if sc.ship.is_some() {
        "ShipDeck"
    } else {
        "BaseMotion"
    };
    let mut deck = Direct::of(deck_model, "deck")?;
    let mut plant = Direct::of("StewartPlatform", "plant")?;
    let mut ctrl = Direct::of("StewartController", "controller")?;
    let system = System {
        ship: ship.as_mut().map(|u| u as &mut dyn Unit),
        deck: &mut deck,
        plant: &mut plant,
        controller: &mut ctrl,
    };
    run(sc, system, &mut |_| {})
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(text: &str) -> Scenario {
        Scenario::parse(text).unwrap()
    }

    #[test]
    fn in_process_run_records_every_point_and_wires_by_name() {
        let sc = short("name = \"t\"\nstop_time = 0.05\nstep = 0.001\nmeasured = false\n[deck]\npreset = 1\n[controller]\nmode = 0\n");
        let rec = run_direct(&sc).unwrap();
        assert_eq!(rec.rows.len(), 51);
        let t = rec.column("time").unwrap();
        assert!((t[50] - 0.05).abs() < 1e-12);
        // The plant's base input follows the deck: its leg lengths move.
        let l = rec.column("leg_length[1]").unwrap();
        assert!(l.iter().all(|x| x.is_finite()));
        assert_ne!(l[0], l[50]);
        // The plant applies the controller's forces: not the start values
        // (0). Each leg holds about 2.2 N of the weight, give or take the
        // feedforward of the deck's friction.
        let f = rec.array::<6>("leg_force_applied").unwrap();
        assert!(f[10].iter().all(|x| x.abs() > 0.1), "{:?}", f[10]);
    }

    /// By default a run records every Real output of every unit, named as
    /// its variable, with the unit and description of its modelDescription.
    #[test]
    fn a_run_records_every_real_output_of_every_unit_by_default() {
        let sc = short("stop_time = 0.01\n[ship]\nhs = 1.0\ntp = 8.0\n[controller]\nmode = 0\n");
        let rec = run_direct(&sc).unwrap();
        let infos = [
            &crate::ship_motion::INFO,
            &ship_deck::INFO,
            &stewart_platform::INFO,
            &stewart_controller::INFO,
        ];
        let mut expected = vec!["time".to_string()];
        for info in infos {
            expected.extend(
                info.variables
                    .iter()
                    .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output)
                    .map(|v| v.name.to_string()),
            );
        }
        assert_eq!(rec.names, expected);
        let friction = rec.columns.iter().find(|c| c.name == "friction_estimate");
        let friction = friction.unwrap();
        assert_eq!(friction.model, "StewartController");
        assert_eq!(friction.unit, "N.s/m");
        assert!(!friction.description.is_empty());
        assert!(rec.rows.iter().all(|r| r.len() == expected.len()));
    }

    /// ShipMotion -> ShipDeck -> plant <-> controller in process: the deck
    /// starts at rest at W's origin (the ramp), the sea then moves it, the
    /// ship's cog outputs reach the adapter by name, the record is thinned.
    #[test]
    fn a_ship_in_the_loop_drives_the_deck_through_the_adapter() {
        let sc = short("stop_time = 3.0\nrecord_interval = 0.01\n[ship]\nhs = 1.0\ntp = 8.0\nfroude_scale = 25.0\nramp_duration = 1.0\n[ship_deck]\n\"mount_position_body[1]\" = 0.8\nslow_motion_period = 20.0\n[controller]\nmode = 0\n");
        let rec = run_direct(&sc).unwrap();
        assert_eq!(rec.rows.len(), 301);
        let p = rec.array::<3>("base_p").unwrap();
        assert_eq!(p[0], [0.0; 3]);
        assert!(p[300].iter().any(|x| x.abs() > 1e-4), "{:?}", p[300]);
        let eta = rec.column("wave_elevation").unwrap();
        assert!(eta[0] == 0.0 && eta[300].abs() > 0.0);
        let (from, to) = wires(&crate::ship_motion::INFO, &ship_deck::INFO);
        assert_eq!((from.len(), to.len()), (18, 18));
        let z = rec.column("p[3]").unwrap();
        assert!(
            z.iter().all(|z| (z - 0.18).abs() < 0.01),
            "the platform holds its stance"
        );
        // Two-way coupling: the hull carries the platform's weight (body z
        // down) and its moment about the CoG, the mount 0.8 m forward: bow
        // down. On average over the run, within the platform's accelerations.
        let mean = |name: &str| {
            let c = rec.column(name).unwrap();
            c.iter().sum::<f64>() / c.len() as f64
        };
        let weight = 1.36 * 9.85;
        let heave = mean("load_force_body[3]");
        let pitch = mean("load_moment_body[2]");
        assert!((heave / weight - 1.0).abs() < 0.05, "{heave} N vs {weight}");
        assert!((pitch / (-0.8 * weight) - 1.0).abs() < 0.05, "{pitch} N m");
    }

    #[test]
    fn a_parameter_the_plant_refuses_stops_the_run_with_its_name() {
        let sc = short(
            "name = \"t\"\nstop_time = 0.01\nstep = 0.001\nmeasured = false\n[plant]\nm = -1.0\n",
        );
        let err = run_direct(&sc).unwrap_err();
        assert!(err.contains("'m'"), "{err}");
    }

    #[test]
    fn by_name_wiring_finds_the_deck_state_and_the_leg_forces() {
        let (from, to) = wires(&base_motion::INFO, &stewart_platform::INFO);
        assert_eq!(from.len(), 12);
        assert_eq!(to.len(), 12);
        let (from, _) = wires(&stewart_controller::INFO, &stewart_platform::INFO);
        assert_eq!(from.len(), 6);
    }
}
