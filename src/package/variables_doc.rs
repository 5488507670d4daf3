//! docs/variables.md, written from the modelDescriptions: the prose of
//! `docs/templates/variables.md` with one table per model in place of its
//! `{{table Model}}` line. The XML stays the one declaration of every
//! variable; this page cannot drift from it.

use fmi2_export::description::{Causality, Variable};
use fmi2_export::{ModelInfo, VarType};

/// The page's prose, with a `{{table Model}}` line for each model.
pub const TEMPLATE: &str = include_str!("../../docs/templates/variables.md");

/// The page for `models`; refused when the template has no table line for
/// one of them, or one for a model that is not there.
pub fn document(models: &[&ModelInfo]) -> Result<String, String> {
    let mut out = String::new();
    let mut placed = Vec::new();
    for line in TEMPLATE.lines() {
        match line
            .strip_prefix("{{table ")
            .and_then(|r| r.strip_suffix("}}"))
        {
            Some(id) => {
                let info = models
                    .iter()
                    .find(|m| m.model_identifier == id)
                    .ok_or_else(|| {
                        format!("the template has a table for {id}, which is no model")
                    })?;
                out.push_str(&table(info));
                placed.push(id);
            }
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    match models
        .iter()
        .find(|m| !placed.contains(&m.model_identifier))
    {
        Some(m) => Err(format!(
            "docs/templates/variables.md has no {{{{table {}}}}} line",
            m.model_identifier
        )),
        None => Ok(out),
    }
}

/// Consecutive elements of one array that share what a row shows but the
/// start value and the meaning; a scalar alone.
fn rows(vars: &[Variable]) -> Vec<&[Variable]> {
    let mut out: Vec<&[Variable]> = Vec::new();
    let mut start = 0;
    for k in 1..=vars.len() {
        let same = k < vars.len() && {
            let (a, b) = (&vars[k - 1], &vars[k]);
            let base = |v: &Variable| v.name.split_once('[').map(|(b, _)| b);
            base(a).is_some()
                && base(a) == base(b)
                && (a.causality, a.ty, a.unit, a.display_unit)
                    == (b.causality, b.ty, b.unit, b.display_unit)
                && (a.min, a.max) == (b.min, b.max)
        };
        if !same {
            out.push(&vars[start..k]);
            start = k;
        }
    }
    out
}

fn table(info: &ModelInfo) -> String {
    let mut out = String::from(
        "| name | causality | type | unit (display) | start | min | max | meaning |\n|---|---|---|---|---|---|---|---|\n",
    );
    for group in rows(info.variables) {
        let first = &group[0];
        let cells = [
            format!("`{}`", name(group)),
            causality(first.causality).to_string(),
            type_name(first.ty).to_string(),
            unit(first),
            start(group),
            first.min.map_or(String::new(), number),
            first.max.map_or(String::new(), number),
            meaning(group).replace('|', "\\|"),
        ];
        out.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    out
}

/// `name`, or `name[a..b]` for the elements of a row.
fn name(group: &[Variable]) -> String {
    let index = |v: &Variable| {
        v.name
            .split_once('[')
            .map(|(b, i)| (b, i.trim_end_matches(']')))
    };
    match (index(&group[0]), index(&group[group.len() - 1])) {
        (Some((base, a)), Some((_, b))) if group.len() > 1 => format!("{base}[{a}..{b}]"),
        _ => group[0].name.to_string(),
    }
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn unit(v: &Variable) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) if d != u => format!("{u} ({d})"),
        (Some(u), _) => u.to_string(),
        _ => String::new(),
    }
}

/// A number as the XML would carry it, short: `2 pi` for 2 pi, exponents
/// for the very large and the very small.
fn number(x: f64) -> String {
    if (x.abs() - std::f64::consts::TAU).abs() < 1e-12 {
        return if x > 0.0 { "2 pi" } else { "-2 pi" }.to_string();
    }
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn start_of(v: &Variable) -> String {
    match (v.ty, v.start, v.start_text) {
        (VarType::String, _, Some(t)) => format!("\"{t}\""),
        (VarType::Boolean, Some(x), _) => (x != 0.0).to_string(),
        (VarType::Integer, Some(x), _) => format!("{}", x as i64),
        (_, Some(x), _) => number(x),
        _ => String::new(),
    }
}

/// One start value when the elements share it, else all of them.
fn start(group: &[Variable]) -> String {
    let starts: Vec<String> = group.iter().map(start_of).collect();
    if starts.iter().all(|s| *s == starts[0]) {
        starts[0].clone()
    } else {
        format!("[{}]", starts.join(", "))
    }
}

/// The description; for a row of elements whose descriptions differ only
/// in their index, that description with `k` for it, else the first's with
/// "(and so on per element)".
fn meaning(group: &[Variable]) -> String {
    let first = group[0].description;
    if group.len() == 1 || group.iter().all(|v| v.description == first) {
        return first.to_string();
    }
    let index = |v: &Variable| {
        v.name
            .split_once('[')
            .map(|(_, i)| i.trim_end_matches(']').to_string())
            .unwrap_or_default()
    };
    let general = first.replacen(&format!(" {}", index(&group[0])), " k", 1);
    let follows = group
        .iter()
        .all(|v| v.description.replacen(&format!(" {}", index(v)), " k", 1) == general);
    if follows && general != first {
        return general;
    }
    one_word_apart(group).unwrap_or_else(|| format!("{first} (and so on per element)"))
}

/// Descriptions of as many words that differ in one word only: that word
/// written `x/y/z` (each element's in order).
fn one_word_apart(group: &[Variable]) -> Option<String> {
    let words: Vec<Vec<&str>> = group
        .iter()
        .map(|v| v.description.split(' ').collect())
        .collect();
    let n = words[0].len();
    if words.iter().any(|w| w.len() != n) {
        return None;
    }
    let differ: Vec<usize> = (0..n)
        .filter(|&i| words.iter().any(|w| w[i] != words[0][i]))
        .collect();
    let [at] = differ[..] else {
        return None;
    };
    let mut out = words[0].clone();
    let joined = words.iter().map(|w| w[at]).collect::<Vec<_>>().join("/");
    out[at] = &joined;
    Some(out.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MODELS;

    /// Every variable of every model is in exactly one row, whose name
    /// range, causality, unit and range are its own, and whose start is its
    /// start or lists it in its place.
    #[test]
    fn every_variable_is_in_one_row_as_it_is_declared() {
        for info in MODELS {
            let grouped = rows(info.variables);
            assert_eq!(
                grouped.iter().map(|g| g.len()).sum::<usize>(),
                info.variables.len()
            );
            for group in grouped {
                let row_start = start(group);
                for (k, v) in group.iter().enumerate() {
                    assert_eq!(
                        (v.causality, v.unit, v.min, v.max),
                        (
                            group[0].causality,
                            group[0].unit,
                            group[0].min,
                            group[0].max
                        )
                    );
                    let listed = row_start == start_of(v)
                        || row_start
                            .trim_matches(|c| c == '[' || c == ']')
                            .split(", ")
                            .nth(k)
                            == Some(start_of(v).as_str());
                    assert!(listed, "{}: {row_start} vs {}", v.name, start_of(v));
                }
                let n = name(group);
                let first = group[0].name.split('[').next().unwrap();
                assert!(n.starts_with(first), "{n}");
            }
        }
    }

    #[test]
    fn a_meaning_generalizes_the_index_only_when_that_is_all_that_differs() {
        let leg = |k: usize, text: &'static str| Variable {
            name: Box::leak(format!("leg_force[{k}]").into_boxed_str()),
            description: text,
            ..crate::MODELS[0].variables[0]
        };
        let same = [leg(1, "Force of leg 1, N"), leg(2, "Force of leg 2, N")];
        assert_eq!(meaning(&same), "Force of leg k, N");
        let axes = [leg(1, "Force, world x"), leg(2, "Force, world y")];
        assert_eq!(meaning(&axes), "Force, world x/y");
        let differ = [leg(1, "Deck roll"), leg(2, "Pitch of the deck")];
        assert_eq!(meaning(&differ), "Deck roll (and so on per element)");
        assert_eq!(number(1e10), "1e10");
        assert_eq!(number(-std::f64::consts::TAU), "-2 pi");
        assert_eq!(number(0.18), "0.18");
    }
}
