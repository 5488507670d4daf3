//! docs/variables.md documents every variable of every modelDescription.

use stewart::MODELS;

#[test]
fn readme_names_every_variable() {
    let readme = include_str!("../docs/variables.md");
    for info in MODELS {
        for v in info.variables {
            let base = v.name.split('[').next().unwrap();
            assert!(
                readme.contains(&format!("`{base}")),
                "docs/variables.md does not document {} of {}",
                v.name,
                info.model_identifier
            );
        }
    }
}

/// A range cell: a number, or `2 pi` / `-2 pi`.
fn range_value(cell: &str) -> f64 {
    match cell.trim() {
        "2 pi" => std::f64::consts::TAU,
        "-2 pi" => -std::f64::consts::TAU,
        x => x
            .parse()
            .unwrap_or_else(|_| panic!("docs/variables.md range {x} is not a number")),
    }
}

/// The rows of docs/variables.md's range table: (model, element name) -> (min, max),
/// arrays written `name[a..b]` expanded to their elements.
fn readme_ranges() -> std::collections::HashMap<(String, String), (f64, f64)> {
    let readme = include_str!("../docs/variables.md");
    let table = readme
        .split("### Ranges of parameters and inputs")
        .nth(1)
        .expect("docs/variables.md has a section 'Ranges of parameters and inputs'");
    let mut out = std::collections::HashMap::new();
    for line in table.lines().filter(|l| {
        l.starts_with("| Stewart") || l.starts_with("| Base") || l.starts_with("| Ship")
    }) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let (model, name) = (cells[1], cells[2].trim_matches('`'));
        let range = (range_value(cells[5]), range_value(cells[6]));
        let elements: Vec<String> = match name.split_once('[') {
            Some((base, idx)) => {
                let idx = idx.trim_end_matches(']');
                let (a, b) = idx.split_once("..").unwrap_or((idx, idx));
                let (a, b): (usize, usize) = (a.parse().unwrap(), b.parse().unwrap());
                (a..=b).map(|k| format!("{base}[{k}]")).collect()
            }
            None => vec![name.to_string()],
        };
        for e in elements {
            out.insert((model.to_string(), e), range);
        }
    }
    out
}

#[test]
fn readme_states_the_range_of_every_parameter_and_input() {
    use fmi2_export::description::{Causality, VarType};
    let ranges = readme_ranges();
    let mut checked = 0;
    for info in MODELS {
        for v in info.variables {
            let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
            if !settable || !matches!(v.ty, VarType::Real | VarType::Integer) {
                continue;
            }
            let key = (info.model_identifier.to_string(), v.name.to_string());
            let (lo, hi) = ranges
                .get(&key)
                .unwrap_or_else(|| panic!("docs/variables.md gives no range for {key:?}"));
            let close =
                |a: f64, b: Option<f64>| b.is_some_and(|b| (a - b).abs() <= 1e-12 * b.abs());
            assert!(
                close(*lo, v.min) && close(*hi, v.max),
                "docs/variables.md gives [{lo}, {hi}] for {key:?}, the modelDescription [{:?}, {:?}]",
                v.min,
                v.max
            );
            checked += 1;
        }
    }
    assert_eq!(
        checked,
        ranges.len(),
        "docs/variables.md lists ranges of variables that are not settable numbers"
    );
}
