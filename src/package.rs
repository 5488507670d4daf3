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

/// Packages every model into `out_dir`.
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
    ])
}
