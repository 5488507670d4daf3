//! Writes the `.fmu` archives (`modelDescription.xml`,
//! `binaries/linux64/<modelIdentifier>.so`, `documentation/index.html`)
//! with the `zip` crate, then the SSP systems (`crate::ssp`) and the OSP
//! files (`crate::osp`); XML through `quick-xml`'s writer.

use crate::xml::{element, io_error, text_element, XmlResult};
use crate::MODELS;
use fmi2_export::description::{ModelInfo, VarType};
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::SystemTime;
use zip::write::SimpleFileOptions;

/// Each FMU's model and the cargo library name its cdylib is built as.
pub const LIBRARIES: [(&str, &str); 5] = [
    ("StewartPlatform", "stewart_platform_fmu"),
    ("BaseMotion", "base_motion_fmu"),
    ("StewartController", "stewart_controller_fmu"),
    ("ShipMotion", "ship_motion_fmu"),
    ("ShipDeck", "ship_deck_fmu"),
];

/// The target profile directory (`target/<profile>/`) of an executable that
/// cargo built: the binary itself, a test or a bench (under `deps/`).
pub fn profile_dir(exe: &Path) -> PathBuf {
    let mut dir = exe.parent().unwrap_or(Path::new(".")).to_path_buf();
    if dir.ends_with("deps") || dir.ends_with("examples") {
        dir.pop();
    }
    dir
}

