#![allow(dead_code)]
//! Where the shared reference data lives: `$FOOTING_SHARED` or `../shared` beside the repo.

use std::path::PathBuf;

pub fn shared() -> PathBuf {
    let dir = std::env::var_os("FOOTING_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("shared"));
    assert!(
        dir.join("reference").is_dir(),
        "reference data not found at {} (set FOOTING_SHARED to the shared/ folder)",
        dir.display()
    );
    dir
}

pub fn tud(rel: &str) -> PathBuf {
    shared().join("reference/TUD-Campus").join(rel)
}
