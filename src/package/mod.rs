//! Writes the `.fmu` archives (`modelDescription.xml`, one binary per
//! platform: `binaries/linux64/<modelIdentifier>.so`,
//! `binaries/win64/<modelIdentifier>.dll`; `documentation/index.html`)
//! with the `zip` crate, then the SSP systems (`crate::package::ssp`) and the OSP
//! files (`crate::package::osp`); XML through `quick-xml`'s writer.

pub mod osp;
pub mod ssp;
pub mod variables_doc;
pub mod xml;

use crate::package::xml::{element, io_error, text_element, XmlResult};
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

/// A platform an FMU carries a binary for: its FMI 2.0 folder name under
/// `binaries/`, the cargo target that builds it and its library's file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 2.0 platform folder: `linux64`, `win64`.
    pub folder: &'static str,
    /// The cargo (rustc) target triple.
    pub target: &'static str,
    /// A cdylib's file name is `<prefix><crate library name><suffix>`.
    pub prefix: &'static str,
    pub suffix: &'static str,
}

pub const LINUX64: Platform = Platform {
    folder: "linux64",
    target: "x86_64-unknown-linux-gnu",
    prefix: "lib",
    suffix: ".so",
};

pub const WIN64: Platform = Platform {
    folder: "win64",
    target: "x86_64-pc-windows-gnu",
    prefix: "",
    suffix: ".dll",
};

/// Every platform `stewart package` builds for.
pub const PLATFORMS: [Platform; 2] = [LINUX64, WIN64];

/// The platform this program runs on.
pub const HOST: Platform = if cfg!(windows) { WIN64 } else { LINUX64 };

impl Platform {
    /// The platform of an FMI 2.0 folder name.
    pub fn named(folder: &str) -> Option<Platform> {
        PLATFORMS.into_iter().find(|p| p.folder == folder)
    }

    /// The path of a model's binary inside an FMU archive.
    pub fn binary_in_fmu(&self, model_identifier: &str) -> String {
        format!("binaries/{}/{model_identifier}{}", self.folder, self.suffix)
    }
}

/// The target profile directory (`target/<profile>/`) of an executable that
/// cargo built: the binary itself, a test or a bench (under `deps/`).
pub fn profile_dir(exe: &Path) -> PathBuf {
    let mut dir = exe.parent().unwrap_or(Path::new(".")).to_path_buf();
    if dir.ends_with("deps") || dir.ends_with("examples") {
        dir.pop();
    }
    dir
}

/// The platforms named in `list` (FMI folder names separated by commas,
/// as `STEWART_PLATFORMS` or `--platforms` give them); every platform when
/// `list` is empty. The host's platform is always among them: its
/// libraries are the ones every test and master of this build loads.
pub fn platforms_named(list: &str) -> Result<Vec<Platform>, String> {
    let mut chosen = vec![HOST];
    let names: Vec<&str> = list
        .split(',')
        .map(str::trim)
        .filter(|n| !n.is_empty())
        .collect();
    if names.is_empty() {
        chosen.extend(PLATFORMS.into_iter().filter(|p| *p != HOST));
    }
    for name in names {
        let platform = Platform::named(name).ok_or_else(|| {
            let known: Vec<_> = PLATFORMS.iter().map(|p| p.folder).collect();
            format!("unknown platform '{name}': one of {}", known.join(", "))
        })?;
        if !chosen.contains(&platform) {
            chosen.push(platform);
        }
    }
    Ok(chosen)
}

