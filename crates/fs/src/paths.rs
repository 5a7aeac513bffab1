//! Where Footing keeps what it fetches and builds (ffmpeg, ONNX Runtime, models, caches). A leaf
//! module: `setup` fetches into it, `media` and `detect` look there, neither needs the other.

use std::path::PathBuf;

/// `$FOOTING_CACHE`, else `$XDG_CACHE_HOME/footing`, else `~/.cache/footing`.
pub fn cache_dir() -> PathBuf {
    if let Some(p) = std::env::var_os("FOOTING_CACHE") {
        return PathBuf::from(p);
    }
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("footing")
}
