//! The report's prose lives in `prose.md` beside this file, one section per
//! `<!-- name -->` marker; the report takes a section by name and fills its
//! `{figure}` placeholders with numbers it formats itself.

const TEXT: &str = include_str!("prose.md");

/// The text of section `name`.
fn section(name: &str) -> &'static str {
    let marker = format!("<!-- {name} -->\n");
    let start = TEXT
        .find(&marker)
        .unwrap_or_else(|| panic!("src/report/prose.md has no section {name}"))
        + marker.len();
    let rest = &TEXT[start..];
    let end = rest.find("\n<!-- ").unwrap_or(rest.len() - 1);
    &rest[..end]
}

/// Section `name` as it stands: a section without figures.
pub fn text(name: &str) -> String {
    fill(name, &[])
}

/// Section `name` with each `{key}` replaced by its value. Every key must
/// appear in the section and every placeholder must get a value.
pub fn fill(name: &str, values: &[(&str, String)]) -> String {
    let mut out = section(name).to_string();
    for (key, value) in values {
        let placeholder = format!("{{{key}}}");
        assert!(
            out.contains(&placeholder),
            "section {name} has no placeholder {placeholder}"
        );
        out = out.replace(&placeholder, value);
    }
    if let Some(at) = out.find('{') {
        let left: String = out[at..].chars().take(40).collect();
        panic!("section {name} has a placeholder without a value: {left}");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every section the report's sources take exists, and each file
    /// section is taken by one of them.
    #[test]
    fn every_section_is_in_the_prose_and_used() {
        let sources = [
            include_str!("mod.rs"),
            include_str!("sweep.rs"),
            include_str!("transmissibility.rs"),
        ]
        .concat();
        let used: std::collections::BTreeSet<&str> = ["prose::text(", "prose::fill("]
            .iter()
            .flat_map(|call| sources.split(call).skip(1))
            .filter_map(|rest| rest.trim_start().strip_prefix('"'))
            .map(|rest| &rest[..rest.find('"').unwrap()])
            .collect();
        let defined: std::collections::BTreeSet<&str> = TEXT
            .lines()
            .filter_map(|l| l.strip_prefix("<!-- ")?.strip_suffix(" -->"))
            .filter(|n| !n.contains(' '))
            .collect();
        assert_eq!(used, defined);
        for name in used {
            section(name);
        }
    }

    #[test]
    fn a_section_is_filled_and_ends_before_the_next_marker() {
        let t = fill(
            "highlighted_ratios",
            &[
                ("idc_position_ratio", "22.0".into()),
                ("idc_swing_ratio", "13.0".into()),
            ],
        );
        assert!(t.starts_with("\nRatios the dissertation highlights"), "{t}");
        assert!(
            t.contains("= 22.0 here") && t.ends_with(".\n") && !t.contains("<!--"),
            "{t}"
        );
    }

    #[test]
    #[should_panic(expected = "without a value")]
    fn a_placeholder_left_unfilled_is_an_error() {
        text("intro");
    }
}
