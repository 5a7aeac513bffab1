//! The house rules that code review would otherwise have to remember (docs/architecture.md):
//! no import cycle between top-level modules, the data and format layers never reach media,
//! setup, detection or the app, GUI files stay small, panels never see the `App`, and the
//! README's key table is the one the app shows.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level modules, each with the files it is made of.
fn modules() -> BTreeMap<String, Vec<PathBuf>> {
    let mut m: BTreeMap<String, Vec<PathBuf>> = BTreeMap::new();
    for e in std::fs::read_dir(src()).unwrap().flatten() {
        let p = e.path();
        let name = p.file_stem().unwrap().to_string_lossy().into_owned();
        if name == "lib" || name == "main" {
            continue;
        }
        let mut files = Vec::new();
        if p.is_dir() {
            rust_files(&p, &mut files);
        } else {
            files.push(p);
        }
        m.entry(name).or_default().extend(files);
    }
    m
}

/// Top-level modules a file names: `crate::x…` paths and `use crate::{x, y::z}` groups.
fn references(text: &str, known: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    // Comments name modules without using them.
    let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
    let mut rest = code.as_str();
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // The first segment of each path in the group, at brace depth 0.
            let (mut depth, mut first, mut word) = (0, true, String::new());
            for c in group.chars() {
                if c.is_alphanumeric() || c == '_' {
                    word.push(c);
                    continue;
                }
                if !word.is_empty() {
                    if depth == 0 && first && known.contains(&word) {
                        out.insert(word.clone());
                    }
                    first = false;
                    word.clear();
                }
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => first = true,
                    _ => {}
                }
            }
            continue;
        }
        let word: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        if known.contains(&word) {
            out.insert(word);
        }
    }
    out
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let mods = modules();
    let known: BTreeSet<String> = mods.keys().cloned().collect();
    mods.iter()
        .map(|(name, files)| {
            let mut deps = BTreeSet::new();
            for f in files {
                deps.extend(references(&std::fs::read_to_string(f).unwrap(), &known));
            }
            deps.remove(name);
            (name.clone(), deps)
        })
        .collect()
}

/// Every module `from` reaches.
fn reach(g: &BTreeMap<String, BTreeSet<String>>, from: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![from.to_string()];
    while let Some(m) = todo.pop() {
        for d in g.get(&m).into_iter().flatten() {
            if seen.insert(d.clone()) {
                todo.push(d.clone());
            }
        }
    }
    seen
}

#[test]
fn no_import_cycle_between_top_level_modules() {
    let g = graph();
    assert!(g.contains_key("formats") && g.contains_key("media") && g["cli"].contains("formats"), "the scan found the modules: {g:?}");
    let cycles: Vec<String> = g.keys().filter(|m| reach(&g, m).contains(*m)).map(|m| format!("{m} -> {:?}", g[m])).collect();
    assert!(cycles.is_empty(), "modules in a cycle:\n{}", cycles.join("\n"));
}

#[test]
fn the_data_and_format_layers_never_reach_media_setup_detection_or_the_app() {
    let g = graph();
    let low = ["model", "edit", "formats", "project", "eval", "track", "names", "limits", "paths", "qa", "suggest", "failures", "generate"];
    let high = ["media", "setup", "detect", "gui", "cli", "open", "grid", "synth", "jobs"];
    let mut bad = Vec::new();
    for m in low {
        let r = reach(&g, m);
        for h in high.iter().filter(|h| r.contains(**h)) {
            bad.push(format!("{m} reaches {h}"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn gui_files_stay_small_and_panels_never_see_the_app() {
    let mut files = Vec::new();
    rust_files(&src().join("gui"), &mut files);
    assert!(files.len() > 10);
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let lines = text.lines().count();
        let head: String = text.lines().take(12).collect::<Vec<_>>().join("\n");
        assert!(lines <= 400 || head.contains("longer than 400 lines because"), "{}: {lines} lines and no reason stated at its top", f.display());
        let is_view = f.components().any(|c| c.as_os_str() == "panels") || f.ends_with("canvas.rs") || f.ends_with("timeline.rs");
        if is_view {
            let code: String = text.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n");
            assert!(!code.contains("App"), "{}: a panel names the App; it draws through PanelCtx", f.display());
        }
    }
}

#[cfg(feature = "gui")]
#[test]
fn the_readme_key_table_is_the_one_the_app_shows() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let table = footing::gui::keymap::markdown_table();
    let (begin, end) = ("<!-- keys: generated from src/gui/keymap.rs -->\n", "<!-- /keys -->");
    let start = readme.find(begin).expect("the README marks its key table") + begin.len();
    let stop = start + readme[start..].find(end).expect("the README ends its key table");
    assert_eq!(readme[start..stop], table, "the README's key table drifted from keymap::BINDINGS; paste this:\n{table}");
}
