//! Build-time half of the FMI layer: reads one hand-written
//! `modelDescription.xml`, checks it (value references, arrays, units and
//! display units, descriptions, ModelStructure) and generates the Rust
//! variable table and value-reference constants that `fmi2-export` serves,
//! so code and XML cannot drift. A model crate calls [`generate_tables`]
//! from its build script and `include!`s the result.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One `<ScalarVariable>` as read from the XML.
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: &'static str,
    pub causality: String,
    pub variability: String,
    pub start: Option<f64>,
    /// The start value of a String variable.
    pub start_text: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
}

fn fail(file: &Path, msg: impl AsRef<str>) -> ! {
    panic!("{}: {}", file.display(), msg.as_ref())
}

fn num(file: &Path, node: &roxmltree::Node, attr: &str) -> Option<f64> {
    node.attribute(attr).map(|s| match s {
        "true" => 1.0,
        "false" => 0.0,
        _ => s
            .parse()
            .unwrap_or_else(|_| fail(file, format!("bad number {attr}=\"{s}\""))),
    })
}

fn const_name(base: &str) -> String {
    base.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_uppercase()
            } else {
                '_'
            }
        })
        .collect()
}

/// `name[k]` -> (`name`, k)
fn split_index(name: &str) -> Option<(&str, usize)> {
    let open = name.find('[')?;
    let k = name[open + 1..].strip_suffix(']')?.parse().ok()?;
    Some((&name[..open], k))
}

/// A parsed and checked modelDescription.
pub struct ModelDescription {
    pub model_identifier: String,
    pub guid: String,
    pub variables: Vec<Var>,
}

/// Reads and checks one modelDescription; panics with the file and the
/// reason on anything malformed (this runs in build scripts).
pub fn parse(file: &Path) -> ModelDescription {
    let text = std::fs::read_to_string(file).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| fail(file, e.to_string()));
    let root = doc.root_element();
    let guid = root
        .attribute("guid")
        .unwrap_or_else(|| fail(file, "no guid"))
        .to_string();
    let cs = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .unwrap_or_else(|| fail(file, "no CoSimulation"));
    let id = cs.attribute("modelIdentifier").unwrap().to_string();
    if file.file_stem().unwrap().to_str() != Some(&id) {
        fail(
            file,
            format!("modelIdentifier {id} must equal the file stem"),
        );
    }
    let mut units: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for u in root.descendants().filter(|n| n.has_tag_name("Unit")) {
        let d = u
            .children()
            .filter(|n| n.has_tag_name("DisplayUnit"))
            .map(|n| n.attribute("name").unwrap().to_string());
        units.insert(u.attribute("name").unwrap().to_string(), d.collect());
    }
    let mut vars = Vec::new();
    let mv = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .unwrap();
    for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
        let name = sv.attribute("name").unwrap().to_string();
        if sv
            .attribute("description")
            .is_none_or(|d| d.trim().is_empty())
        {
            fail(file, format!("variable {name} has no description"));
        }
        let t = sv.children().find(|n| n.is_element()).unwrap();
        let ty = match t.tag_name().name() {
            "Real" => "Real",
            "Integer" => "Integer",
            "Boolean" => "Boolean",
            "String" => "String",
            other => fail(file, format!("{name}: unsupported type {other}")),
        };
        if ty == "Real" {
            let unit = t
                .attribute("unit")
                .unwrap_or_else(|| fail(file, format!("Real {name} has no unit")));
            let displays = units.get(unit).unwrap_or_else(|| {
                fail(
                    file,
                    format!("{name}: unit {unit} is not in UnitDefinitions"),
                )
            });
            if let Some(d) = t.attribute("displayUnit") {
                if !displays.contains(d) {
                    fail(
                        file,
                        format!("{name}: displayUnit {d} is not defined for unit {unit}"),
                    );
                }
            }
        }
        vars.push(Var {
            vr: sv.attribute("valueReference").unwrap().parse().unwrap(),
            ty,
            causality: sv.attribute("causality").unwrap_or("local").to_string(),
            variability: sv
                .attribute("variability")
                .unwrap_or("continuous")
                .to_string(),
            start: if ty == "String" {
                None
            } else {
                num(file, &t, "start")
            },
            start_text: if ty == "String" {
                t.attribute("start").map(String::from)
            } else {
                None
            },
            min: num(file, &t, "min"),
            max: num(file, &t, "max"),
            description: sv.attribute("description").unwrap_or_default().to_string(),
            unit: t.attribute("unit").map(String::from),
            display_unit: t.attribute("displayUnit").map(String::from),
            name,
        });
    }
    check_structure(file, &root, &vars);
    check_ranges(file, &vars);
    ModelDescription {
        model_identifier: id,
        guid,
        variables: vars,
    }
}

