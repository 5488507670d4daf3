//! Types of the variable tables that build.rs generates from
//! `modelDescription/*.xml`, the single source of truth for names, value
//! references, causality, variability, start values and ranges.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One `<ScalarVariable>`.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Option<f64>,
    /// The start value of a String variable.
    pub start_text: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    /// The unit of a Real (`None` for other types).
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
}

/// What the FMI layer knows of one model from its modelDescription.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub variables: &'static [Variable],
    pub n_real: usize,
    pub n_integer: usize,
    pub n_boolean: usize,
    pub n_string: usize,
    /// Per type (in [`VarType`]'s order), the position in `variables` of
    /// each value reference ([`NO_VARIABLE`] where none has it): the lookup
    /// of every get and set, generated with the table.
    pub by_vr: [&'static [u16]; 4],
}

/// A value reference no variable of the type has.
pub const NO_VARIABLE: u16 = u16::MAX;

impl ModelInfo {
    /// The variable of type `ty` with value reference `vr`.
    pub fn variable(&self, ty: VarType, vr: u32) -> Option<&'static Variable> {
        let at = *self.by_vr[ty as usize].get(vr as usize)?;
        (at != NO_VARIABLE).then(|| &self.variables[at as usize])
    }

    /// The variable called `name`.
    pub fn named(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Value references of the array elements `base[1..n]`.
    pub fn array_vrs(&self, base: &str, n: usize) -> Option<Vec<u32>> {
        (1..=n)
            .map(|k| self.named(&format!("{base}[{k}]")).map(|v| v.vr))
            .collect()
    }
}

/// Value reference of a scalar Real variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Real(pub u32);

/// Value references of `name[1..N]`, consecutive from the first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RealArray<const N: usize>(pub u32);

impl<const N: usize> RealArray<N> {
    /// The scalar `name[k]`, k = 1..N as in the modelDescription.
    pub const fn element(self, k: usize) -> Real {
        assert!(k >= 1 && k <= N, "array element out of range");
        Real(self.0 + k as u32 - 1)
    }

    /// Whether the value reference `vr` is one of the array's.
    pub const fn contains(self, vr: u32) -> bool {
        vr >= self.0 && vr - self.0 < N as u32
    }
}

/// Value reference of a scalar Integer variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Integer(pub u32);

/// Value reference of a scalar Boolean variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Boolean(pub u32);

/// Value reference of a String variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Text(pub u32);
