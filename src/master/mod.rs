//! The co-simulation master's units over the real FMI 2.0 C ABI: each packaged
//! `.fmu` is unpacked and its library loaded by the `fmi` crate. Value
//! references are looked up by name in the same generated tables the FMUs
//! are built from; the loop itself is [`crate::master::cosim::Session`], which
//! [`crate::master::cosim::run`] records.

pub mod case;
pub mod cosim;
pub mod record_file;
pub mod scenario;
pub mod sensors;

use crate::master::cosim::{Result, Unit};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::CS;
use fmi2_export::ModelInfo;
use std::path::Path;
use std::sync::Mutex;

pub struct Slave {
    info: &'static ModelInfo,
    inst: Instance<CS>,
    _import: Fmi2Import,
}

/// The FMUs' log messages (fmi2CallbackLogger, routed by the `fmi` crate to
/// the `log` facade): warnings and errors are kept, the last few, so that a
/// failed call's error carries the FMU's own explanation.
struct FmuLog;

static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());
const KEPT: usize = 8;

impl log::Log for FmuLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, r: &log::Record) {
        if !self.enabled(r.metadata()) {
            return;
        }
        let mut kept = MESSAGES.lock().unwrap_or_else(|p| p.into_inner());
        if kept.len() == KEPT {
            kept.remove(0);
        }
        kept.push(format!("{}: {}", r.target(), r.args()));
    }
    fn flush(&self) {}
}

/// Routes the FMUs' log messages (through the `log` facade) into the
/// master's store of the last few; once per process.
pub fn install_log() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&FmuLog).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
    });
}

/// The FMU warnings and errors logged since the last call, oldest first.
pub fn take_messages() -> Vec<String> {
    std::mem::take(&mut *MESSAGES.lock().unwrap_or_else(|p| p.into_inner()))
}

fn check<T: std::fmt::Debug, E: std::fmt::Debug>(
    what: &str,
    r: std::result::Result<T, E>,
) -> Result<T> {
    r.map_err(|e| {
        let said = take_messages();
        if said.is_empty() {
            format!("{what}: {e:?}")
        } else {
            format!("{what}: {e:?} ({})", said.join("; "))
        }
    })
}

impl Slave {
    pub fn load(path: &Path, info: &'static ModelInfo, name: &str) -> Result<Self> {
        install_log();
        let import: Fmi2Import = check("load FMU", fmi::import::from_path(path))?;
        let inst = check("instantiate", import.instantiate_cs(name, false, true))?;
        Ok(Self {
            info,
            inst,
            _import: import,
        })
    }
}

impl Unit for Slave {
    fn info(&self) -> &'static ModelInfo {
        self.info
    }

    fn start(&mut self, t0: f64, t1: f64) -> Result<()> {
        check(
            "setup_experiment",
            self.inst.setup_experiment(None, t0, Some(t1)),
        )?;
        check(
            "enter_initialization_mode",
            self.inst.enter_initialization_mode(),
        )
        .map(|_| ())
    }

    fn set_real(&mut self, vrs: &[u32], xs: &[f64]) -> Result<()> {
        check("set_real", self.inst.set_real(vrs, xs)).map(|_| ())
    }

    fn set_integer(&mut self, vrs: &[u32], xs: &[i32]) -> Result<()> {
        check("set_integer", self.inst.set_integer(vrs, xs)).map(|_| ())
    }

    fn set_string(&mut self, vrs: &[u32], xs: &[&str]) -> Result<()> {
        let texts = xs
            .iter()
            .map(|x| std::ffi::CString::new(*x))
            .collect::<std::result::Result<Vec<_>, _>>()
            .map_err(|_| "set_string: a text with a NUL byte".to_string())?;
        check("set_string", self.inst.set_string(vrs, &texts))
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        check("get_real", self.inst.get_real(vrs, out)).map(|_| ())
    }

    fn exit_init(&mut self) -> Result<()> {
        check(
            "exit_initialization_mode",
            self.inst.exit_initialization_mode(),
        )
        .map(|_| ())
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        check("do_step", self.inst.do_step(t, h, true)).map(|_| ())
    }
}

/// The packaged FMUs in `dir` a scenario needs, instantiated.
pub struct Packaged {
    pub ship: Option<Slave>,
    pub deck: Slave,
    pub plant: Slave,
    pub controller: Slave,
}

impl Packaged {
    /// With `ship`, ShipMotion and ShipDeck in BaseMotion's place.
    pub fn load(dir: &Path, ship: bool) -> Result<Self> {
        use crate::{base_motion, ship_deck, ship_motion, stewart_controller, stewart_platform};
        let deck = if ship {
            Slave::load(&dir.join("ShipDeck.fmu"), &ship_deck::INFO, "deck")?
        } else {
            Slave::load(&dir.join("BaseMotion.fmu"), &base_motion::INFO, "deck")?
        };
        let ship = match ship {
            true => Some(Slave::load(
                &dir.join("ShipMotion.fmu"),
                &ship_motion::INFO,
                "ship",
            )?),
            false => None,
        };
        Ok(Self {
            ship,
            deck,
            plant: Slave::load(
                &dir.join("StewartPlatform.fmu"),
                &stewart_platform::INFO,
                "plant",
            )?,
            controller: Slave::load(
                &dir.join("StewartController.fmu"),
                &stewart_controller::INFO,
                "controller",
            )?,
        })
    }

    pub fn system(&mut self) -> crate::master::cosim::System<'_> {
        crate::master::cosim::System {
            ship: self
                .ship
                .as_mut()
                .map(|u| u as &mut dyn crate::master::cosim::Unit),
            deck: &mut self.deck,
            plant: &mut self.plant,
            controller: &mut self.controller,
        }
    }
}
