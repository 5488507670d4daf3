//! Writes the `.fmu` archives: `modelDescription.xml`,
//! `binaries/linux64/<modelIdentifier>.so` and `documentation/index.html`.

use crate::fmi::description::{ModelInfo, VarType};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The FMU library built next to the running executable (target/<profile>/).
pub fn library_next_to(exe: &Path) -> PathBuf {
    let mut dir = exe.parent().unwrap_or(Path::new(".")).to_path_buf();
    if dir.ends_with("deps") || dir.ends_with("examples") {
        dir.pop();
    }
    dir.join(format!(
        "{}stewart_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

fn documentation(info: &ModelInfo, xml: &str) -> String {
    let mut html = format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n<h1>{id}</h1>\n\
         <p>FMI 2.0 Co-Simulation. SI units; world frame z up. Variables (from modelDescription.xml):</p>\n\
         <table border=\"1\"><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit / description</th></tr>\n",
        id = info.model_identifier
    );
    let doc = xml_descriptions(xml);
    for v in info.variables {
        let ty = match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        };
        let start = v.start.map(|s| s.to_string()).unwrap_or_default();
        let desc = doc
            .iter()
            .find(|(n, _)| n == v.name)
            .map(|(_, d)| d.as_str())
            .unwrap_or("");
        html += &format!(
            "<tr><td>{}</td><td>{}</td><td>{ty}</td><td>{:?}</td><td>{:?}</td><td>{start}</td><td>{desc}</td></tr>\n",
            v.name, v.vr, v.causality, v.variability
        );
    }
    html + "</table></body></html>\n"
}

/// (name, "unit: description") of every ScalarVariable, by plain scanning.
fn xml_descriptions(xml: &str) -> Vec<(String, String)> {
    let attr = |s: &str, a: &str| -> Option<String> {
        let k = format!("{a}=\"");
        let i = s.find(&k)? + k.len();
        Some(s[i..i + s[i..].find('"')?].to_string())
    };
    xml.split("<ScalarVariable ")
        .skip(1)
        .filter_map(|chunk| {
            let head = &chunk[..chunk.find("</ScalarVariable>").unwrap_or(chunk.len())];
            let unit = attr(head, "unit")
                .map(|u| format!("[{u}] "))
                .unwrap_or_default();
            Some((
                attr(head, "name")?,
                format!("{unit}{}", attr(head, "description")?),
            ))
        })
        .collect()
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` from the library `so`.
pub fn write_fmu(
    so: &Path,
    info: &ModelInfo,
    xml: &str,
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
    zip.write_all(documentation(info, xml).as_bytes())?;
    zip.finish()?;
    std::fs::rename(&tmp, &path)?;
    Ok(path)
}

/// Packages every model into `out_dir`, then the SSP system of all three.
pub fn write_all(so: &Path, out_dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    use crate::models::{base_motion, stewart_controller, stewart_platform};
    Ok(vec![
        write_fmu(so, &stewart_platform::INFO, stewart_platform::XML, out_dir)?,
        write_fmu(so, &base_motion::INFO, base_motion::XML, out_dir)?,
        write_fmu(
            so,
            &stewart_controller::INFO,
            stewart_controller::XML,
            out_dir,
        )?,
        write_ssp(out_dir)?,
    ])
}

/// Component names in the SSP system and the model each instantiates.
pub const SSP_COMPONENTS: [(&str, &str); 3] = [
    ("deck", "BaseMotion"),
    ("plant", "StewartPlatform"),
    ("controller", "StewartController"),
];

/// Connections by the same-name rule: every input of one component that
/// another component has as an output, as (from, connector, to).
pub fn ssp_connections() -> Vec<(&'static str, &'static str, &'static str)> {
    use crate::fmi::description::Causality;
    let info = |id: &str| {
        *crate::models::ALL
            .iter()
            .find(|i| i.model_identifier == id)
            .expect("model")
    };
    let mut out = Vec::new();
    for (to, to_id) in SSP_COMPONENTS {
        for input in info(to_id)
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
        {
            let from = SSP_COMPONENTS.iter().find(|(from, id)| {
                *from != to
                    && info(id)
                        .variables
                        .iter()
                        .any(|v| v.name == input.name && v.causality == Causality::Output)
            });
            if let Some((from, _)) = from {
                out.push((*from, input.name, to));
            }
        }
    }
    out
}

fn ssd() -> String {
    use crate::fmi::description::{Causality, VarType};
    let info = |id: &str| {
        *crate::models::ALL
            .iter()
            .find(|i| i.model_identifier == id)
            .expect("model")
    };
    let mut x = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"StewartSystem\" \
         description=\"Ship-mounted Stewart platform: deck motion, plant and controller wired by name\">\n  <ssd:System name=\"StewartSystem\">\n    <ssd:Elements>\n",
    );
    for (name, id) in SSP_COMPONENTS {
        x += &format!("      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{id}.fmu\">\n        <ssd:Connectors>\n");
        for v in info(id).variables.iter().filter(|v| {
            matches!(v.causality, Causality::Input | Causality::Output) && v.ty == VarType::Real
        }) {
            let kind = if v.causality == Causality::Input {
                "input"
            } else {
                "output"
            };
            x += &format!("          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n", v.name);
        }
        x += "        </ssd:Connectors>\n      </ssd:Component>\n";
    }
    x += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (from, c, to) in ssp_connections() {
        x += &format!("      <ssd:Connection startElement=\"{from}\" startConnector=\"{c}\" endElement=\"{to}\" endConnector=\"{c}\"/>\n");
    }
    x + "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"20.0\"/>\n</ssd:SystemStructureDescription>\n"
}

/// Writes `<out_dir>/StewartSystem.ssp`: SystemStructure.ssd and the three
/// FMUs (already in `out_dir`) as resources.
pub fn write_ssp(out_dir: &Path) -> std::io::Result<PathBuf> {
    let path = out_dir.join("StewartSystem.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path)?);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("SystemStructure.ssd", opts)?;
    zip.write_all(ssd().as_bytes())?;
    for (_, id) in SSP_COMPONENTS {
        zip.start_file(format!("resources/{id}.fmu"), opts)?;
        zip.write_all(&std::fs::read(out_dir.join(format!("{id}.fmu")))?)?;
    }
    zip.finish()?;
    Ok(path)
}
