//! docs/variables.md is what the modelDescriptions give: `stewart
//! variables` writes it, and a page that differs (an XML edited, a
//! variable added) fails here until it is written again.

use stewart::package::variables_doc::document;
use stewart::MODELS;

#[test]
fn the_variables_page_is_what_the_model_descriptions_give() {
    let page = document(&MODELS).unwrap();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    let written = std::fs::read_to_string(path).unwrap();
    if written != page {
        let line = written
            .lines()
            .zip(page.lines())
            .position(|(a, b)| a != b)
            .map_or(written.lines().count().min(page.lines().count()), |k| k);
        panic!(
            "docs/variables.md differs from the modelDescriptions from line {}: write it again with `cargo run --release -q -- variables > docs/variables.md`",
            line + 1
        );
    }
}

#[test]
fn every_variable_of_every_model_is_named_on_the_page() {
    let page = document(&MODELS).unwrap();
    for info in MODELS {
        for v in info.variables {
            let base = v.name.split('[').next().unwrap();
            assert!(
                page.contains(&format!("`{base}")),
                "{} of {} is not on the page",
                v.name,
                info.model_identifier
            );
        }
    }
}
