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

/// Trajectories sampled at every communication point: `time`, then every
/// Real output of the plant, the controller's commanded `leg_force`, control
/// signals and errors, and the deck's position and roll/pitch/yaw.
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

/// Runs a scenario from t = 0 to its stop time at its step. Order at every
/// communication point: ship outputs to the deck adapter (with a ship),
/// deck outputs to the plant and the controller, plant
/// outputs (true or measured) to the controller, the controller's leg forces
/// (direct feedthrough) to the plant, with a ship the plant's deck wrench to
/// the adapter (its load outputs at the CoG); at t = 0 all three then leave
/// initialization mode; the point is recorded; then doStep on deck, plant,
/// controller. `progress` is called with the fraction done.
pub fn run(sc: &Scenario, s: System, progress: &mut dyn FnMut(f64)) -> Result<Recording> {
    check_models(&s)?;
    let System {
        mut ship,
        deck,
        plant,
        controller: ctrl,
    } = s;
    if ship.is_some() != sc.ship.is_some() {
        return Err("the scenario and the system disagree on a ship in the loop".into());
    }
    let (t0, t1, h) = (0.0, sc.stop_time, sc.step);
    for u in [&mut *deck, &mut *plant, &mut *ctrl] {
        u.start(t0, t1)?;
    }
    match (ship.as_deref_mut(), &sc.ship) {
        (Some(unit), Some(settings)) => {
            unit.start(t0, t1)?;
            apply(unit, &settings.motion)?;
            apply(deck, &settings.deck)?;
        }
        _ => apply(deck, &sc.deck)?,
    }
    let pose_only = sc.ship.as_ref().is_some_and(|s| s.pose_only);
    let s2d = ship.as_deref().map(|u| {
        let (from, to) = wires(u.info(), deck.info());
        from.into_iter()
            .zip(to)
            .filter(|&(f, _)| !pose_only || is_pose(u.info(), f))
            .unzip()
    });
    let (e_cols, e_rec) = match ship.as_deref() {
        Some(u) => recorded_named(u, &|n| n == "wave_elevation" || n.starts_with("cog_rpy")),
        None => (Vec::new(), Vec::new()),
    };
    apply(plant, &sc.plant_settings())?;
    apply(ctrl, &sc.controller_settings())?;
    let b2p = wires(deck.info(), plant.info());
    let b2c = wires(deck.info(), ctrl.info());
    let p2c = if sc.measured {
        measured_wires(plant, ctrl)?
    } else {
        wires(plant.info(), ctrl.info())
    };
    let c2p = wires(ctrl.info(), plant.info());
    // With a ship: the plant's load on the deck back to the adapter, which
    // carries it to the ship's CoG (two-way coupling for a ship model).
    let p2d = wires(plant.info(), deck.info());
    let recorded = recorded_named;
    let (p_cols, p_rec) = recorded(plant, &|_| true);
    let (c_cols, c_rec) = recorded(ctrl, &|n| {
        n.starts_with("control")
            || n.contains("error")
            || n.starts_with("leg_force[")
            || n == "reference_share"
            || n.starts_with("disturbance_")
            || n == "deck_frequency"
            || n == "resonator_frequency"
    });
    let (d_cols, d_rec) = recorded(deck, &|n| {
        n.starts_with("base_p") || n.starts_with("base_rpy") || n.starts_with("load_")
    });
    let columns: Vec<ColumnInfo> = std::iter::once(ColumnInfo::time())
        .chain(p_cols)
        .chain(c_cols)
        .chain(d_cols)
        .chain(e_cols)
        .collect();
    let names = columns.iter().map(|c| c.name.clone()).collect();
    let n = ((t1 - t0) / h).round() as usize;
    let mut rows = Vec::with_capacity(n / sc.record_every + 1);
    // Every link (from, to, its wires) in Gauss-Seidel order; units by
    // index: deck 0, plant 1, controller 2, ship 3.
    let link = |from, to, wires| Link { from, to, wires };
    let mut links = Vec::with_capacity(6);
    if let Some(w) = s2d {
        links.push(link(3, 0, w));
    }
    links.extend([
        link(0, 1, b2p),
        link(0, 2, b2c),
        link(1, 2, p2c),
        link(2, 1, c2p),
    ]);
    if !p2d.0.is_empty() {
        links.push(link(1, 0, p2d));
    }
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        if k % (n / 50).max(1) == 0 {
            progress(k as f64 / n as f64);
        }
        {
            let mut units: Vec<&mut dyn Unit> = vec![&mut *deck, &mut *plant, &mut *ctrl];
            if let Some(unit) = ship.as_deref_mut() {
                units.push(unit);
            }
            // Initialization exchanges in order (as libcosim iterates its
            // initial values); then a Jacobi master reads every output first.
            exchange(&mut units, &links, k > 0 && sc.exchange == Exchange::Jacobi)?;
        }
        if k == 0 {
            if let Some(unit) = ship.as_deref_mut() {
                unit.exit_init()?;
            }
            for u in [&mut *deck, &mut *plant, &mut *ctrl] {
                u.exit_init()?;
            }
        }
        if k % sc.record_every == 0 {
            let mut row = vec![t];
            row.extend(plant.get(&p_rec)?);
            row.extend(ctrl.get(&c_rec)?);
            row.extend(deck.get(&d_rec)?);
            if let Some(unit) = ship.as_deref_mut() {
                row.extend(unit.get(&e_rec)?);
            }
            rows.push(row);
        }
        if k < n {
            if let Some(unit) = ship.as_deref_mut() {
                unit.step(t, h).map_err(|e| format!("t = {t:.3} s: {e}"))?;
            }
            for u in [&mut *deck, &mut *plant, &mut *ctrl] {
                u.step(t, h).map_err(|e| format!("t = {t:.3} s: {e}"))?;
            }
        }
    }
    progress(1.0);
    Ok(Recording {
        names,
        columns,
        rows,
    })
}

/// Outputs of unit `from` wired to inputs of unit `to` (value references).
struct Link {
    from: usize,
    to: usize,
    wires: (Vec<u32>, Vec<u32>),
}

/// One communication point's exchange over `links`: in their order, each
/// input set from an output read just before, or with `jacobi` every output
/// read before any input is set.
fn exchange(units: &mut [&mut dyn Unit], links: &[Link], jacobi: bool) -> Result<()> {
    if jacobi {
        let mut values = Vec::with_capacity(links.len());
        for l in links {
            values.push(units[l.from].get(&l.wires.0)?);
        }
        for (l, x) in links.iter().zip(&values) {
            units[l.to].set_real(&l.wires.1, x)?;
        }
    } else {
        for l in links {
            let x = units[l.from].get(&l.wires.0)?;
            units[l.to].set_real(&l.wires.1, &x)?;
        }
    }
    Ok(())
}

/// The columns and value references of `u`'s Real outputs that `keep` keeps.
fn recorded_named(u: &dyn Unit, keep: &dyn Fn(&str) -> bool) -> (Vec<ColumnInfo>, Vec<u32>) {
    let info = u.info();
    info.variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output && keep(v.name))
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
