//! The house rules that code review would otherwise have to remember (docs/architecture.md):
//! the crate table there is the crate graph `cargo metadata` reports, no crate uses one above
//! it; inside the crates no import cycle between top-level modules, the data and format layers
//! never reach media, setup, detection or the app; GUI files stay small, panels never see the
//! `App`, and the user guide's key table is the one the app shows.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every source folder: the binary's `src/` and each library crate's `crates/*/src/`.
fn source_roots() -> Vec<PathBuf> {
    let mut roots = vec![root().join("src")];
    let mut crates: Vec<PathBuf> = std::fs::read_dir(root().join("crates")).unwrap().flatten().map(|e| e.path().join("src")).filter(|p| p.is_dir()).collect();
    crates.sort();
    roots.extend(crates);
    roots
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

/// The top-level modules of every crate (their names are unique across crates, and each crate
/// re-exports the modules below it under the same names), each with the files it is made of.
fn modules() -> BTreeMap<String, Vec<PathBuf>> {
    let mut m: BTreeMap<String, Vec<PathBuf>> = BTreeMap::new();
    for e in source_roots().iter().flat_map(|r| std::fs::read_dir(r).unwrap().flatten()) {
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
    assert!(g.contains_key("formats") && g.contains_key("media") && g.contains_key("gui") && g["cli"].contains("formats"), "the scan found the modules: {g:?}");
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
    rust_files(&root().join("crates/app/src/gui"), &mut files);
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
fn the_guides_key_table_is_the_one_the_app_shows() {
    let guide = std::fs::read_to_string(root().join(KEY_TABLE_FILE)).unwrap();
    let table = footing::gui::keymap::markdown_table();
    let (begin, end) = ("<!-- keys: generated from crates/app/src/gui/keymap.rs -->\n", "<!-- /keys -->");
    let start = guide.find(begin).expect("the guide marks its key table") + begin.len();
    let stop = start + guide[start..].find(end).expect("the guide ends its key table");
    assert_eq!(guide[start..stop], table, "{KEY_TABLE_FILE}'s key table drifted from keymap::BINDINGS; paste this:\n{table}");
}

/// Where the key table lives.
const KEY_TABLE_FILE: &str = "docs/guide.md";

/// The crates and what each depends on (normal dependencies among the workspace's crates), as
/// `cargo metadata` reports them.
fn crate_graph() -> BTreeMap<String, BTreeSet<String>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .current_dir(root())
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let ours: BTreeSet<String> = meta["packages"].as_array().unwrap().iter().map(|p| p["name"].as_str().unwrap().to_string()).collect();
    meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let deps = p["dependencies"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| d["kind"].is_null())
                .map(|d| d["name"].as_str().unwrap().to_string())
                .filter(|n| ours.contains(n))
                .collect();
            (p["name"].as_str().unwrap().to_string(), deps)
        })
        .collect()
}

/// docs/architecture.md's crate table, bottom layer first: (crate, the crates it uses).
fn documented_crates() -> Vec<(String, BTreeSet<String>)> {
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let ticked = |cell: &str| -> Vec<String> { cell.split('`').skip(1).step_by(2).map(str::to_string).collect() };
    doc.lines()
        .filter(|l| l.starts_with("| `footing"))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').collect();
            let name = ticked(cells[1]).into_iter().next().unwrap();
            (name, ticked(cells[3]).into_iter().filter(|c| c.starts_with("footing")).collect())
        })
        .collect()
}

#[test]
fn the_crate_table_is_the_crate_graph_and_no_crate_uses_one_above_it() {
    let graph = crate_graph();
    let table = documented_crates();
    let documented: BTreeMap<String, BTreeSet<String>> = table.iter().cloned().collect();
    assert_eq!(documented.len(), table.len(), "a crate is listed twice in docs/architecture.md");
    assert_eq!(documented, graph, "docs/architecture.md's crate table (left) is not the crate graph cargo metadata reports (right)");
    // The table lists the layers bottom first: each crate uses only rows above it.
    for (i, (name, deps)) in table.iter().enumerate() {
        let below: BTreeSet<&String> = table[..i].iter().map(|(n, _)| n).collect();
        for d in deps {
            assert!(below.contains(d), "{name} uses {d}, which the table puts above it");
        }
    }
    assert!(graph.len() >= 8, "the workspace's crates: {graph:?}");
}

#[test]
fn the_cli_reference_is_the_one_the_program_prints() {
    let file = footing::cli::reference::FILE;
    let kept = std::fs::read_to_string(root().join(file)).unwrap();
    let made = footing::cli::reference::markdown();
    assert!(kept == made, "{file} drifted from the clap definitions: run `footing --markdown-help > {file}`");
    assert!(made.contains("## `footing import`") && made.contains("--label NAME=body|face|skip"), "the reference lists the commands and their options");
}