fn modified(p: &Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// The FMU library of `model_identifier` that cargo built in `profile`:
/// `lib<name>.so` in the profile directory (`cargo build`) or in `deps/`
/// (built as a dependency of `stewart`, by `cargo run` or `cargo test`),
/// whichever is newer.
pub fn library(profile: &Path, model_identifier: &str) -> Result<PathBuf, String> {
    let (_, lib) = LIBRARIES
        .iter()
        .find(|(id, _)| *id == model_identifier)
        .ok_or_else(|| format!("no FMU library for model '{model_identifier}'"))?;
    let file = format!(
        "{}{lib}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    [profile.join(&file), profile.join("deps").join(&file)]
        .into_iter()
        .filter_map(|p| modified(&p).map(|t| (t, p)))
        .max_by_key(|(t, _)| *t)
        .map(|(_, p)| p)
        .ok_or_else(|| {
            format!(
                "{file} not found in {0} or {0}/deps: build it with `cargo build --release --workspace` (or run `cargo run --release`, which builds it as a dependency)",
                profile.display()
            )
        })
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// `documentation/index.html`: every variable of the model with its value
/// reference, type, causality, variability, start value, unit and meaning.
pub fn documentation(info: &ModelInfo) -> XmlResult<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 1);
    w.get_mut().extend_from_slice(b"<!DOCTYPE html>\n");
    let id = info.model_identifier;
    w.write_event(Event::Start(element("html", &[("lang", "en")])))?;
    w.write_event(Event::Start(BytesStart::new("head")))?;
    w.write_event(Event::Empty(element("meta", &[("charset", "utf-8")])))?;
    text_element(&mut w, "title", &[], id)?;
    w.write_event(Event::End(BytesEnd::new("head")))?;
    w.write_event(Event::Start(BytesStart::new("body")))?;
    text_element(&mut w, "h1", &[], id)?;
    text_element(
        &mut w,
        "p",
        &[],
        "FMI 2.0 Co-Simulation. SI units; world frame z up; quaternions scalar first. Variables (from modelDescription.xml):",
    )?;
    w.write_event(Event::Start(element("table", &[("border", "1")])))?;
    let header = [
        "name",
        "vr",
        "type",
        "causality",
        "variability",
        "start",
        "unit (display)",
        "description",
    ];
    w.write_event(Event::Start(BytesStart::new("tr")))?;
    for h in header {
        text_element(&mut w, "th", &[], h)?;
    }
    w.write_event(Event::End(BytesEnd::new("tr")))?;
    for v in info.variables {
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        let cells = [
            v.name.to_string(),
            v.vr.to_string(),
            type_name(v.ty).to_string(),
            format!("{:?}", v.causality),
            format!("{:?}", v.variability),
            v.start.map(|s| s.to_string()).unwrap_or_default(),
            unit,
            v.description.to_string(),
        ];
        w.write_event(Event::Start(BytesStart::new("tr")))?;
        for c in &cells {
            text_element(&mut w, "td", &[], c)?;
        }
        w.write_event(Event::End(BytesEnd::new("tr")))?;
    }
    for tag in ["table", "body", "html"] {
        w.write_event(Event::End(BytesEnd::new(tag)))?;
    }
    Ok(String::from_utf8(w.into_inner()).expect("UTF-8"))
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` from the library `so`, with
/// `resources` (name, contents) under `resources/`.
pub fn write_fmu(
    so: &Path,
    info: &ModelInfo,
    xml: &str,
    resources: &[(&str, &str)],
    out_dir: &Path,
) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(out_dir)?;
    let path = out_dir.join(format!("{}.fmu", info.model_identifier));
    let tmp = path.with_extension("fmu.tmp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&tmp)?);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.start_file(
        format!("binaries/linux64/{}.so", info.model_identifier),
        opts.unix_permissions(0o755),
    )?;
    zip.write_all(&std::fs::read(so)?)?;
    zip.start_file("documentation/index.html", opts)?;
    zip.write_all(documentation(info).map_err(io_error)?.as_bytes())?;
    for (name, contents) in resources {
        zip.start_file(format!("resources/{name}"), opts)?;
        zip.write_all(contents.as_bytes())?;
    }
    zip.finish()?;
    std::fs::rename(&tmp, &path)?;
    Ok(path)
}

/// Packages every model from the libraries cargo built in `profile` into
/// `out_dir`, then the SSP system of the platform, its deck and controller.
/// ShipMotion carries its default RAO table as a resource, for users to
/// read and to start their own from (the library has it built in).
pub fn write_all(profile: &Path, out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    use crate::{base_motion, ship_deck, ship_motion, stewart_controller, stewart_platform};
    let rao = [("generic_vessel.csv", seakeeping::rao::GENERIC_VESSEL)];
    let fmus: [(_, _, &[(&str, &str)]); 5] = [
        (&stewart_platform::INFO, stewart_platform::XML, &[]),
        (&base_motion::INFO, base_motion::XML, &[]),
        (&stewart_controller::INFO, stewart_controller::XML, &[]),
        (&ship_motion::INFO, ship_motion::XML, &rao),
        (&ship_deck::INFO, ship_deck::XML, &[]),
    ];
    let mut out = Vec::new();
    for (info, xml, resources) in fmus {
        let so = library(profile, info.model_identifier)?;
        let fmu = write_fmu(&so, info, xml, resources, out_dir)
            .map_err(|e| format!("{}: {e}", so.display()))?;
        out.push(fmu);
    }
    out.extend(crate::ssp::write_all(out_dir)?);
    out.extend(write_osp(out_dir)?);
    Ok(out)
}

/// The OSP files beside the FMUs: a model description per FMU and the
/// system structure of the ship-in-the-loop scenario.
pub fn write_osp(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for info in MODELS {
        let path = out_dir.join(format!("{}_OspModelDescription.xml", info.model_identifier));
        let text = crate::osp::model_description(info).map_err(|e| e.to_string())?;
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        out.push(path);
    }
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/sea_hs1_tp8_scale25.toml");
    let sc = crate::scenario::Scenario::load(&scenario)?;
    let path = out_dir.join("OspSystemStructure.xml");
    std::fs::write(&path, crate::osp::system_structure(&sc)?)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    out.push(path);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documentation_is_well_formed_and_lists_every_variable() {
        for info in MODELS {
            let html = documentation(info).unwrap();
            let body = html.trim_start_matches("<!DOCTYPE html>\n");
            let doc = roxmltree::Document::parse(body).unwrap();
            let rows = doc.descendants().filter(|n| n.has_tag_name("tr")).count();
            assert_eq!(rows, info.variables.len() + 1, "{}", info.model_identifier);
        }
    }
}