/// The five FMU libraries built for `platform` with cargo, in the same
/// profile as `host_profile` (`target/release` gives
/// `target/<triple>/release`); returns that profile directory. For the
/// host's own platform nothing is built: cargo built `host_profile`.
pub fn build_libraries(host_profile: &Path, platform: Platform) -> Result<PathBuf, String> {
    if platform == HOST {
        return Ok(host_profile.to_path_buf());
    }
    let dir_name = host_profile
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or("no profile directory")?;
    // cargo's `dev` profile builds into `debug/`.
    let profile_name = if dir_name == "debug" { "dev" } else { dir_name };
    let target_dir = host_profile.parent().ok_or("no target directory")?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = std::process::Command::new(&cargo);
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "build",
            "--profile",
            profile_name,
            "--target",
            platform.target,
        ])
        .arg("--target-dir")
        .arg(target_dir)
        .arg("--lib");
    for (_, crate_name) in LIBRARIES {
        cmd.args(["-p", &crate_name.replace('_', "-")]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("{cargo}: {e} (building the {} libraries)", platform.folder))?;
    if !status.success() {
        return Err(format!(
            "building the {} FMU libraries failed ({status}); scripts/setup.sh installs the cross toolchain, and STEWART_PLATFORMS={} packages this platform's alone",
            platform.folder, HOST.folder
        ));
    }
    Ok(target_dir.join(platform.target).join(dir_name))
}

fn modified(p: &Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// The FMU library of `model_identifier` that cargo built for `platform`
/// in `profile`: `lib<name>.so` (`<name>.dll`) in the profile directory
/// (`cargo build`) or in `deps/` (built as a dependency of `stewart`, by
/// `cargo run` or `cargo test`), whichever is newer.
pub fn library(
    profile: &Path,
    platform: Platform,
    model_identifier: &str,
) -> Result<PathBuf, String> {
    let (_, lib) = LIBRARIES
        .iter()
        .find(|(id, _)| *id == model_identifier)
        .ok_or_else(|| format!("no FMU library for model '{model_identifier}'"))?;
    let file = format!("{}{lib}{}", platform.prefix, platform.suffix);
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

/// Writes `<out_dir>/<modelIdentifier>.fmu` with one binary per platform
/// (`binaries`: the platform and the library cargo built for it), with
/// `resources` (name, contents) under `resources/`.
pub fn write_fmu(
    binaries: &[(Platform, PathBuf)],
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
    for (platform, library) in binaries {
        zip.start_file(
            platform.binary_in_fmu(info.model_identifier),
            opts.unix_permissions(0o755),
        )?;
        let bytes = std::fs::read(library)
            .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", library.display())))?;
        zip.write_all(&bytes)?;
    }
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

/// Packages every model for the platform this program runs on, from the
/// libraries cargo built in `profile` (that of the running test, bench or
/// `stewart`), into `out_dir`; see [`write_all_platforms`].
pub fn write_all(profile: &Path, out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    write_all_platforms(&[(HOST, profile.to_path_buf())], out_dir)
}

/// Packages every model into `out_dir` with one binary per platform (the
/// platform and the profile directory cargo built its libraries in), then
/// the SSP system of the platform, its deck and controller. ShipMotion
/// carries its default RAO table as a resource, for users to read and to
/// start their own from (the library has it built in).
pub fn write_all_platforms(
    builds: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<Vec<PathBuf>, String> {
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
        let binaries = builds
            .iter()
            .map(|(platform, profile)| {
                library(profile, *platform, info.model_identifier).map(|l| (*platform, l))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let fmu = write_fmu(&binaries, info, xml, resources, out_dir)
            .map_err(|e| format!("{}.fmu: {e}", info.model_identifier))?;
        out.push(fmu);
    }
    out.extend(crate::package::ssp::write_all(out_dir)?);
    out.extend(write_osp(out_dir)?);
    Ok(out)
}

/// The OSP files beside the FMUs: a model description per FMU and the
/// system structure of the ship-in-the-loop scenario.
pub fn write_osp(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for info in MODELS {
        let path = out_dir.join(format!("{}_OspModelDescription.xml", info.model_identifier));
        let text = crate::package::osp::model_description(info).map_err(|e| e.to_string())?;
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        out.push(path);
    }
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/sea_hs1_tp8_scale25.toml");
    let sc = crate::master::scenario::Scenario::load(&scenario)?;
    let path = out_dir.join("OspSystemStructure.xml");
    std::fs::write(&path, crate::package::osp::system_structure(&sc)?)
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
