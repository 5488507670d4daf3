//! Writes the C header of the exported API with cbindgen, so that a test can
//! compile it against the official fmi2Functions.h.

use std::path::PathBuf;

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    let export = root.join("src/export.rs");
    let cfg = root.join("cbindgen.toml");
    println!("cargo:rerun-if-changed={}", export.display());
    println!("cargo:rerun-if-changed={}", cfg.display());
    let config = cbindgen::Config::from_file(&cfg).expect("cbindgen.toml");
    let header = out.join("fmi2_export.h");
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(&export)
        .generate()
        .expect("cbindgen failed on src/export.rs")
        .write_to_file(&header);
    println!("cargo:rustc-env=FMI2_EXPORT_HEADER={}", header.display());
    println!(
        "cargo:rustc-env=FMI2_EXPORT_HOST_TRIPLE={}",
        std::env::var("HOST").unwrap()
    );
}