/// Every number a user sets (parameters and inputs, Real and Integer)
/// states its physical range, and its start lies in it: the FMI layer
/// refuses values outside the range on every set.
fn check_ranges(file: &Path, vars: &[Var]) {
    for v in vars {
        let settable = matches!(v.causality.as_str(), "parameter" | "input");
        if !settable || !matches!(v.ty, "Real" | "Integer") {
            continue;
        }
        let (Some(lo), Some(hi)) = (v.min, v.max) else {
            fail(
                file,
                format!("{} {} has no min and max", v.causality, v.name),
            );
        };
        if lo > hi || v.start.is_some_and(|s| s < lo || s > hi) {
            fail(
                file,
                format!("{}: start {:?} is not in [{lo}, {hi}]", v.name, v.start),
            );
        }
    }
}

/// Value references contiguous per type, unique names, arrays contiguous,
/// ModelStructure listing exactly the outputs, dependencies on inputs only.
fn check_structure(file: &Path, root: &roxmltree::Node, vars: &[Var]) {
    let names: BTreeSet<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    if names.len() != vars.len() {
        fail(file, "duplicate variable names");
    }
    for ty in ["Real", "Integer", "Boolean", "String"] {
        let mut vrs: Vec<u32> = vars.iter().filter(|v| v.ty == ty).map(|v| v.vr).collect();
        vrs.sort();
        if vrs.iter().enumerate().any(|(i, vr)| *vr as usize != i) {
            fail(
                file,
                format!("{ty} value references must be 0..n without gaps or duplicates"),
            );
        }
    }
    let ms = root
        .children()
        .find(|n| n.has_tag_name("ModelStructure"))
        .unwrap();
    let list = |tag: &str| -> Vec<(usize, Option<String>)> {
        ms.children()
            .find(|n| n.has_tag_name(tag))
            .map(|o| {
                o.children()
                    .filter(|n| n.has_tag_name("Unknown"))
                    .map(|u| {
                        (
                            u.attribute("index").unwrap().parse().unwrap(),
                            u.attribute("dependencies").map(String::from),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default()
    };
    let outputs: Vec<usize> = (1..=vars.len())
        .filter(|i| vars[i - 1].causality == "output")
        .collect();
    let listed = list("Outputs");
    if listed.iter().map(|u| u.0).collect::<Vec<_>>() != outputs {
        fail(
            file,
            "ModelStructure/Outputs must list every output, in order",
        );
    }
    for (i, deps) in &listed {
        for d in deps.iter().flat_map(|d| d.split_whitespace()) {
            let d: usize = d.parse().unwrap();
            if vars.get(d - 1).is_none_or(|v| v.causality != "input") {
                fail(
                    file,
                    format!("output index {i} depends on index {d}, which is not an input"),
                );
            }
        }
    }
    let initial: BTreeSet<usize> = list("InitialUnknowns").iter().map(|u| u.0).collect();
    for (i, v) in vars.iter().enumerate() {
        let needed = v.causality == "output" || v.causality == "calculatedParameter";
        if needed != initial.contains(&(i + 1)) {
            fail(
                file,
                format!("InitialUnknowns and variable {} disagree", v.name),
            );
        }
    }
}

fn opt(x: Option<f64>) -> String {
    match x {
        Some(v) => format!("Some({v:?})"),
        None => "None".into(),
    }
}

/// The lookup table of one type: for each value reference, the variable's
/// position in the table (`u16::MAX` where none has it).
fn by_vr(vars: &[Var], ty: &str) -> String {
    let len = vars
        .iter()
        .filter(|v| v.ty == ty)
        .map(|v| v.vr as usize + 1)
        .max()
        .unwrap_or(0);
    let mut at = vec![u16::MAX; len];
    for (i, v) in vars.iter().enumerate().filter(|(_, v)| v.ty == ty) {
        at[v.vr as usize] = u16::try_from(i).expect("fewer than 65535 variables");
    }
    let cells: Vec<String> = at.iter().map(|i| i.to_string()).collect();
    format!("&[{}]", cells.join(", "))
}

fn generate(id: &str, guid: &str, vars: &[Var], path: &Path) -> String {
    let mut s = String::new();
    writeln!(s, "/// Generated from `{}`.", path.display()).unwrap();
    writeln!(s, "#[allow(clippy::approx_constant)]\npub mod model_description {{\n    use fmi2_export::description::*;").unwrap();
    writeln!(
        s,
        "    pub const MODEL_IDENTIFIER: &str = {id:?};\n    pub const GUID: &str = {guid:?};"
    )
    .unwrap();
    writeln!(
        s,
        "    pub const XML: &str = include_str!({:?});",
        path.display().to_string()
    )
    .unwrap();
    let count = |t: &str| vars.iter().filter(|v| v.ty == t).count();
    writeln!(
        s,
        "    pub static INFO: ModelInfo = ModelInfo {{ model_identifier: MODEL_IDENTIFIER, guid: GUID, variables: VARIABLES, n_real: {}, n_integer: {}, n_boolean: {}, n_string: {}, by_vr: [{}, {}, {}, {}] }};",
        count("Real"),
        count("Integer"),
        count("Boolean"),
        count("String"),
        by_vr(vars, "Real"),
        by_vr(vars, "Integer"),
        by_vr(vars, "Boolean"),
        by_vr(vars, "String"),
    )
    .unwrap();
    writeln!(s, "    pub static VARIABLES: &[Variable] = &[").unwrap();
    let caus = |c: &str| match c {
        "parameter" => "Parameter",
        "calculatedParameter" => "CalculatedParameter",
        "input" => "Input",
        "output" => "Output",
        "independent" => "Independent",
        _ => "Local",
    };
    let var = |c: &str| match c {
        "constant" => "Constant",
        "fixed" => "Fixed",
        "tunable" => "Tunable",
        "discrete" => "Discrete",
        _ => "Continuous",
    };
    for v in vars {
        writeln!(
            s,
            "        Variable {{ name: {:?}, vr: {}, ty: VarType::{}, causality: Causality::{}, variability: Variability::{}, start: {}, start_text: {:?}, min: {}, max: {}, description: {:?}, unit: {:?}, display_unit: {:?} }},",
            v.name,
            v.vr,
            v.ty,
            caus(&v.causality),
            var(&v.variability),
            opt(v.start),
            v.start_text,
            opt(v.min),
            opt(v.max),
            v.description,
            v.unit,
            v.display_unit
        )
        .unwrap();
    }
    writeln!(s, "    ];\n    /// Value references, one constant per scalar or array.\n    pub mod vr {{\n        use fmi2_export::description::*;").unwrap();
    let mut arrays: BTreeMap<String, Vec<(usize, &Var)>> = BTreeMap::new();
    for v in vars {
        match split_index(&v.name) {
            Some((base, k)) => arrays.entry(base.to_string()).or_default().push((k, v)),
            None => {
                // A String variable's reference is a `Text` (not to shadow std's String).
                let ty = if v.ty == "String" { "Text" } else { v.ty };
                writeln!(
                    s,
                    "        pub const {}: {ty} = {ty}({});",
                    const_name(&v.name),
                    v.vr
                )
                .unwrap();
            }
        }
    }
    for (base, elems) in arrays {
        let first = elems[0].1;
        for (j, (k, e)) in elems.iter().enumerate() {
            if *k != j + 1 || e.vr != first.vr + j as u32 || e.ty != "Real" {
                fail(
                    path,
                    format!(
                        "array {base} must be Real {base}[1..n] with consecutive value references"
                    ),
                );
            }
        }
        writeln!(
            s,
            "        pub const {}: RealArray<{}> = RealArray({});",
            const_name(&base),
            elems.len(),
            first.vr
        )
        .unwrap();
    }
    writeln!(s, "    }}").unwrap();
    s.push_str(&generate_parameters(path, vars));
    writeln!(s, "}}").unwrap();
    s
}

/// A parameter's field name: the variable's name in snake case, an array's
/// name without its index (`I_xx` -> `i_xx`, `p_ref[1]` -> `p_ref`).
fn field_name(base: &str) -> String {
    const_name(base).to_ascii_lowercase()
}

/// One field of the parameter struct: a scalar, or an array gathered from
/// its elements `name[1..n]` (already checked consecutive by the tables).
struct Field<'a> {
    name: String,
    elements: Vec<&'a Var>,
}

impl Field<'_> {
    fn rust_type(&self) -> String {
        match (self.elements[0].ty, self.elements.len()) {
            ("Real", _) if !self.is_array() => "f64".into(),
            ("Real", n) => format!("nalgebra::SVector<f64, {n}>"),
            ("Integer", _) => "i32".into(),
            ("Boolean", _) => "bool".into(),
            _ => "String".into(),
        }
    }

    fn is_array(&self) -> bool {
        split_index(&self.elements[0].name).is_some()
    }

    /// The start value as a Rust expression.
    fn start(&self) -> String {
        let v = self.elements[0];
        let real = |v: &Var| format!("{:?}", v.start.unwrap_or(0.0));
        match v.ty {
            _ if self.is_array() => {
                let cells: Vec<String> = self.elements.iter().map(|e| real(e)).collect();
                format!("nalgebra::SVector::from([{}])", cells.join(", "))
            }
            "Real" => real(v),
            "Integer" => format!("{}", v.start.unwrap_or(0.0) as i32),
            "Boolean" => format!("{}", v.start.unwrap_or(0.0) != 0.0),
            _ => format!(
                "String::from({:?})",
                v.start_text.clone().unwrap_or_default()
            ),
        }
    }

    /// How the field is read from an instance's values.
    fn read(&self) -> String {
        let c =
            const_name(split_index(&self.elements[0].name).map_or(&self.elements[0].name, |b| b.0));
        match self.elements[0].ty {
            _ if self.is_array() => format!("v.array(vr::{c})"),
            "Real" => format!("v.real(vr::{c})"),
            "Integer" => format!("v.integer(vr::{c})"),
            "Boolean" => format!("v.boolean(vr::{c})"),
            _ => format!("v.text(vr::{c}).to_string()"),
        }
    }

    fn doc(&self) -> String {
        let v = self.elements[0];
        let unit = v
            .unit
            .as_deref()
            .map_or(String::new(), |u| format!(" [{u}]"));
        format!("`{}`{unit}: {}", v.name, v.description)
    }
}

/// The parameters, scalars and arrays, in the order of the description.
fn parameter_fields<'a>(path: &Path, vars: &'a [Var]) -> Vec<Field<'a>> {
    let mut fields: Vec<Field> = Vec::new();
    for v in vars.iter().filter(|v| v.causality == "parameter") {
        let name = field_name(split_index(&v.name).map_or(&v.name, |b| b.0));
        match fields.last_mut() {
            Some(f) if f.name == name && split_index(&v.name).is_some() => f.elements.push(v),
            _ => {
                if fields.iter().any(|f| f.name == name) {
                    fail(
                        path,
                        format!("parameters {name}: two variables give the same field name"),
                    );
                }
                fields.push(Field {
                    name,
                    elements: vec![v],
                });
            }
        }
    }
    fields
}

/// The typed parameter struct: one field per parameter, `Default` the
/// start values, `from_values` an instance's current values.
fn generate_parameters(path: &Path, vars: &[Var]) -> String {
    let fields = parameter_fields(path, vars);
    let mut s = String::new();
    writeln!(s, "    /// The model's parameters, typed, one field per parameter (an array\n    /// is one vector): `Default` gives the modelDescription's start values.\n    #[derive(Clone, Debug, PartialEq)]\n    pub struct Parameters {{").unwrap();
    for f in &fields {
        writeln!(
            s,
            "        /// {}\n        pub {}: {},",
            f.doc(),
            f.name,
            f.rust_type()
        )
        .unwrap();
    }
    writeln!(s, "    }}\n    impl Default for Parameters {{\n        fn default() -> Self {{\n            Self {{").unwrap();
    for f in &fields {
        writeln!(s, "                {}: {},", f.name, f.start()).unwrap();
    }
    writeln!(s, "            }}\n        }}\n    }}\n    impl Parameters {{\n        /// The parameters as an instance holds them now.\n        pub fn from_values(v: &fmi2_export::Values) -> Self {{\n            Self {{").unwrap();
    for f in &fields {
        writeln!(s, "                {}: {},", f.name, f.read()).unwrap();
    }
    writeln!(s, "            }}\n        }}\n    }}").unwrap();
    s
}

/// Writes `$OUT_DIR/model_description.rs` for the modelDescription at
/// `xml` (relative to the calling crate's manifest directory) and tells
/// cargo to rerun when it changes. The file defines, at the including
/// module: `MODEL_IDENTIFIER`, `GUID`, `XML` (the file's text), `INFO`,
/// `VARIABLES`, `mod vr` (one constant per scalar or array) and
/// `Parameters` (the typed parameters, their defaults the start values).
pub fn generate_tables(xml: &str) {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("run from a build script"));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("run from a build script"));
    let path = root.join(xml);
    let path = path
        .canonicalize()
        .unwrap_or_else(|e| fail(&path, e.to_string()));
    println!("cargo:rerun-if-changed={}", path.display());
    let md = parse(&path);
    let code = format!(
        "// @generated by fmi2-codegen from {}\n{}",
        path.display(),
        generate(&md.model_identifier, &md.guid, &md.variables, &path)
    );
    std::fs::write(out.join("model_description.rs"), code).expect("write OUT_DIR");
}

