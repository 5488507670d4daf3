//! The README documents every variable of every modelDescription.

use stewart::MODELS;

#[test]
fn readme_names_every_variable() {
    let readme = include_str!("../README.md");
    for info in MODELS {
        for v in info.variables {
            let base = v.name.split('[').next().unwrap();
            assert!(
                readme.contains(&format!("`{base}")),
                "README.md does not document {} of {}",
                v.name,
                info.model_identifier
            );
        }
    }
}
