//! Build script of the `stewart` master: checks every modelDescription in
//! `modelDescription/` as one system. Each FMU crate checks its own file (fmi2-codegen); here
//! every same-name connection the master and the SSP make (an output of one
//! model feeding the input of that name of another) must join variables of
//! the same type and unit, so a wire can never carry millimetres into metres.

use std::path::Path;

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    println!("cargo:rerun-if-changed={}", dir.display());
    // Every model there, so a new modelDescription cannot be left out.
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 5,
        "{}: the five models' files",
        dir.display()
    );
    let models: Vec<_> = files
        .iter()
        .map(|path| {
            println!("cargo:rerun-if-changed={}", path.display());
            fmi2_codegen::parse(path)
        })
        .collect();
    let mut connections = 0;
    for to in &models {
        for input in to.variables.iter().filter(|v| v.causality == "input") {
            for from in models.iter().filter(|m| m.guid != to.guid) {
                let Some(out) = from
                    .variables
                    .iter()
                    .find(|v| v.name == input.name && v.causality == "output")
                else {
                    continue;
                };
                connections += 1;
                if (out.ty, &out.unit) != (input.ty, &input.unit) {
                    panic!(
                        "connection {}.{} -> {}.{}: output is {} [{:?}], input is {} [{:?}]",
                        from.model_identifier,
                        out.name,
                        to.model_identifier,
                        input.name,
                        out.ty,
                        out.unit,
                        input.ty,
                        input.unit
                    );
                }
            }
        }
    }
    assert!(connections > 0, "the three models share no connection");
}
