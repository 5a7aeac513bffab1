#![allow(dead_code)]
//! Where the shared reference data lives: `$FOOTING_SHARED` or `../shared` beside the repo.
//!
//! A fresh clone has no `../shared`: tests that need it print that they skipped and why, and
//! pass. CI sets `FOOTING_REQUIRE_SHARED=1`, where an absent folder fails instead.

use std::path::PathBuf;

fn candidate() -> PathBuf {
    std::env::var_os("FOOTING_SHARED").map(PathBuf::from).unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("shared"))
}

fn required() -> bool {
    std::env::var_os("FOOTING_REQUIRE_SHARED").is_some_and(|v| v != "0" && !v.is_empty())
}

/// The shared folder if `sub` is in it; else `None` after printing why the caller skips (or a
/// panic when `FOOTING_REQUIRE_SHARED=1`).
pub fn shared_with(sub: &str, test: &str) -> Option<PathBuf> {
    let dir = candidate();
    if dir.join(sub).exists() {
        return Some(dir);
    }
    let why = format!("{} not found (set FOOTING_SHARED to the shared/ folder)", dir.join(sub).display());
    assert!(!required(), "FOOTING_REQUIRE_SHARED is set but {why}");
    // Straight to stderr, past the test harness's capture: a skip must be seen in a normal run.
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "skipped {test}: {why}");
    None
}

/// The models folder: `$FOOTING_MODELS`, else `shared/models`; `None` (with a printed reason)
/// when neither holds `file`.
pub fn models_with(file: &str, test: &str) -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os("FOOTING_MODELS").map(PathBuf::from)
        && dir.join(file).is_file()
    {
        return Some(dir);
    }
    shared_with(&format!("models/{file}"), test).map(|d| d.join("models"))
}

/// `shared/reference/TUD-Campus/<rel>`, or `None` with a printed reason.
pub fn tud_with(rel: &str, test: &str) -> Option<PathBuf> {
    let sub = format!("reference/TUD-Campus/{rel}");
    shared_with(&sub, test).map(|d| d.join(sub))
}

/// `let dir = need!(shared_with("outside/cvat", "my_test"));` returns from the test when skipped.
#[macro_export]
macro_rules! need {
    ($e:expr) => {
        match $e {
            Some(v) => v,
            None => return,
        }
    };
}