#[test]
fn the_readme_is_read_in_five_minutes() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(lines <= 200, "README.md has {lines} lines; the details belong in docs/");
    for (i, line) in readme.lines().enumerate().filter(|(_, l)| l.starts_with('|')) {
        for cell in line.split('|') {
            assert!(cell.chars().count() <= 200, "README.md:{}: a table cell of {} characters", i + 1, cell.chars().count());
        }
    }
    // A clone has no ../shared: the README names it only where it says what CI reads there.
    for (i, line) in readme.lines().enumerate().filter(|(_, l)| l.contains("../shared")) {
        assert!(line.contains("CI"), "README.md:{}: points into ../shared, which a clone does not have: {line}", i + 1);
    }
    // Every document it links to exists.
    for link in readme.split("](").skip(1).filter_map(|r| r.split(')').next()).filter(|l| !l.starts_with("http") && !l.starts_with('#')) {
        let file = link.split('#').next().unwrap_or(link);
        assert!(root().join(file).exists(), "README.md links to {link}, which is not there");
    }
}

/// The app's state changes in one place: the frame loop (`gui/app.rs`) and the command handlers
/// (`gui/command/`). Every other file of the app — panels, dialogs, jobs, views, the benchmark
/// driver — reads it and pushes `UiCommand`s: no `impl App` elsewhere, no field of an `App`
/// assigned or borrowed mutably from outside.
#[test]
fn app_state_changes_only_in_the_frame_loop_and_the_command_handlers() {
    let gui = root().join("crates/app/src/gui");
    let mut files = Vec::new();
    rust_files(&gui, &mut files);
    let fields = [
        "doc",
        "nav",
        "status",
        "panels",
        "frames",
        "jobs",
        "results",
        "derived",
        "question",
        "recover_offer",
        "label_dialog",
        "label_memory",
        "recent",
        "commands",
        "ctx",
        "close",
        "title",
        "proxies",
    ];
    let mut bad = Vec::new();
    let mut handlers = 0;
    for f in &files {
        let rel = f.strip_prefix(&gui).unwrap();
        let text = std::fs::read_to_string(f).unwrap();
        let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
        if rel == Path::new("app.rs") || rel.starts_with("command") {
            handlers += usize::from(code.contains("impl App"));
            continue;
        }
        for pat in ["impl App", "impl super::app::App", "impl super::super::app::App", "impl crate::gui::App"] {
            if code.contains(pat) {
                bad.push(format!("{}: `{pat}`", rel.display()));
            }
        }
        // `app.nav.frame = …`, `app.results.x = …`, `&mut app.doc`, `app.status.push_str(…)`.
        for field in fields {
            for (i, _) in code.match_indices(&format!("app.{field}")) {
                let before = code[..i].chars().last().unwrap_or(' ');
                if before.is_alphanumeric() || before == '_' {
                    continue;
                }
                let rest = &code[i + 4 + field.len()..];
                let stmt = rest.split([';', '\n', ')', ',']).next().unwrap_or("");
                let assigns = stmt.contains(" = ") || stmt.contains("+=") || stmt.contains("-=");
                let borrowed = code[..i].ends_with("&mut ");
                let mutating = [".push", ".insert", ".remove", ".clear", ".take()", ".as_mut()", ".get_mut", ".extend"].iter().any(|m| stmt.contains(m));
                if assigns || borrowed || mutating {
                    bad.push(format!("{}: app.{field}{stmt}", rel.display()));
                }
            }
        }
    }
    assert!(handlers >= 4, "the scan found the handlers ({handlers})");
    assert!(bad.is_empty(), "app state changed outside gui/app.rs and gui/command/:\n{}", bad.join("\n"));
}

/// Timings go stale where nobody re-measures them: they live in docs/benchmarks.md, beside the
/// command that reproduces them, and comments point there.
#[test]
fn no_comment_holds_a_timing() {
    let mut bad = Vec::new();
    for f in source_roots().iter().flat_map(|r| {
        let mut v = Vec::new();
        rust_files(r, &mut v);
        v
    }) {
        let text = std::fs::read_to_string(&f).unwrap();
        for (i, line) in text.lines().enumerate() {
            let Some((_, comment)) = line.split_once("//") else { continue };
            let words: Vec<&str> = comment.split_whitespace().collect();
            for w in words.windows(2) {
                let number = w[0].trim_start_matches(['~', '(']).chars().next().is_some_and(|c| c.is_ascii_digit());
                let unit = ["ms", "µs", "ns", "ms)", "ms,", "ms;", "faster", "faster,"].contains(&w[1]);
                if number && unit {
                    bad.push(format!("{}:{}: {}", f.display(), i + 1, line.trim()));
                }
            }
        }
    }
    assert!(bad.is_empty(), "timings in comments (put them in docs/benchmarks.md):\n{}", bad.join("\n"));
}
