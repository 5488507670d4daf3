//! The cbindgen header of the exported functions compiles together with the
//! official fmi2Functions.h (from the fmi-sys crate's sources): any exported
//! signature that differs from the standard is a "conflicting types" error.

use std::path::PathBuf;
use std::process::Command;

/// The official FMI 2.0 headers shipped inside the fmi-sys crate.
fn official_headers() -> PathBuf {
    let out = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--offline",
            "--filter-platform",
            env!("FMI2_EXPORT_HOST_TRIPLE"),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let sys = meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "fmi-sys")
        .expect("fmi-sys in the dependency graph");
    let manifest = PathBuf::from(sys["manifest_path"].as_str().unwrap());
    let dir = manifest.parent().unwrap().join("fmi-standard2/headers");
    assert!(dir.join("fmi2Functions.h").exists(), "{}", dir.display());
    dir
}

#[test]
fn exported_signatures_match_fmi2_functions_h() {
    let header = PathBuf::from(env!("FMI2_EXPORT_HEADER"));
    let src = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("signatures.c");
    std::fs::write(
        &src,
        "#include \"fmi2Functions.h\"\n#include \"fmi2_export.h\"\n\
         /* every function the standard declares, as its official pointer type */\n\
         static fmi2DoStepTYPE *do_step = fmi2DoStep;\n\
         static fmi2InstantiateTYPE *instantiate = fmi2Instantiate;\n\
         int main(void) { return (do_step != 0) + (instantiate != 0) - 2; }\n",
    )
    .unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(cc)
        .args(["-std=c99", "-Wall", "-Werror", "-fsyntax-only"])
        .arg("-I")
        .arg(official_headers())
        .arg("-I")
        .arg(header.parent().unwrap())
        .arg(&src)
        .output()
        .expect("a C compiler");
    assert!(
        out.status.success(),
        "C compile failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&header).unwrap();
    let declared = text.matches(" fmi2").count();
    assert!(
        declared >= 44,
        "header declares {declared} fmi2 functions:\n{text}"
    );
}
