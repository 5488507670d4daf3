//! Build script: the modelDescription XML files are the single source of
//! truth for variables. This reads `modelDescription/*.xml`, checks them
//! (value references, arrays, units, ModelStructure) and generates the Rust
//! variable tables and value-reference constants, so code and XML cannot
//! drift. It also runs cbindgen to write the C header of the exported API.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

struct Var {
    name: String,
    vr: u32,
    ty: &'static str,
    causality: String,
    variability: String,
    start: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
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

fn snake(id: &str) -> String {
    let mut out = String::new();
    for (i, ch) in id.chars().enumerate() {
        if ch.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.push(ch.to_ascii_lowercase());
    }
    out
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

fn parse(file: &Path) -> (String, String, Vec<Var>) {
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
            start: num(file, &t, "start"),
            min: num(file, &t, "min"),
            max: num(file, &t, "max"),
            name,
        });
    }
    check_structure(file, &root, &vars);
    (id, guid, vars)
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

fn generate(id: &str, guid: &str, vars: &[Var], path: &Path) -> String {
    let mut s = String::new();
    let m = snake(id);
    writeln!(s, "/// Generated from `{}`.", path.display()).unwrap();
    writeln!(s, "pub mod {m} {{\n    use crate::fmi::description::*;").unwrap();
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
        "    pub static INFO: ModelInfo = ModelInfo {{ model_identifier: MODEL_IDENTIFIER, guid: GUID, variables: VARIABLES, n_real: {}, n_integer: {}, n_boolean: {} }};",
        count("Real"),
        count("Integer"),
        count("Boolean")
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
            "        Variable {{ name: {:?}, vr: {}, ty: VarType::{}, causality: Causality::{}, variability: Variability::{}, start: {}, min: {}, max: {} }},",
            v.name,
            v.vr,
            v.ty,
            caus(&v.causality),
            var(&v.variability),
            opt(v.start),
            opt(v.min),
            opt(v.max)
        )
        .unwrap();
    }
    writeln!(s, "    ];\n    /// Value references, one constant per scalar or array.\n    pub mod vr {{\n        use crate::fmi::description::*;").unwrap();
    let mut arrays: BTreeMap<String, Vec<(usize, &Var)>> = BTreeMap::new();
    for v in vars {
        match split_index(&v.name) {
            Some((base, k)) => arrays.entry(base.to_string()).or_default().push((k, v)),
            None => {
                let ty = if v.ty == "Real" { "Real" } else { v.ty };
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
    writeln!(s, "    }}\n}}").unwrap();
    s
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    let md = root.join("modelDescription");
    println!("cargo:rerun-if-changed={}", md.display());
    let mut files: Vec<PathBuf> = std::fs::read_dir(&md)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    files.sort();
    let mut code = String::from("// @generated by build.rs from modelDescription/*.xml\n");
    let mut ids = Vec::new();
    for f in &files {
        println!("cargo:rerun-if-changed={}", f.display());
        let (id, guid, vars) = parse(f);
        code += &generate(&id, &guid, &vars, f);
        ids.push(snake(&id));
    }
    writeln!(code, "/// Every model described in modelDescription/.").unwrap();
    writeln!(
        code,
        "pub static ALL: &[&crate::fmi::description::ModelInfo] = &[{}];",
        ids.iter()
            .map(|m| format!("&{m}::INFO"))
            .collect::<Vec<_>>()
            .join(", ")
    )
    .unwrap();
    std::fs::write(out.join("model_descriptions.rs"), code).unwrap();
    write_header(&root, &out);
    link_static_blas();
    // The FMU library exports fmi2* only: keep symbols of static C archives
    // pulled in by dependencies (fmi-sys's logger, BLAS later) local.
    println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs,ALL");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--gc-sections");
}

fn write_header(root: &Path, out: &Path) {
    let export = root.join("src/fmi/export.rs");
    let cfg = root.join("cbindgen.toml");
    println!("cargo:rerun-if-changed={}", export.display());
    println!("cargo:rerun-if-changed={}", cfg.display());
    let config = cbindgen::Config::from_file(&cfg).expect("cbindgen.toml");
    let header = out.join("stewart_fmu.h");
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(&export)
        .generate()
        .expect("cbindgen failed on src/fmi/export.rs")
        .write_to_file(&header);
    println!("cargo:rustc-env=STEWART_FMU_HEADER={}", header.display());
    println!(
        "cargo:rustc-env=STEWART_HOST_TRIPLE={}",
        std::env::var("HOST").unwrap()
    );
}

/// Clarabel's SDP cones call BLAS and LAPACK. Link Debian's static,
/// single-threaded OpenBLAS and the static Fortran runtime it needs, so the
/// FMU library depends on nothing beyond libc, libm and libgcc_s.
fn link_static_blas() {
    let openblas = std::env::var("STEWART_OPENBLAS_DIR")
        .unwrap_or_else(|_| "/usr/lib/x86_64-linux-gnu/openblas-serial".into());
    let gcc = std::env::var("STEWART_GCC_LIB_DIR")
        .unwrap_or_else(|_| "/usr/lib/gcc/x86_64-linux-gnu/12".into());
    for (dir, lib) in [
        (&openblas, "libopenblas.a"),
        (&gcc, "libgfortran.a"),
        (&gcc, "libquadmath.a"),
    ] {
        if !Path::new(dir).join(lib).exists() {
            panic!("{dir}/{lib} not found: run scripts/setup.sh (Debian packages libopenblas-serial-dev and libgfortran-12-dev)");
        }
    }
    println!("cargo:rerun-if-env-changed=STEWART_OPENBLAS_DIR");
    println!("cargo:rerun-if-env-changed=STEWART_GCC_LIB_DIR");
    println!("cargo:rustc-link-search=native={openblas}");
    println!("cargo:rustc-link-search=native={gcc}");
    println!("cargo:rustc-link-lib=static=openblas");
    println!("cargo:rustc-link-lib=static=gfortran");
    println!("cargo:rustc-link-lib=static=quadmath");
}
