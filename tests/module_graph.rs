//! Every crate of the workspace reads in one direction: no module depends,
//! through the `crate::` and `super::` paths of its code (tests left out),
//! on a module that depends back on it. A module's use of its own
//! ancestors (the items a `mod.rs` defines beside its children) is not a
//! dependency here: the ancestor declares the module, so that edge is
//! always there.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Each module of the crate whose source root is `root`, by its path
/// (`a::b`; the root is ``), with its file.
fn modules(root: &Path) -> BTreeMap<String, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.insert(module_path(root, &path), path);
            }
        }
    }
    out
}

fn module_path(root: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(root).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(
        parts.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        parts.pop();
    }
    parts.join("::")
}

/// The code of a file without its tests and without comment lines.
fn code_of(text: &str) -> String {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    code.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths that start at `text[at..]` (after `crate::` or `super::`):
/// one, or one per item of a `{...}` group.
fn paths_at(text: &str, at: usize) -> Vec<Vec<String>> {
    let rest = &text[at..];
    let mut segments = Vec::new();
    let mut i = 0;
    loop {
        let name: String = rest[i..].chars().take_while(|c| is_ident(*c)).collect();
        let named = !name.is_empty();
        if named {
            i += name.len();
            segments.push(name);
        }
        if rest[i..].starts_with("::{") {
            let group = &rest[i + 3..];
            let end = group.find('}').unwrap_or(group.len());
            return group[..end]
                .split(',')
                .map(|item| {
                    let first: String = item.trim().chars().take_while(|c| is_ident(*c)).collect();
                    segments.iter().cloned().chain(Some(first)).collect()
                })
                .collect();
        }
        if rest[i..].starts_with("::") && named {
            i += 2;
            continue;
        }
        return vec![segments];
    }
}

/// The modules `module` names in `code`, each resolved to the longest
/// module its path names.
fn dependencies(module: &str, code: &str, known: &BTreeMap<String, PathBuf>) -> BTreeSet<String> {
    let own: Vec<String> = module
        .split("::")
        .filter(|s| !s.is_empty())
        .map(String::from)
        .collect();
    let mut deps = BTreeSet::new();
    for start in ["crate::", "super::"] {
        for (at, _) in code.match_indices(start) {
            let before = code[..at].chars().last();
            if before.is_some_and(|c| is_ident(c) || c == ':') {
                continue;
            }
            // `super` is the parent module, whether the module is a file
            // or a folder's mod.rs.
            let mut base = match start {
                "crate::" => Vec::new(),
                _ => own[..own.len().saturating_sub(1)].to_vec(),
            };
            let mut at = at + start.len();
            while code[at..].starts_with("super::") {
                base.pop();
                at += "super::".len();
            }
            for path in paths_at(code, at) {
                let full: Vec<String> = base.iter().cloned().chain(path).collect();
                let found = (0..=full.len())
                    .rev()
                    .map(|k| full[..k].join("::"))
                    .find(|c| known.contains_key(c));
                if let Some(dep) = found {
                    let ancestor = dep.is_empty() || module.starts_with(&format!("{dep}::"));
                    if dep != module && !ancestor {
                        deps.insert(dep);
                    }
                }
            }
        }
    }
    deps
}

fn graph(root: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let known = modules(root);
    known
        .iter()
        .map(|(module, file)| {
            let code = code_of(&std::fs::read_to_string(file).unwrap());
            (module.clone(), dependencies(module, &code, &known))
        })
        .collect()
}

/// A cycle of the graph, as the modules along it, if there is one.
fn a_cycle(g: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        g: &BTreeMap<String, BTreeSet<String>>,
        at: &str,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(k) = path.iter().position(|m| m == at) {
            let mut cycle = path[k..].to_vec();
            cycle.push(at.to_string());
            return Some(cycle);
        }
        if done.contains(at) {
            return None;
        }
        path.push(at.to_string());
        for next in g.get(at).into_iter().flatten() {
            if let Some(c) = visit(g, next, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(at.to_string());
        None
    }
    let mut done = BTreeSet::new();
    g.keys()
        .find_map(|m| visit(g, m, &mut Vec::new(), &mut done))
}

fn crate_roots() -> Vec<PathBuf> {
    let top = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut roots = vec![top.join("src")];
    for group in ["crates", "fmus"] {
        for entry in std::fs::read_dir(top.join(group)).unwrap() {
            let src = entry.unwrap().path().join("src");
            if src.is_dir() {
                roots.push(src);
            }
        }
    }
    roots
}

#[test]
fn no_crate_has_a_circle_of_modules() {
    let roots = crate_roots();
    let mut read = 0;
    for root in &roots {
        let g = graph(root);
        assert!(
            g.contains_key(""),
            "{}: the crate root was not read",
            root.display()
        );
        read += g.len();
        if let Some(cycle) = a_cycle(&g) {
            panic!(
                "{}: the modules {} depend on each other in a circle",
                root.display(),
                cycle.join(" -> ")
            );
        }
    }
    assert!(
        read > 2 * roots.len(),
        "only {read} modules read in {} crates",
        roots.len()
    );
}

/// The check finds a circle where there is one: through a grouped `use`,
/// a `super::` path and a nested module.
#[test]
fn a_circle_of_modules_is_found() {
    let dir = std::env::temp_dir().join(format!("module-graph-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("outer")).unwrap();
    let write = |name: &str, text: &str| std::fs::write(dir.join(name), text).unwrap();
    write("lib.rs", "pub mod a;\npub mod outer;\n");
    write("a.rs", "use crate::outer::{inner::Thing, Other};\n");
    write("outer/mod.rs", "pub mod inner;\npub struct Other;\n");
    write(
        "outer/inner.rs",
        "use super::super::a::X;\npub struct Thing;\n",
    );
    let g = graph(&dir);
    assert_eq!(
        g["a"],
        BTreeSet::from(["outer::inner".to_string(), "outer".to_string()])
    );
    let cycle = a_cycle(&g).expect("a -> outer::inner -> a");
    assert!(cycle.contains(&"a".to_string()) && cycle.contains(&"outer::inner".to_string()));
    write("outer/inner.rs", "use super::Other;\n// use crate::a::X;\n");
    assert_eq!(
        a_cycle(&graph(&dir)),
        None,
        "an ancestor and a comment are not edges"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
