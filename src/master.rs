//! A small co-simulation master over the real FMI 2.0 C ABI (the packaged
//! `.fmu` files loaded through the `fmi` crate). Value references are looked
//! up by name in the same generated tables the FMUs are built from.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::CS;
use std::path::Path;
use stewart_fmu::fmi::description::{ModelInfo, VarType};

pub struct Slave {
    pub info: &'static ModelInfo,
    pub inst: Instance<CS>,
    _import: Fmi2Import,
}

pub type Result<T> = std::result::Result<T, String>;

fn check<T: std::fmt::Debug, E: std::fmt::Debug>(
    what: &str,
    r: std::result::Result<T, E>,
) -> Result<T> {
    r.map_err(|e| format!("{what}: {e:?}"))
}

impl Slave {
    pub fn load(path: &Path, info: &'static ModelInfo, name: &str) -> Result<Self> {
        let import: Fmi2Import = check("load FMU", fmi::import::from_path(path))?;
        let inst = check("instantiate", import.instantiate_cs(name, false, true))?;
        Ok(Self {
            info,
            inst,
            _import: import,
        })
    }

    pub fn vr(&self, name: &str) -> Result<u32> {
        self.info
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.vr)
            .ok_or_else(|| format!("{} has no variable '{name}'", self.info.model_identifier))
    }

    /// Value references of `base[1..n]`.
    pub fn vrs(&self, base: &str, n: usize) -> Result<Vec<u32>> {
        (1..=n).map(|k| self.vr(&format!("{base}[{k}]"))).collect()
    }

    pub fn start(&mut self, t0: f64, t1: f64) -> Result<()> {
        check(
            "setup_experiment",
            self.inst.setup_experiment(None, t0, Some(t1)),
        )?;
        check(
            "enter_initialization_mode",
            self.inst.enter_initialization_mode(),
        )?;
        Ok(())
    }

    pub fn set_integer(&mut self, name: &str, x: i32) -> Result<()> {
        let vr = self.vr(name)?;
        check(name, self.inst.set_integer(&[vr], &[x])).map(|_| ())
    }

    pub fn set(&mut self, vrs: &[u32], xs: &[f64]) -> Result<()> {
        check("set_real", self.inst.set_real(vrs, xs)).map(|_| ())
    }

    pub fn get(&mut self, vrs: &[u32]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; vrs.len()];
        check("get_real", self.inst.get_real(vrs, &mut out))?;
        Ok(out)
    }

    pub fn exit_init(&mut self) -> Result<()> {
        check(
            "exit_initialization_mode",
            self.inst.exit_initialization_mode(),
        )
        .map(|_| ())
    }

    pub fn step(&mut self, t: f64, h: f64) -> Result<()> {
        check("do_step", self.inst.do_step(t, h, true)).map(|_| ())
    }

    /// Every Real output's name and value reference, in modelDescription order.
    pub fn real_outputs(&self) -> Vec<(&'static str, u32)> {
        use stewart_fmu::fmi::description::Causality;
        self.info
            .variables
            .iter()
            .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output)
            .map(|v| (v.name, v.vr))
            .collect()
    }
}