/// Static C archives that dependencies may link into an FMU library (BLAS
/// and LAPACK for Clarabel with their Fortran runtime): their symbols stay
/// local. Not `ALL`: the Rust crates arrive as archives too, and the fmi2*
/// functions come from one of them (fmi2-export).
const C_ARCHIVES: &str = "libopenblas.a:liblapack.a:libblas.a:liblapack-netlib.a:libblas-netlib.a:libstewart_xerbla.a:libstewart_gfortran_concat.a:libgfortran.a:libquadmath.a:libwinpthread.a";

/// The link arguments of an FMU library, for its build script, for the
/// target being built (`CARGO_CFG_TARGET_*`, not the host's): the library
/// exports the fmi2* functions alone.
pub fn fmu_link_args() {
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    for arg in link_args(&os) {
        println!("cargo:rustc-cdylib-link-arg={arg}");
    }
}

/// [`fmu_link_args`] for a target OS.
///
/// - ELF (Linux): symbols of the static C archives stay local, unused
///   sections go, and the linker's section-bound symbols of the model
///   registry are hidden (rustc's version script keeps every other Rust
///   symbol local).
/// - PE (Windows): rustc's `.def` file already lists the exports. The
///   model registry lives in a section that nothing references by
///   relocation (linkme's `.linkme_MODELS$b`, between its `$a` and `$c`
///   bounds), so section garbage collection, which rustc turns on, would
///   drop the one model and the DLL would know no GUID: it is turned off
///   again (it saves under 1 % of the controller's DLL). Everything is
///   linked statically (libgcc, and the Fortran runtime where one is
///   needed) and the symbol table is stripped, so the DLL imports only
///   what Windows itself ships and carries no link-time names.
pub fn link_args(target_os: &str) -> Vec<String> {
    let exclude = format!("-Wl,--exclude-libs,{C_ARCHIVES}");
    match target_os {
        "windows" => vec![
            exclude,
            "-Wl,--no-gc-sections".into(),
            "-Wl,--strip-all".into(),
            "-static".into(),
        ],
        _ => vec![
            exclude,
            "-Wl,--gc-sections".into(),
            "-Wl,-z,start-stop-visibility=hidden".into(),
        ],
    }
}
